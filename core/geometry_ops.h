// SPDX-License-Identifier: MIT
// Conversions between geometry kinds and the measures every library needs. All in the
// pixel frame of core/geometry.h; exact where the geometry allows, and named for what
// they lose where it does not.
#pragma once

#include <array>
#include <vector>

#include "core/geometry.h"

namespace graspkit {

// The four corners of a rotated box, in its corner order (core/geometry.h).
std::array<Point, 4> Corners(const RotatedBox& box);
// The four corners of a grasp's two-finger rectangle: the rectangle `opening` long along
// the closing direction and `jaw` wide across it, in the same order as for a RotatedBox
// with w = opening, h = jaw, angle = the closing direction.
std::array<Point, 4> Corners(const Grasp& grasp);
// Corners of an axis-aligned box, clockwise from the top-left.
std::array<Point, 4> Corners(const Box& box);

// Enclosing axis-aligned box of any geometry (exact: a mask's box is its pixels' extent,
// a circle's is centre +- radius). An empty geometry gives a zero box at the origin.
Box BoundingBox(const Geometry& geometry);
Box BoundingBox(const std::vector<Point>& points);

// Area in square pixels: exact for boxes, rotated boxes, polygons (sum of the rings'
// absolute shoelace areas), masks (pixel count), circles (pi r^2), grasps (opening * jaw);
// 0 for polylines and point sets.
double Area(const Geometry& geometry);
// Signed shoelace area of one ring: positive when clockwise on screen (y down).
double SignedArea(const std::vector<Point>& ring);

// A region's area, centroid and central second moments (per unit area): exact for a
// polygon's rings (Green's theorem; each ring counts positive whatever its orientation),
// and for a mask's pixels as unit squares centred at (i + 0.5, j + 0.5). Zero area: only
// `area` is set.
struct AreaMoments {
  double area = 0, cx = 0, cy = 0, mu20 = 0, mu11 = 0, mu02 = 0;
};
AreaMoments PolygonMoments(const Polygon& polygon);
AreaMoments MaskMoments(const Mask& mask);

// One-ring polygons of a box (clockwise from the top-left) and of a rotated box (its
// corner order). Exact.
Polygon PolygonOf(const Box& box);
Polygon PolygonOf(const RotatedBox& box);
// A circle as a regular `vertices`-gon inscribed in it, first vertex at angle 0,
// clockwise on screen. Lossy: the caller counts it.
Polygon PolygonOf(const Circle& circle, int vertices);

// The polygon ring count and all vertices of a polygon as one list.
std::vector<Point> AllPoints(const Polygon& polygon);

// Convex hull (Andrew's monotone chain), clockwise on screen, no repeated or collinear
// vertices.
std::vector<Point> ConvexHull(std::vector<Point> points);

// Minimum-area enclosing rotated box, exact in double precision (rotating calipers over
// the convex hull), returned canonical (w >= h, angle in [-pi/2, pi/2)). For a mask, the
// box encloses its pixels' squares. Fewer than one point gives a zero box.
RotatedBox MinAreaRect(const std::vector<Point>& points);
RotatedBox MinAreaRect(const Polygon& polygon);
RotatedBox MinAreaRect(const Mask& mask);

// Wraps an angle to [lo, lo + period).
double WrapAngle(double angle, double lo, double period);

}  // namespace graspkit
