// SPDX-License-Identifier: MIT
// Polygon IoU exactly as DOTA_devkit's polyiou.cpp computes it (the figure DOTA task-1
// results are judged by), and its horizontal-box prefilter.
//
// The intersection is the sum over edge pairs of the signed intersection of the triangles
// (origin, a_i, a_i+1) and (origin, b_j, b_j+1), each clipped by half-plane cuts with
// sign tolerance 1e-8, after making both polygons positively oriented by their shoelace
// sign; union = |area(P)| + |area(Q)| - intersection, no +1. Exact for simple polygons,
// convex or not. For a self-intersecting quadrilateral (a "bow tie" from a bad vertex
// order) the sum is the integral of the product of the two winding numbers and the area
// is the signed shoelace sum, so, as in DOTA_devkit, the IoU can exceed 1 or be slightly
// negative (DOTA_devkit issue #14); graspkit reproduces that rather than repairing it.
#pragma once

#include <span>

#include "core/geometry.h"

namespace graspkit::infer {

double DotaPolygonIou(std::span<const Point> p, std::span<const Point> q);

// DOTA_devkit's prefilter: IoU of the polygons' enclosing boxes with +1 in width and
// height; pairs whose value is not > 0 are never given to DotaPolygonIou.
double DotaBoxPrefilterIou(const Box& a, const Box& b);

}  // namespace graspkit::infer
