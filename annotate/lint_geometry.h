// SPDX-License-Identifier: MIT
// Lint checks of one object's geometry against its image, and their safe repairs.
// Everything in the pixel frame (core/geometry.h): an image of width W and height H spans
// [0, W] x [0, H]; a shape reaching past that is "outside" by the distance it reaches.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "annotate/lint_finding.h"
#include "core/dataset.h"

namespace graspkit::annotate {

struct ShapeContext {
  int width = 0;   // image size; 0 = unknown (no outside checks)
  int height = 0;
  // DOTA: quadrilaterals list their vertices clockwise on screen, head first.
  bool clockwise_quadrilaterals = false;
  // VOC read as 1-based: a box at x0 or y0 = -1 came from xmin or ymin 0, which 1-based
  // files cannot hold; it is reported as a 0-based-looking file, not as outside.
  bool voc_one_based = false;
};

// Where findings about the object are reported (views: copied only into findings).
struct Place {
  std::string_view file;
  std::string_view where;
};

// Appends what is wrong with `object` (its geometry and its grasps): non-finite numbers,
// shapes without area or below a pixel, too few points, repeated vertices,
// self-intersections, anything outside the image, non-canonical rotated boxes, and
// counter-clockwise DOTA quadrilaterals.
void CheckObject(const Object& object, const ShapeContext& context, const Place& place, std::vector<Finding>& out);

// Applies every safe repair CheckObject marks fixable: drops degenerate shapes, rings and
// grasps, removes repeated vertices, clips boxes, polygons, polylines, points and masks to
// the image, normalises rotated boxes, reorders counter-clockwise quadrilaterals (head
// kept first). Appends one description per change to `changes`. Returns false when the
// object itself must be dropped (its geometry had nothing left).
bool RepairObject(Object& object, const ShapeContext& context, std::vector<std::string>& changes);

// Whether a ring crosses or touches itself away from shared vertices of adjacent edges;
// when it does, `first` and `second` are the indices of two such edges (edge i runs from
// vertex i to vertex i + 1).
bool RingSelfIntersects(const std::vector<Point>& ring, size_t* first = nullptr, size_t* second = nullptr);

}  // namespace graspkit::annotate
