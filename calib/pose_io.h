// SPDX-License-Identifier: MIT
// Pose files: robot poses (what the controller reports) and target poses (what PnP gives).
//
// Accepted layouts (translation x y z, rotation as a unit quaternion):
//   - a folder of YAML files, one pose each (`x: .. y: .. z: .. qx: .. qy: .. qz: .. qw: ..`,
//     as industrial_calibration writes them); the pose's name is the file stem;
//   - one YAML file with a list of such maps (each may carry `name:`), or `poses: [...]`;
//   - CSV: one pose per line. With a header the columns are named (name/image, x, y, z,
//     qx, qy, qz, qw, any order); without one they are [name,] x, y, z, q1, q2, q3, q4
//     with q1..q4 in PoseFormat::order;
//   - JSON: a list (or {"poses": [...]}) of objects with named keys x y z qx qy qz qw, or
//     with "position": [x, y, z] and "quaternion": [4 numbers in PoseFormat::order].
// Named keys fix the quaternion order themselves; bare lists use the explicit order.
// Nothing is guessed: units and direction are options, and every number is checked
// (finite; quaternion norm within 1e-3 of 1, then normalised).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "calib/transform.h"
#include "core/error.h"

namespace graspkit::calib {

enum class QuaternionOrder { kXyzw, kWxyz };
enum class LengthUnit { kMetre, kMillimetre };
// Which way a file's transforms point. For robot poses the parent is the base and the
// child the gripper (kParentFromChild = base_from_gripper, the controller's TCP pose);
// for target poses the parent is the camera (camera_from_target, solvePnP's output).
enum class PoseDirection { kParentFromChild, kChildFromParent };

struct PoseFormat {
  QuaternionOrder order = QuaternionOrder::kXyzw;
  LengthUnit unit = LengthUnit::kMetre;
  PoseDirection direction = PoseDirection::kParentFromChild;
};

struct NamedPose {
  std::string name;       // file stem, `name`/`image` field (its stem), or "" when unnamed
  Rigid parent_from_child;  // metres, always parent_from_child after reading
  std::string where;      // file and place it came from, for messages
};

struct PoseSet {
  std::vector<NamedPose> poses;
  std::vector<std::string> warnings;  // e.g. translations that look like the other unit
  bool named = false;                 // every pose has a name
};

Result<PoseSet> ReadPoses(const std::filesystem::path& path, const PoseFormat& format);

// Parses "xyzw"/"wxyz", "m"/"mm"; the error names the accepted values.
Result<QuaternionOrder> ParseQuaternionOrder(const std::string& text);
Result<LengthUnit> ParseLengthUnit(const std::string& text);

}  // namespace graspkit::calib
