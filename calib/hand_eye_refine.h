// SPDX-License-Identifier: MIT
// calib-private: the Ceres refinement of the hand-eye chain camera_from_target_i =
// X^-1 * P_i * B (see hand_eye.h).
//
// With corners the unknowns are X, B, optionally the camera, and (when robot noise is
// modelled) a small correction of every robot pose, base_from_gripper_i' =
// [Exp(w_i) R_i, t_i + d_i] with w_i, d_i in base axes, held to zero by a Gaussian prior
// (robot_rot, robot_trans). Corner residuals are whitened by the pixel noise. This is the
// maximum-likelihood chain when the robot's pose error rivals the pixel noise (the usual
// case): a reprojection-only fit then trades translation noise for rotation error.
// Without corners the residuals are the 6-D differences between the chain pose and the
// given camera_from_target, whitened by (pose_sigma_deg, pose_sigma_mm).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "calib/hand_eye.h"

namespace graspkit::calib {

// One view as the refinement sees it.
struct ChainView {
  Rigid base_from_gripper;                    // as reported
  Rigid p;                                    // P_i = ChainRobot(setup, base_from_gripper)
  const BoardObservation* corners = nullptr;  // null in pose-residual mode
  Rigid camera_from_target;                   // PnP or given
};

// Noise levels, one standard deviation per axis.
struct ChainNoise {
  double pixel_px = 1.0;
  double robot_rot_rad = 0;    // 0 with robot_trans_m 0: robot poses taken as exact
  double robot_trans_m = 0;
  // The camera's pose error beyond the pixel noise (a board or mount that moved, a photo
  // not taken where the robot reported), as a correction of camera_from_target_i =
  // [Exp(u_i) R, t + e_i] in camera axes; 0: none.
  double camera_rot_rad = 0;
  double camera_trans_m = 0;
  bool ModelsRobot() const { return robot_rot_rad > 0 && robot_trans_m > 0; }
  bool ModelsCamera() const { return camera_rot_rad > 0 && camera_trans_m > 0; }
};

struct ChainRefinement {
  Rigid x, b;
  Camera camera;
  bool converged = false;
  std::optional<Eigen::Matrix<double, 6, 6>> x_covariance;  // [rotation rad (parent axes), translation m]
  std::vector<std::array<double, 6>> corrections;           // per view (w, d); zeros without robot noise
  std::vector<std::array<double, 6>> camera_corrections;    // per view (u, e); zeros without camera noise
  std::vector<std::vector<double>> corner_errors_px;        // per view and corner, corrected chain, px
  std::string message;                                      // Ceres' summary
  double board_scale = 1.0;                                 // refined with free_board_scale, else 1
  std::optional<double> board_scale_std;                    // with free_board_scale and want_covariance
};

// Refines from x, b, camera. Corners are made robust by `corner_weights` (per view and
// corner, from the previous round: iteratively reweighted least squares; null = 1), the
// robot priors and pose residuals by the Ceres loss with `prior_scale` / `pose_scale` in
// whitened units (ignored with Loss::kNone). With free_board_scale (corners only) the
// board's points are also scaled by one refined factor (a board printed at 98 %).
ChainRefinement RefineChain(Setup setup, const std::vector<ChainView>& views, const std::vector<Eigen::Vector3d>& board,
                            const Rigid& x, const Rigid& b, const Camera& camera, bool free_camera,
                            const ChainNoise& noise, const std::vector<std::vector<double>>* corner_weights,
                            double pose_scale, double prior_scale, const HandEyeSolveOptions& options,
                            bool want_covariance, bool free_board_scale = false);

}  // namespace graspkit::calib
