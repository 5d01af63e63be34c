// SPDX-License-Identifier: MIT
// Overlap of two single objects for the metrics that match one pair at a time (F-score,
// grasp success): boxes as pycocotools (no +1), everything else as the exact area of
// the polygons' intersection over their union (DOTA_devkit's polyiou, exact for simple
// polygons, convex or not).
#pragma once

#include <vector>

#include "core/geometry.h"
#include "infer/iou_model.h"

namespace graspkit::infer {

// The outline a polygon IoU uses: a polygon's first ring, a box's, rotated box's or
// grasp's four corners, else the enclosing box's corners.
std::vector<Point> OutlineOf(const Geometry& geometry);
// Enclosing axis-aligned box (a Box is its own).
Box EnclosingBox(const Geometry& geometry);

// IoU of `a` and `b` under `type`: kBbox compares enclosing boxes, kRbox and kPolygon
// the outlines; kSegm is not supported here (masks go through the COCO matcher).
double PairIou(const Geometry& a, const Geometry& b, IouType type);

}  // namespace graspkit::infer
