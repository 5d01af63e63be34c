// SPDX-License-Identifier: MIT
// One rendered RGB-D scene before it is drawn: the objects placed on the table (some on
// top of boxes), each with its pose in the robot base frame and its exact grasp truth.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "depth/grasp_rule.h"
#include "depth/scene_config.h"
#include "depth/solids.h"

namespace graspkit::depth {

struct SceneObject {
  int id = 0;  // 1-based; its value in the instance mask
  int class_index = 0;
  std::string class_name;
  SolidShape shape;
  Eigen::Isometry3d base_from_object = Eigen::Isometry3d::Identity();
  bool lying = false;
  int support = 0;  // id of the object it rests on; 0 = the table
  std::array<int, 3> colour{0, 0, 0};
  double footprint_radius = 0;  // horizontal radius around its axis, for placement
  // Truth, in the base frame.
  GraspRuleKind rule = GraspRuleKind::kTop;
  Eigen::Vector3d grasp = Eigen::Vector3d::Zero();
  Eigen::Vector3d approach = Eigen::Vector3d(0, 0, -1);  // direction the gripper moves in
  Eigen::Vector3d normal = Eigen::Vector3d(0, 0, 1);     // upper-surface normal at the grasp
  double top_height = 0;                                  // above the table
};

struct Scene {
  std::string name;
  std::vector<SceneObject> objects;
};

// Scene `index` of a set: objects drawn from the stream (seed, name), placed without
// overlapping, some stacked, with their truth. The same seed and name give the same scene.
Scene MakeScene(const SceneConfig& config, const std::string& name);

// An object of `shape` resting (standing, or lying for a cylinder) with its lowest point
// at `base` (base frame), turned by `yaw` radians about the vertical, with the truth of
// `rule`; top_height is its own height above `base` (the caller adds a support's).
SceneObject PlaceObject(const SolidShape& shape, bool lying, const Eigen::Vector3d& base, double yaw, GraspRuleKind rule);

// The point of the rim of a bowl or cup nearest `toward` (horizontally), in the base frame.
Eigen::Vector3d RimPointToward(const SceneObject& object, const Eigen::Vector3d& toward);

}  // namespace graspkit::depth
