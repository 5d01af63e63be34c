// SPDX-License-Identifier: MIT
// Fits in the table plane over an object's points (object_points.h): principal axes,
// circles, and the centroid of an outline's convex hull.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "depth/object_points.h"

namespace graspkit::depth {

// 2-D principal axes of the points `index` of `uv`: the centre and the major axis (unit).
void Axes2d(const std::vector<Eigen::Vector2d>& uv, const Index& index, Eigen::Vector2d& centre, Eigen::Vector2d& major);

// The circle through the points `index` of `uv` (Kasa's algebraic fit).
bool FitCircle(const std::vector<Eigen::Vector2d>& uv, const Index& index, Eigen::Vector2d& centre, double& radius);

// FitCircle, then again without the points more than `tolerance` off the circle (a
// handle whose top reaches the rim's band, a neighbour's edge), twice.
bool FitCircleRobust(const std::vector<Eigen::Vector2d>& uv, Index index, Eigen::Vector2d& centre, double& radius,
                     double tolerance = 0.003);

// The area centroid of the convex hull of the points `index`: Andrew's monotone chain
// over the rows' extremes, ordered along the direction the rows advance in the plane
// (they arrive in row order, so the insertion sort has almost nothing to move).
Eigen::Vector2d HullCentroid(const Points& points, const Index& index, const Eigen::Vector2d& fallback);

}  // namespace graspkit::depth
