// SPDX-License-Identifier: MIT
// The degeneracy check of hand-eye data: do the robot's relative motions rotate enough,
// about enough different axes, to fix the hand-eye transform?
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "calib/hand_eye.h"

namespace graspkit::calib {

MotionCheck CheckMotions(Setup setup, const std::vector<Rigid>& base_from_gripper, double min_rotation_deg,
                         double min_axis_spread) {
  MotionCheck check;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < base_from_gripper.size(); ++i) {
    for (size_t j = i + 1; j < base_from_gripper.size(); ++j) {
      // P_i P_j^-1 is a motion inside the frame X's parent is (gripper or base).
      const Rigid motion = ChainRobot(setup, base_from_gripper[i]) * ChainRobot(setup, base_from_gripper[j]).inverse();
      const Eigen::AngleAxisd aa(motion.rotation());
      const double angle_deg = aa.angle() * 180.0 / M_PI;
      check.max_rotation_deg = std::max(check.max_rotation_deg, angle_deg);
      if (angle_deg >= min_rotation_deg) ++check.pairs_above_min;
      scatter += aa.angle() * aa.axis() * aa.axis().transpose();
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);  // ascending eigenvalues
  const double largest = eigen.eigenvalues()(2);
  check.axis_spread = largest > 0 ? eigen.eigenvalues()(1) / largest : 0.0;
  check.dominant_axis = eigen.eigenvectors().col(2);
  Eigen::Index biggest = 0;
  check.dominant_axis.cwiseAbs().maxCoeff(&biggest);
  if (check.dominant_axis(biggest) < 0) check.dominant_axis *= -1.0;  // an axis and its negative are the same
  const char* frame = setup == Setup::kEyeInHand ? "gripper" : "base";
  if (check.max_rotation_deg < min_rotation_deg) {
    check.warnings.push_back(fmt::format(
        "rotations too small: the largest rotation between two poses is {:.1f} deg (under {:.0f} deg), so rotation "
        "noise dominates and the hand-eye rotation is poorly observable; rotate the gripper more (up to 90 deg) about "
        "several axes",
        check.max_rotation_deg, min_rotation_deg));
  } else if (check.pairs_above_min < 2) {
    check.warnings.push_back(fmt::format(
        "only {} pair of poses rotates by {:.0f} deg or more; add poses with larger rotations", check.pairs_above_min,
        min_rotation_deg));
  }
  if (check.max_rotation_deg >= 1e-6 && check.axis_spread < min_axis_spread) {
    const Eigen::Vector3d& a = check.dominant_axis;
    check.warnings.push_back(fmt::format(
        "rotation axes of the robot motions are nearly parallel (axis spread {:.3f}, under {:.2f}): they all turn "
        "about ({:.3f}, {:.3f}, {:.3f}) in the {} frame, so the camera's translation along that axis in the {} frame "
        "is unobservable and the rotation about it weakly determined; rotate about at least two different axes",
        check.axis_spread, min_axis_spread, a.x(), a.y(), a.z(), frame, frame));
  }
  return check;
}

}  // namespace graspkit::calib
