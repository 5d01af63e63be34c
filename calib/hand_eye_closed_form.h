// SPDX-License-Identifier: MIT
// OpenCV's closed-form hand-eye solvers in the chain convention of hand_eye.h
// (camera_from_target_i = X^-1 * P_i * B), with the input and output directions each
// function documents handled here once: calibrateHandEye takes P_i^-1 as
// "gripper2base" and returns X as "cam2gripper"; calibrateRobotWorldHandEye takes P_i as
// "base2gripper" and returns X^-1 as "gripper2cam" and B^-1 as "base2world".
#pragma once

#include <string>
#include <vector>

#include "calib/transform.h"

namespace graspkit::calib {

enum class ClosedForm { kTsai, kPark, kHoraud, kAndreff, kDaniilidis, kShah, kLi };
inline constexpr ClosedForm kAllClosedForms[] = {ClosedForm::kTsai,    ClosedForm::kPark,       ClosedForm::kHoraud,
                                                 ClosedForm::kAndreff, ClosedForm::kDaniilidis, ClosedForm::kShah,
                                                 ClosedForm::kLi};
const char* ClosedFormName(ClosedForm method);  // "TSAI", ..., "LI"

struct ClosedFormResult {
  ClosedForm method;
  bool valid = false;  // OpenCV threw or returned a non-finite or non-rotation result
  Rigid x = Rigid::Identity();
  Rigid b = Rigid::Identity();
};

// Runs one method. `chain_robot` holds P_i, `camera_from_target` the PnP poses C_i
// (same length, >= 3). For calibrateHandEye methods, B comes from RobustTargetPose.
ClosedFormResult SolveClosedForm(ClosedForm method, const std::vector<Rigid>& chain_robot,
                                 const std::vector<Rigid>& camera_from_target);

// B from X: the per-view estimates P_i^-1 X C_i, averaged over the half closest to
// their medoid (so one bad pose does not drag it).
Rigid RobustTargetPose(const Rigid& x, const std::vector<Rigid>& chain_robot,
                       const std::vector<Rigid>& camera_from_target);

}  // namespace graspkit::calib
