// SPDX-License-Identifier: MIT
// calib-private: Ceres residuals of board corners projected into a camera.
#pragma once

#include <ceres/rotation.h>
#include <Eigen/Core>

#include "calib/camera.h"

namespace graspkit::calib {

template <typename T>
void ProjectModel(CameraModel model, const T* intrinsics, const T* p_in_camera, T* pixel) {
  if (model == CameraModel::kPinhole) {
    ProjectPinhole(intrinsics, p_in_camera, pixel);
  } else {
    ProjectFisheye(intrinsics, p_in_camera, pixel);
  }
}

// Which camera parameters an optimisation may change (OpenCV's CALIB_FIX_* flags).
struct IntrinsicsFreedom {
  bool fix_focal = false;
  bool fix_principal_point = false;
  bool fix_aspect_ratio = false;  // keeps fy / fx as it starts
  bool zero_tangent = false;      // pinhole p1 = p2 = 0
  bool fix_k3 = false;            // pinhole k3 kept as it starts
  bool fix_distortion = false;
};

// Parameter indices (into [fx, fy, cx, cy, d...]) an optimisation must hold constant.
std::vector<int> FixedIntrinsics(CameraModel model, const IntrinsicsFreedom& freedom);

// One corner of a board whose pose in the camera is an angle-axis + translation block.
// N = 4 + distortion count. `fy_over_fx` > 0 ties fy to fx (fixed aspect ratio).
template <int N>
struct BoardCornerResidual {
  BoardCornerResidual(CameraModel model, const Eigen::Vector3d& p_in_board, const Eigen::Vector2d& pixel,
                      double fy_over_fx)
      : model(model), p_in_board(p_in_board), pixel(pixel), fy_over_fx(fy_over_fx) {}

  template <typename T>
  bool operator()(const T* intrinsics, const T* camera_from_board, T* residual) const {
    const T p[3] = {T(p_in_board.x()), T(p_in_board.y()), T(p_in_board.z())};
    T q[3];
    ceres::AngleAxisRotatePoint(camera_from_board, p, q);
    for (int k = 0; k < 3; ++k) q[k] += camera_from_board[3 + k];
    T local[N];
    for (int k = 0; k < N; ++k) local[k] = intrinsics[k];
    if (fy_over_fx > 0) local[1] = local[0] * fy_over_fx;
    T projected[2];
    ProjectModel(model, local, q, projected);
    residual[0] = projected[0] - pixel.x();
    residual[1] = projected[1] - pixel.y();
    return true;
  }

  CameraModel model;
  Eigen::Vector3d p_in_board;
  Eigen::Vector2d pixel;
  double fy_over_fx;
};

}  // namespace graspkit::calib
