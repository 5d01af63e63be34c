// SPDX-License-Identifier: MIT
// Hand-eye (camera on the wrist) and eye-to-hand (camera fixed, board on the wrist)
// calibration.
//
// Every view i obeys one chain, camera_from_target_i = X^-1 * P_i * B, where
//   eye-in-hand: X = gripper_from_camera, P_i = gripper_from_base_i, B = base_from_target;
//   eye-to-hand: X = base_from_camera,    P_i = base_from_gripper_i, B = gripper_from_target.
// So X is always the camera's pose in the frame it is fixed to (the result), and B the
// board's pose in the frame it is fixed to. Robot poses come in as base_from_gripper.
//
// Solving: every closed form OpenCV has (calibrateHandEye TSAI, PARK, HORAUD, ANDREFF,
// DANIILIDIS; calibrateRobotWorldHandEye SHAH, LI) gives a start; the start with the
// smallest median chain residual wins (some methods return nonsense on real data). Ceres
// then refines X and B together over the reprojection error of every board corner (or
// over pose residuals when only target poses are given), with a robust loss.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/board.h"
#include "calib/camera.h"
#include "calib/reprojection.h"
#include "calib/transform.h"
#include "core/error.h"

namespace graspkit::calib {

enum class Setup { kEyeInHand, kEyeToHand };
const char* SetupName(Setup setup);  // "eye-in-hand" / "eye-to-hand"

enum class Loss { kNone, kHuber, kCauchy };

// How the refinement treats the robot's pose error (see hand_eye_refine.h): ignored
// (default: robot poses exact, a plain reprojection fit, which minimises the chain's pixel
// RMS), estimated from the data, or given. Modelling it is the maximum-likelihood chain
// when robot error dominates (in simulation it is markedly more accurate), but it
// minimises a different criterion, so the chain's pixel RMS rises.
// kSelect (the default) solves with kNone and kEstimate and keeps the one whose held-out
// poses (leave-one-out, see HandEyeSolveOptions::held_out) are predicted better: the
// in-sample RMS cannot choose, since kNone minimises it by construction. The criterion is
// the held-out rotation consistency (the board's orientation predicted through the chain
// against its PnP orientation), the figure least coloured by the held-out pose's own
// translation noise: in the benchmark's grid it picks the better model (`auto` there) in
// 92-100 % of the trials without outlier poses, where the held-out pixel RMS picked it in
// 67-100 % of a 12-trial sample of the 10-pose cells (bench/calib/RESULTS.md).
enum class RobotNoise { kNone, kEstimate, kGiven, kSelect };
const char* RobotNoiseName(RobotNoise noise);  // "none", "auto", "given", "held-out" (select)
const char* LossName(Loss loss);

// One robot pose and what the camera saw there.
struct HandEyeView {
  std::string name;
  Rigid base_from_gripper;
  BoardObservation corners;                 // empty when only a target pose is known
  std::optional<Rigid> camera_from_target;  // PnP of the corners, or given
};

struct HandEyeProblem {
  Setup setup = Setup::kEyeToHand;
  Camera camera;                            // unused without corners
  std::vector<Eigen::Vector3d> board;       // BoardPoints(); empty with target poses only
  std::vector<HandEyeView> views;
};

struct HandEyeSolveOptions {
  Loss loss = Loss::kHuber;
  // Where the loss starts to down-weight: px of corner error (sigmas for pose residuals);
  // 0 = automatic: where 5 % of Gaussian inliers would lie, from the median residual
  // (2.08 x median for corners, 1.53 x for 6-D pose residuals), re-estimated after the
  // first refinement. >= 0.
  double loss_scale = 0.0;
  // A pose is an outlier when its reprojection RMS, or the translation or rotation
  // between its chain pose and its PnP pose, exceeds outlier_factor x the median over the
  // poses and the matching floor below. Outliers are dropped and the chain re-solved
  // (once) unless keep_outliers.
  double outlier_factor = 3.0;      // > 1
  double outlier_min_px = 1.0;      // >= 0
  double outlier_min_mm = 2.0;      // >= 0
  double outlier_min_deg = 0.2;     // >= 0
  bool keep_outliers = false;
  RobotNoise robot_noise = RobotNoise::kSelect;
  double robot_rot_deg = 0.1;       // with kGiven: per-axis robot rotation noise; > 0
  double robot_trans_mm = 1.0;      // with kGiven: per-axis robot translation noise; > 0
  double pose_sigma_deg = 0.1;      // pose-residual weights (target-pose mode); > 0
  double pose_sigma_mm = 1.0;       //   "
  bool refine_intrinsics = false;   // also refine the camera after the fixed-camera solve
  IntrinsicsFreedom freedom;        // which camera parameters stay fixed when refining
  double min_rotation_deg = 10.0;   // degeneracy check: motions below this are "small"
  double min_axis_spread = 0.05;    // degeneracy check: see MotionCheck
  // Leave-one-out over the poses: each used pose predicted by a solve without it
  // (warm-started from the full solution, noise levels and robust weights kept).
  bool held_out = true;
  // Refine the board's scale (a board printed at 98 %): the scale the data want is always
  // estimated and reported; with this, the board is scaled by it and the solve rerun.
  bool refine_board_scale = false;
  double board_scale_warn = 0.005;  // warn when |scale - 1| exceeds this and 3 standard deviations; >= 0
  // Bootstrap over the poses: re-solves on this many resamples (with replacement) of the
  // used poses; their spread of X is reported and the larger of it and the covariance's
  // is the stated standard deviation. 0: off.
  int bootstrap = 32;               // >= 0
  uint64_t bootstrap_seed = 1;

  Status Validate() const;
};

// A closed-form start and how well it explains the data.
struct HandEyeStart {
  std::string method;  // "TSAI", ..., "LI"
  bool valid = false;  // false when OpenCV failed or returned NaN
  double median_error = 0;  // px (corners) or mm-equivalent sigmas (poses)
  double rms_error = 0;
};

struct PoseError {
  std::string name;
  int corners = 0;
  double rms_px = 0;          // through the calibrated chain; 0 without corners
  double pnp_mm = 0;          // |t(chain) - t(PnP or given)|
  double pnp_deg = 0;         // angle(R(chain)^T R(PnP or given))
  bool outlier = false;
  bool used = true;           // false for outliers dropped before the final solve
  // Leave-one-out: the pose predicted (from its reported robot pose) by the solve without
  // it; -1 when not computed. Dropped outliers are predicted by the final solve.
  double held_out_px = -1;
  double held_out_mm = -1, held_out_deg = -1;
  // Per corner through the calibrated chain: detected u, v and projected - detected du, dv (px).
  std::vector<Eigen::Vector4d> residuals_px;
};

// How well the robot motions constrain the result (see research note section 3).
struct MotionCheck {
  double max_rotation_deg = 0;     // largest relative rotation between two poses
  int pairs_above_min = 0;         // pose pairs rotating at least min_rotation_deg
  double axis_spread = 0;          // 2nd / 1st eigenvalue of sum(theta k k^T); 0 = one axis
  Eigen::Vector3d dominant_axis = Eigen::Vector3d::Zero();  // in the frame X's parent is
  std::vector<std::string> warnings;
};

// Leave-one-out figures over the used poses (see HandEyeSolveOptions::held_out).
struct HeldOutFigures {
  bool computed = false;
  double rms_px = -1;          // over every corner of the held-out poses; -1 without corners
  double pnp_mean_mm = 0, pnp_mean_deg = 0, pnp_max_mm = 0, pnp_max_deg = 0;
  double seconds = 0;          // wall time of the re-solves
};

// One noise model the default tried, and how well it predicted held-out poses.
struct NoiseCandidate {
  std::string model;           // "none" or "auto"
  HeldOutFigures held_out;
  // Over the poses both models used: the held-out mean rotation consistency (deg: the
  // criterion), the held-out RMS (px) and mean translation consistency (mm).
  double score_deg = -1, score_px = -1, score_mm = -1;
  double rms_px = -1;          // in-sample figure
  Rigid x = Rigid::Identity();
  std::optional<Eigen::Vector3d> std_translation_mm, std_rotation_deg;
};

struct HandEyeSolution {
  Rigid x = Rigid::Identity();  // camera pose: gripper_from_camera or base_from_camera
  Rigid b = Rigid::Identity();  // target pose: base_from_target or gripper_from_target
  Camera camera;                // the camera used (refined when asked)
  bool corners_used = false;    // reprojection (true) or pose residuals (false)
  double rms_px = -1;           // over every corner of the poses used, after refinement
  double rms_all_px = -1;       // over every corner of every pose, outliers included
  double rms_pose_mm = -1, rms_pose_deg = -1;  // pose-residual mode
  // Of X, along / about the parent's axes: the larger, per axis, of the covariance's and
  // the bootstrap's (when run) figures.
  std::optional<Eigen::Vector3d> std_translation_mm;
  std::optional<Eigen::Vector3d> std_rotation_deg;
  std::optional<Eigen::Vector3d> covariance_std_translation_mm, covariance_std_rotation_deg;
  std::optional<Eigen::Vector3d> bootstrap_std_translation_mm, bootstrap_std_rotation_deg;
  int bootstrap_resamples = 0;  // re-solves that converged
  HeldOutFigures held_out;
  std::string noise_model;      // "none", "auto" or "given": the model of this solution
  bool noise_selected = false;  // chosen by the held-out figure (RobotNoise::kSelect)
  std::string noise_reason;     // why, in words
  std::vector<NoiseCandidate> noise_candidates;  // with kSelect: every model tried
  // The board scale the data want (relative to the spec; 1 = as specified), from one more
  // refinement with the scale free; -1 without corners.
  double board_scale = -1;
  std::optional<double> board_scale_std;
  // With refine_board_scale: the scale applied to the board, and the figures before it.
  double board_scale_applied = 1.0;
  struct BeforeScale {
    double rms_px = -1, held_out_rms_px = -1, held_out_pnp_mean_mm = 0, held_out_pnp_mean_deg = 0;
    Rigid x = Rigid::Identity();
  };
  std::optional<BeforeScale> before_board_scale;
  double loss_scale = 0;        // the corner loss scale the final solve used, px (sigmas for poses)
  double pixel_noise_px = 0;    // pixel noise used (estimated or implied)
  double robot_rot_deg = 0, robot_trans_mm = 0;  // robot noise used; 0 when not modelled
  double camera_rot_deg = 0, camera_trans_mm = 0;  // camera pose noise used (auto); 0 when not modelled
  std::vector<HandEyeStart> starts;
  std::string start_method;
  double start_median_error = 0;
  std::vector<PoseError> per_pose;  // every usable pose, dropped outliers included
  int poses_used = 0;
  double pnp_mean_mm = 0, pnp_mean_deg = 0, pnp_max_mm = 0, pnp_max_deg = 0;
  MotionCheck motion;
  std::vector<std::string> warnings;
  // With refine_intrinsics: the fixed-camera figures, for comparison.
  std::optional<double> fixed_camera_rms_px;
  std::optional<double> fixed_camera_pnp_mean_mm, fixed_camera_pnp_mean_deg;
};

// The chain's robot transform P_i for a view (see the header comment).
Rigid ChainRobot(Setup setup, const Rigid& base_from_gripper);

// Solves from views that have corners (and a PnP pose) or a target pose. Fails with fewer
// than 3 usable views or when no closed form gives a start.
Result<HandEyeSolution> SolveHandEye(const HandEyeProblem& problem, const HandEyeSolveOptions& options);

// The relative-motion degeneracy check on its own.
MotionCheck CheckMotions(Setup setup, const std::vector<Rigid>& base_from_gripper, double min_rotation_deg,
                         double min_axis_spread);

}  // namespace graspkit::calib
