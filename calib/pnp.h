// SPDX-License-Identifier: MIT
// The board's pose from one view's corners (PnP), for starts and consistency checks.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "calib/board.h"
#include "calib/camera.h"
#include "calib/transform.h"

namespace graspkit::calib {

// camera_from_target from corners: IPPE for the planar board, then Levenberg-Marquardt
// on the reprojection error. nullopt when there are fewer than 4 corners or PnP fails.
std::optional<Rigid> EstimateBoardPose(const Camera& camera, const std::vector<Eigen::Vector3d>& board,
                                       const BoardObservation& corners);

// Pixel errors |project(camera_from_target * board[id]) - pixel| of every corner; a
// corner behind the camera counts as kBehindCameraPx.
inline constexpr double kBehindCameraPx = 1e6;
std::vector<double> ReprojectionErrors(const Camera& camera, const std::vector<Eigen::Vector3d>& board,
                                       const BoardObservation& corners, const Rigid& camera_from_target);

// Per corner: the detected pixel (u, v) and projected minus detected (du, dv), for
// pictures of the residuals; corners behind the camera are left out.
std::vector<Eigen::Vector4d> CornerResiduals(const Camera& camera, const std::vector<Eigen::Vector3d>& board,
                                             const BoardObservation& corners, const Rigid& camera_from_target);

}  // namespace graspkit::calib
