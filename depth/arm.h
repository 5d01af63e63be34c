// SPDX-License-Identifier: MIT
// A 4-DOF arm like the fetch robot's: a base yaw joint, then three pitch joints whose
// axes are horizontal and parallel, so the arm moves in the vertical plane the yaw
// chooses. Closed-form inverse kinematics (elbow up or down): the tool's pitch is the
// approach's, the wrist point is the tool centre point moved back along it, and the
// shoulder and elbow solve the two-link triangle to the wrist.
//
// ARM.yaml:
//   name: fetch-4dof
//   shoulder_height_m: 0.105        # shoulder axis above the base origin
//   links_m: [0.20, 0.18, 0.13]     # shoulder->elbow, elbow->wrist, wrist->tool centre point
//   elbow: up                       # up | down
//   approach_distance_m: 0.05       # pre-grasp point, back along the approach
//   plane_tolerance_deg: 5          # approach allowed out of the arm's vertical plane
//   joints:                         # reading = model angle + offset_deg, checked against [min, max]
//     - {name: base_yaw, min_deg: -150, max_deg: 150, offset_deg: 0}
//     - {name: shoulder, ...}       # model angle: link 1 above the horizontal
//     - {name: elbow, ...}          # link 2 relative to link 1
//     - {name: wrist, ...}          # the tool relative to link 2
#pragma once

#include <array>
#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "core/error.h"

namespace graspkit::depth {

struct ArmJoint {
  std::string name;
  double min_deg = -180, max_deg = 180, offset_deg = 0;
};

struct Arm {
  std::string name;
  double shoulder_height_m = 0.1;
  std::array<double, 3> links_m{0.2, 0.2, 0.1};
  bool elbow_up = true;
  double approach_distance_m = 0.05;
  double plane_tolerance_deg = 5;
  std::array<ArmJoint, 4> joints;
};

Result<Arm> ParseArm(const std::string& yaml, const std::string& path);
Result<Arm> ReadArm(const std::filesystem::path& path);

struct ArmSolution {
  bool reachable = false;
  std::string reason;                  // why not, when not
  std::array<double, 4> joints_deg{};  // joint readings (offsets applied)
};

// The joints that put the tool centre point at `point_base` moving along `approach_base`
// (unit, base frame).
ArmSolution SolveArm(const Arm& arm, const Eigen::Vector3d& point_base, const Eigen::Vector3d& approach_base);

// Forward kinematics of joint readings: the tool centre point in the base frame.
Eigen::Vector3d ArmToolPoint(const Arm& arm, const std::array<double, 4>& joints_deg);

}  // namespace graspkit::depth
