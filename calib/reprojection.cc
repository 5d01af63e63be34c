// SPDX-License-Identifier: MIT
#include "calib/reprojection.h"

namespace graspkit::calib {

std::vector<int> FixedIntrinsics(CameraModel model, const IntrinsicsFreedom& freedom) {
  std::vector<int> fixed;
  if (freedom.fix_focal) {  // two push_backs: GCC 12 warns falsely (-Wstringop-overflow) on insert of a list
    fixed.push_back(0);
    fixed.push_back(1);
  }
  if (freedom.fix_aspect_ratio && !freedom.fix_focal) fixed.push_back(1);
  if (freedom.fix_principal_point) fixed.insert(fixed.end(), {2, 3});
  const int distortion = DistortionCount(model);
  if (freedom.fix_distortion) {
    for (int k = 0; k < distortion; ++k) fixed.push_back(4 + k);
    return fixed;
  }
  if (model == CameraModel::kPinhole) {
    if (freedom.zero_tangent) fixed.insert(fixed.end(), {6, 7});
    if (freedom.fix_k3) fixed.push_back(8);
  }
  return fixed;
}

}  // namespace graspkit::calib
