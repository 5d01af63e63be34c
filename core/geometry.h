// SPDX-License-Identifier: MIT
// The geometry kinds an annotated object can have, in graspkit's one pixel frame.
//
// Pixel frame (every type here): continuous coordinates, origin at the top-left corner of
// the top-left pixel, x right, y down; the centre of pixel (i, j) is (i + 0.5, j + 0.5).
// COCO and LabelMe use this frame. VOC's 1-based inclusive integers are shifted on read
// (see formats/voc.h). "Clockwise" always means clockwise as seen on screen.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <opencv2/core/types.hpp>

namespace graspkit {

using Point = cv::Point2d;

// Axis-aligned box [x0, x1] x [y0, y1] in the pixel frame; valid when x0 <= x1, y0 <= y1.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double Width() const { return x1 - x0; }
  double Height() const { return y1 - y0; }
  double Area() const { return Width() * Height(); }
  bool operator==(const Box&) const = default;
};

// Rotated rectangle. Canonical form (mmrotate le90): w >= h, angle_rad in [-pi/2, pi/2),
// positive = clockwise on screen. The w side points along (cos angle, sin angle).
// Corners: centre + R(angle) * (-w/2,-h/2), (w/2,-h/2), (w/2,h/2), (-w/2,h/2), i.e. at
// angle 0 they run top-left, top-right, bottom-right, bottom-left (clockwise).
struct RotatedBox {
  double cx = 0, cy = 0, w = 0, h = 0, angle_rad = 0;
  bool operator==(const RotatedBox&) const = default;
};

// One or more closed rings; several rings are several parts of one object (COCO's list of
// polygons, LabelMe shapes merged by group_id), not holes. Vertex order is kept as
// labelled (a DOTA quadrilateral keeps its head-first clockwise order).
struct Polygon {
  std::vector<std::vector<Point>> rings;
  bool operator==(const Polygon&) const = default;
};

// Run-length mask, COCO-compatible: column-major (down the columns, left to right),
// counts alternate 0-runs and 1-runs starting with a (possibly empty) 0-run, and add up to
// height * width. Pixel (col i, row j) covers [i, i+1) x [j, j+1).
struct Mask {
  int height = 0;
  int width = 0;
  std::vector<uint32_t> counts;
  bool operator==(const Mask&) const = default;
};

// An open polyline (LabelMe `line` / `linestrip`).
struct Polyline {
  std::vector<Point> points;
  bool operator==(const Polyline&) const = default;
};

// A set of points (LabelMe `point` / `points`, COCO keypoints). `visibility` is empty, or
// one COCO flag per point (0 not labelled, 1 labelled but hidden, 2 visible).
struct PointSet {
  std::vector<Point> points;
  std::vector<int> visibility;
  bool operator==(const PointSet&) const = default;
};

struct Circle {
  Point centre;
  double radius = 0;
  bool operator==(const Circle&) const = default;
};

// A two-finger grasp, which is not a box: centre, `opening` = distance between the
// fingers (measured along the closing direction), `jaw` = finger width (across it),
// angle_rad = direction in which the fingers close, clockwise on screen from +x. A grasp
// is symmetric under 180 degrees, so angle_rad is kept in [-pi/2, pi/2).
struct Grasp {
  double cx = 0, cy = 0, opening = 0, jaw = 0, angle_rad = 0;
  bool operator==(const Grasp&) const = default;
};

using Geometry = std::variant<Box, RotatedBox, Polygon, Mask, Polyline, PointSet, Circle, Grasp>;

// Same order as the variant's alternatives.
enum class GeometryKind { kBox, kRotatedBox, kPolygon, kMask, kPolyline, kPointSet, kCircle, kGrasp };

inline GeometryKind KindOf(const Geometry& g) { return static_cast<GeometryKind>(g.index()); }
// "box", "rotated_box", "polygon", "mask", "polyline", "points", "circle", "grasp".
const char* KindName(GeometryKind kind);

}  // namespace graspkit
