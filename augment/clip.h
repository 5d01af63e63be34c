// SPDX-License-Identifier: MIT
// Clipping shapes to the part of a canvas that shows image content. That part is always a
// convex polygon (the canvas rectangle, cut further by the canvases of earlier steps of a
// fused warp), so clipping is exact: Boost.Geometry for polygon rings (a concave ring can
// split into several), Cyrus-Beck for polylines.
#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "augment/projective.h"
#include "core/geometry.h"

namespace graspkit::augment {

// A convex region, vertices clockwise on screen (positive SignedArea), no repeats.
using ConvexRegion = std::vector<Point>;

// The whole canvas [0, width] x [0, height].
ConvexRegion CanvasRegion(cv::Size size);
// Intersection of two convex regions (Sutherland-Hodgman, exact for convex inputs); empty
// when they do not overlap.
ConvexRegion Intersect(const ConvexRegion& a, const ConvexRegion& b);
// The region mapped by `h`, kept clockwise. Every vertex must lie in front of the
// projective map's horizon (true for any perspective that keeps the image visible).
ConvexRegion MapRegion(const Homography& h, const ConvexRegion& region);
// True when `p` is inside or on the boundary (within 1e-9 px).
bool Contains(const ConvexRegion& region, Point p);
bool ContainsAll(const ConvexRegion& region, const std::vector<Point>& points);
// True when the region includes the whole canvas of `size`.
bool CoversCanvas(const ConvexRegion& region, cv::Size size);

// Moves points that lie outside the region by rounding (within `tolerance` px of it)
// onto its boundary, so that clipped shapes lie inside exactly (a canvas edge at x = W
// gives x = W, never W + 1e-6). Boost.Geometry's robust overlay rounds to ~1e-5 px.
void SnapInside(std::vector<Point>& points, const ConvexRegion& region, double tolerance = 1e-3);

// The parts of a closed ring inside the region: 0..n rings, each with the orientation of
// the input ring and starting at the vertex nearest to the input's first vertex (the
// same vertex when it is inside). A self-intersecting ring is clipped by
// Sutherland-Hodgman into one ring of the same area.
std::vector<std::vector<Point>> ClipRing(const std::vector<Point>& ring, const ConvexRegion& region);

// The parts of an open polyline inside the region, in the polyline's direction.
std::vector<std::vector<Point>> ClipPolyline(const std::vector<Point>& line, const ConvexRegion& region);

// 1 where a pixel's centre lies in the region, 0 elsewhere, for the pixels of `window`
// (CV_8U, window.size()).
cv::Mat RegionMask(const ConvexRegion& region, cv::Rect window);

double Length(const std::vector<Point>& line);

}  // namespace graspkit::augment
