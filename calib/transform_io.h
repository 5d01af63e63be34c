// SPDX-License-Identifier: MIT
// How calib writes a transform: every representation users ask for, each labelled, so
// that no reader has to guess the direction, the quaternion order or the units.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "calib/transform.h"

namespace graspkit::calib {

// {"parent_frame", "child_frame", "convention": "p_in_parent = T * p_in_child",
//  "translation_m", "translation_mm", "quaternion_xyzw", "quaternion_wxyz" (w >= 0),
//  "rpy_rad", "rpy_deg" (R = Rz(yaw) Ry(pitch) Rx(roll)), "matrix" (4 x 4, row-major, m)}.
nlohmann::ordered_json TransformJson(const Rigid& parent_from_child, const std::string& parent,
                                     const std::string& child);

// ros2 run tf2_ros static_transform_publisher --x .. --qw .. --frame-id parent --child-frame-id child
std::string StaticTransformPublisher(const Rigid& parent_from_child, const std::string& parent,
                                     const std::string& child);

// A JSON value as block YAML (maps keep their order; short number lists stay on one line).
std::string JsonToYaml(const nlohmann::ordered_json& value);

}  // namespace graspkit::calib
