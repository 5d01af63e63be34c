// SPDX-License-Identifier: MIT
// The objects of rendered RGB-D scenes: simple solids whose geometry, and so whose grasp
// truth, is known exactly. Each solid lives in its own frame (z up along its axis) placed
// in the robot base frame by `base_from_object`; rays are cast in that frame.
//
//   cylinder  radius, height; capped; the frame's origin at its centre
//   box       length (x), width (y), height (z); the frame's origin at its centre
//   cup       open truncated cone: radius at the bottom, radius_top at the rim, height;
//             bottom disc at z = 0, rim at z = height; zero wall thickness
//   mug       open cylinder (radius, height, bottom disc at z = 0) with a handle: a block
//             from the wall out to radius + handle_length along +x, handle_width along y,
//             from handle_bottom to handle_top in z
//   bowl      open spherical shell of radius sphere_radius touching z = 0 at its lowest
//             point, cut at z = height (the rim)
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

namespace graspkit::depth {

enum class SolidKind { kCylinder, kBox, kCup, kMug, kBowl };

const char* SolidKindName(SolidKind kind);

struct SolidShape {
  SolidKind kind = SolidKind::kBox;
  double radius = 0, radius_top = 0, height = 0;  // cylinder, cup, mug, bowl rim height
  double length = 0, width = 0;                    // box
  double sphere_radius = 0;                        // bowl
  double handle_length = 0, handle_width = 0, handle_bottom = 0, handle_top = 0;  // mug
};

struct RayHit {
  double t = 0;                                       // ray parameter (camera depth for rays with z = 1)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();   // unit, in the ray's frame, facing the ray
  int part = 0;  // which surface: 0 body, 1 top / rim / inside, 2 handle (for shading)
};

// The nearest hit with t > t_min of the ray origin + t * direction (both in the solid's
// frame), if any.
std::optional<RayHit> IntersectSolid(const SolidShape& shape, const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction, double t_min);

// Half extents of the solid's axis-aligned bounding box in its own frame, and its centre.
void SolidBounds(const SolidShape& shape, Eigen::Vector3d& centre, Eigen::Vector3d& half_extent);

}  // namespace graspkit::depth
