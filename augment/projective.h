// SPDX-License-Identifier: MIT
// 3x3 projective maps between pixel frames, the one representation of every geometric
// transform. All matrices map points of the source frame to the destination frame
// (`dst_from_src`), in graspkit's continuous pixel frame (core/geometry.h: origin at the
// top-left corner of the top-left pixel, pixel centres at +0.5). Angles are radians,
// positive = clockwise on screen, as everywhere in graspkit.
#pragma once

#include <vector>

#include <opencv2/core/matx.hpp>

#include "core/geometry.h"

namespace graspkit::augment {

using Homography = cv::Matx33d;

Homography Identity();
Homography Translation(double dx, double dy);
// Scales by (sx, sy) about `about`.
Homography Scaling(double sx, double sy, Point about);
// Rotates by angle_rad (clockwise on screen) about `about`.
Homography Rotation(double angle_rad, Point about);
// Shears about `about`: x += tan(shear_x_rad) * (y - about.y), y += tan(shear_y_rad) * (x - about.x).
Homography Shear(double shear_x_rad, double shear_y_rad, Point about);
// Mirrors a canvas `width` wide left-right (x -> width - x), or `height` high top-bottom.
Homography HorizontalFlip(double width);
Homography VerticalFlip(double height);
// The projective map taking the four `from` points onto the four `to` points.
Homography FromFourPoints(const std::vector<Point>& from, const std::vector<Point>& to);

Point Apply(const Homography& h, Point p);
std::vector<Point> Apply(const Homography& h, const std::vector<Point>& points);
// True when the last row is (0, 0, 1).
bool IsAffine(const Homography& h);
// The 2x2 derivative of the map at `at` (the map itself for an affine's linear part).
cv::Matx22d Jacobian(const Homography& h, Point at);
// True when the map mirrors (reverses orientation) at `at`.
bool Mirrors(const Homography& h, Point at);
// True when the map is a similarity (rotation, uniform scale, translation, optional
// mirror) to within relative `tolerance`: shapes keep their angles.
bool IsSimilarity(const Homography& h, double tolerance = 1e-9);
// True when the map sends the pixel grid onto itself: x and y each flipped or not, plus
// whole-pixel shifts. Warps of this kind copy pixels exactly.
bool IsPixelExact(const Homography& h);

// The same map in OpenCV's pixel-index convention (pixel centres at integers), as
// cv::warpAffine / cv::warpPerspective expect it.
Homography ToPixelIndexFrame(const Homography& h);

}  // namespace graspkit::augment
