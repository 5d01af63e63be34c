// SPDX-License-Identifier: MIT
#include "calib/hand_eye.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "calib/hand_eye_closed_form.h"
#include "calib/hand_eye_refine.h"
#include "calib/pnp.h"

namespace graspkit::calib {
namespace {

double Median(std::vector<double> values) {
  if (values.empty()) return 0;
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  return values[mid];
}

double Rms(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0 : std::sqrt(sum / values.size());
}

// Per-view errors of (x, b): corner pixel errors, or pose errors in sigmas.
std::vector<std::vector<double>> ChainErrors(const std::vector<ChainView>& views, const std::vector<Eigen::Vector3d>& board,
                                             const Camera& camera, const Rigid& x, const Rigid& b,
                                             const HandEyeSolveOptions& options) {
  std::vector<std::vector<double>> out;
  for (const ChainView& view : views) {
    const Rigid predicted = x.inverse() * view.p * b;
    if (view.corners) {
      out.push_back(ReprojectionErrors(camera, board, *view.corners, predicted));
    } else {
      const double deg = RotationErrorDeg(predicted, view.camera_from_target) / options.pose_sigma_deg;
      const double mm = TranslationErrorMm(predicted, view.camera_from_target) / options.pose_sigma_mm;
      out.push_back({std::hypot(deg, mm)});
    }
  }
  return out;
}

std::vector<double> Flatten(const std::vector<std::vector<double>>& nested) {
  std::vector<double> flat;
  for (const auto& v : nested) flat.insert(flat.end(), v.begin(), v.end());
  return flat;
}

// Per-pose errors of the solution for every view; summary figures over the used ones.
void Evaluate(const std::vector<ChainView>& views, const std::vector<const HandEyeView*>& sources,
              const std::vector<bool>& used, const std::vector<Eigen::Vector3d>& board,
              const HandEyeSolveOptions& options, HandEyeSolution& s) {
  const std::vector<std::vector<double>> errors = ChainErrors(views, board, s.camera, s.x, s.b, options);
  s.per_pose.clear();
  std::vector<double> used_errors, all_errors, mm, deg;
  s.pnp_max_mm = s.pnp_max_deg = 0;
  s.poses_used = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    PoseError e;
    e.name = sources[i]->name;
    e.used = used[i];
    const Rigid predicted = s.x.inverse() * views[i].p * s.b;
    e.pnp_mm = TranslationErrorMm(predicted, views[i].camera_from_target);
    e.pnp_deg = RotationErrorDeg(predicted, views[i].camera_from_target);
    if (views[i].corners) {
      e.corners = static_cast<int>(views[i].corners->size());
      e.rms_px = Rms(errors[i]);
      e.residuals_px = CornerResiduals(s.camera, board, *views[i].corners, predicted);
      all_errors.insert(all_errors.end(), errors[i].begin(), errors[i].end());
      if (e.used) used_errors.insert(used_errors.end(), errors[i].begin(), errors[i].end());
    }
    if (e.used) {
      ++s.poses_used;
      mm.push_back(e.pnp_mm);
      deg.push_back(e.pnp_deg);
      s.pnp_max_mm = std::max(s.pnp_max_mm, e.pnp_mm);
      s.pnp_max_deg = std::max(s.pnp_max_deg, e.pnp_deg);
    }
    s.per_pose.push_back(e);
  }
  auto mean = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); };
  s.pnp_mean_mm = mean(mm);
  s.pnp_mean_deg = mean(deg);
  if (s.corners_used) {
    s.rms_px = Rms(used_errors);
    s.rms_all_px = Rms(all_errors);
  } else {
    s.rms_pose_mm = Rms(mm);
    s.rms_pose_deg = Rms(deg);
  }
}

// Flags outliers among the used poses (see HandEyeSolveOptions); returns how many.
int FlagOutliers(const HandEyeSolveOptions& options, bool corners, std::vector<PoseError>& poses) {
  std::vector<double> px, mm, deg;
  for (const PoseError& e : poses) {
    if (!e.used) continue;
    px.push_back(e.rms_px);
    mm.push_back(e.pnp_mm);
    deg.push_back(e.pnp_deg);
  }
  const double f = options.outlier_factor;
  const double limit_px = std::max(f * Median(px), options.outlier_min_px);
  const double limit_mm = std::max(f * Median(mm), options.outlier_min_mm);
  const double limit_deg = std::max(f * Median(deg), options.outlier_min_deg);
  int count = 0;
  for (PoseError& e : poses) {
    if (!e.used) continue;
    e.outlier = (corners && e.rms_px > limit_px) || e.pnp_mm > limit_mm || e.pnp_deg > limit_deg;
    count += e.outlier;
  }
  return count;
}

}  // namespace

const char* SetupName(Setup setup) { return setup == Setup::kEyeInHand ? "eye-in-hand" : "eye-to-hand"; }

const char* LossName(Loss loss) {
  switch (loss) {
    case Loss::kNone: return "none";
    case Loss::kHuber: return "huber";
    case Loss::kCauchy: return "cauchy";
  }
  return "?";
}

Rigid ChainRobot(Setup setup, const Rigid& base_from_gripper) {
  return setup == Setup::kEyeToHand ? base_from_gripper : base_from_gripper.inverse();
}

Status HandEyeSolveOptions::Validate() const {
  if (!(loss_scale >= 0)) return Fail(fmt::format("loss_scale is {}; it must be at least 0 (0: automatic)", loss_scale));
  if (!(outlier_factor > 1)) return Fail(fmt::format("outlier_factor is {}; it must be greater than 1", outlier_factor));
  if (!(outlier_min_px >= 0)) return Fail(fmt::format("outlier_min_px is {}; it must be at least 0", outlier_min_px));
  if (!(outlier_min_mm >= 0)) return Fail(fmt::format("outlier_min_mm is {}; it must be at least 0", outlier_min_mm));
  if (!(outlier_min_deg >= 0)) return Fail(fmt::format("outlier_min_deg is {}; it must be at least 0", outlier_min_deg));
  if (robot_noise == RobotNoise::kGiven && !(robot_rot_deg > 0 && robot_trans_mm > 0))
    return Fail(fmt::format("robot noise {} deg, {} mm; both must be positive", robot_rot_deg, robot_trans_mm));
  if (!(pose_sigma_deg > 0)) return Fail(fmt::format("pose_sigma_deg is {}; it must be positive", pose_sigma_deg));
  if (!(pose_sigma_mm > 0)) return Fail(fmt::format("pose_sigma_mm is {}; it must be positive", pose_sigma_mm));
  if (!(min_rotation_deg >= 0)) return Fail(fmt::format("min_rotation_deg is {}; it must be at least 0", min_rotation_deg));
  if (!(min_axis_spread >= 0 && min_axis_spread < 1))
    return Fail(fmt::format("min_axis_spread is {}; it must be in [0, 1)", min_axis_spread));
  return {};
}

Result<HandEyeSolution> SolveHandEye(const HandEyeProblem& problem, const HandEyeSolveOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  HandEyeSolution s;
  s.camera = problem.camera;
  std::vector<ChainView> views;
  std::vector<const HandEyeView*> sources;
  std::vector<Rigid> chain_robot, camera_from_target, robot_poses;
  const bool corners = !problem.board.empty();
  s.corners_used = corners;
  for (const HandEyeView& view : problem.views) {
    std::optional<Rigid> pose = view.camera_from_target;
    if (!pose && corners) pose = EstimateBoardPose(problem.camera, problem.board, view.corners);
    if (!pose || (corners && view.corners.empty())) {
      s.warnings.push_back(fmt::format("pose {}: no board pose (PnP failed); pose skipped", view.name));
      continue;
    }
    views.push_back({view.base_from_gripper, ChainRobot(problem.setup, view.base_from_gripper),
                     corners ? &view.corners : nullptr, *pose});
    sources.push_back(&view);
    chain_robot.push_back(views.back().p);
    camera_from_target.push_back(*pose);
    robot_poses.push_back(view.base_from_gripper);
  }
  if (views.size() < 3)
    return Fail(fmt::format("{} usable poses; hand-eye calibration needs at least 3 (10 to 20 recommended)", views.size()));
  if (views.size() < 6)
    s.warnings.push_back(fmt::format("only {} usable poses: the result is weak; 10 to 20 well-spread poses are "
                                     "recommended",
                                     views.size()));

  // Starts: every closed form, judged by the median residual through the whole chain.
  std::optional<ClosedFormResult> best;
  for (ClosedForm method : kAllClosedForms) {
    const ClosedFormResult start = SolveClosedForm(method, chain_robot, camera_from_target);
    HandEyeStart record{ClosedFormName(method), start.valid};
    if (start.valid) {
      const std::vector<double> errors = Flatten(ChainErrors(views, problem.board, s.camera, start.x, start.b, options));
      record.median_error = Median(errors);
      record.rms_error = Rms(errors);
      if (!std::isfinite(record.median_error)) record.valid = false;
    }
    if (record.valid && (!best || record.median_error < s.start_median_error)) {
      best = start;
      s.start_method = record.method;
      s.start_median_error = record.median_error;
    }
    s.starts.push_back(record);
  }
  if (!best) return Fail("no closed-form method gave a start (OpenCV failed on every one); check the poses");

  std::vector<bool> used(views.size(), true);
  auto used_views = [&] {
    std::vector<ChainView> out;
    for (size_t i = 0; i < views.size(); ++i)
      if (used[i]) out.push_back(views[i]);
    return out;
  };

  // Noise levels and loss scales, in whitened units (see hand_eye_refine.h). The robust
  // scales sit where 5 % of Gaussian inliers would lie: 2.448 sigma for a 2-D corner
  // error (Rayleigh), 3.549 sigma for a 6-D pose residual (chi, 6 dof); medians give
  // sigma robustly (Rayleigh median 1.177 sigma, chi-3 median 1.538 sigma).
  ChainNoise noise;
  const bool model_robot = corners && options.robot_noise != RobotNoise::kNone;
  auto pixel_scale = [&](const std::vector<double>& errors) { return std::max(1e-3, Median(errors) / 1.177); };
  if (corners) {
    noise.pixel_px = pixel_scale(Flatten(ChainErrors(views, problem.board, s.camera, best->x, best->b, options)));
    if (model_robot) {
      std::vector<double> pnp_errors;
      for (const ChainView& view : views) {
        const std::vector<double> e = ReprojectionErrors(s.camera, problem.board, *view.corners, view.camera_from_target);
        pnp_errors.insert(pnp_errors.end(), e.begin(), e.end());
      }
      noise.pixel_px = pixel_scale(pnp_errors);
    }
  }
  const double dof = std::sqrt(3.0 * views.size() / std::max(1.0, 3.0 * views.size() - 6.0));
  auto estimate_robot = [&](const std::vector<Rigid>& implied) {
    // Robot pose errors implied by the chain, in base axes: rotation and translation.
    std::vector<double> rot, trans;
    for (size_t i = 0; i < views.size(); ++i) {
      if (!used[i]) continue;
      rot.push_back(Eigen::AngleAxisd(implied[i].rotation() * views[i].base_from_gripper.rotation().transpose()).angle());
      trans.push_back((implied[i].translation() - views[i].base_from_gripper.translation()).norm());
    }
    noise.robot_rot_rad = std::max(1e-6, Median(rot) / 1.538 * dof);
    noise.robot_trans_m = std::max(1e-6, Median(trans) / 1.538 * dof);
    if (options.robot_noise == RobotNoise::kEstimate) {
      // The chain's disagreement is the robot's pose error and the camera's (beyond the
      // pixels) together; they are taken to be of one size, each sqrt(1/2) of the whole.
      noise.robot_rot_rad /= std::sqrt(2.0);
      noise.robot_trans_m /= std::sqrt(2.0);
      noise.camera_rot_rad = noise.robot_rot_rad;
      noise.camera_trans_m = noise.robot_trans_m;
    }
  };
  if (model_robot && options.robot_noise == RobotNoise::kGiven) {
    noise.robot_rot_rad = options.robot_rot_deg * M_PI / 180.0;
    noise.robot_trans_m = options.robot_trans_mm * 1e-3;
  } else if (model_robot) {
    // P_i = X C_i B^-1 is the robot pose the start and each view's PnP imply.
    std::vector<Rigid> implied;
    for (const ChainView& view : views) {
      const Rigid p = best->x * view.camera_from_target * best->b.inverse();
      implied.push_back(problem.setup == Setup::kEyeToHand ? p : p.inverse());
    }
    estimate_robot(implied);
  }
  const double prior_scale = 3.549;
  // The corner scale in sigmas (corners), or the pose-residual scale in sigmas.
  auto corner_scale = [&] {
    if (!corners) return options.loss_scale > 0 ? options.loss_scale : 3.549;
    return options.loss_scale > 0 ? options.loss_scale / noise.pixel_px : 2.448;
  };
  if (!corners && options.loss_scale <= 0) {
    // Pose residuals: the scale from the start's residual median (6-D chi median 2.313).
    noise.pixel_px = std::max(1e-3, Median(Flatten(ChainErrors(views, problem.board, s.camera, best->x, best->b, options))) / 2.313);
  }
  // Per-corner robust weights (IRLS), indexed like `views`; empty = weight 1.
  std::vector<std::vector<double>> weights(views.size());
  auto refine = [&](const Rigid& x, const Rigid& b, const Camera& camera, bool free_camera, bool covariance = false) {
    std::vector<std::vector<double>> used_weights;
    for (size_t i = 0; i < views.size(); ++i) {
      if (!used[i]) continue;
      used_weights.push_back(weights[i].empty() ? std::vector<double>(views[i].corners ? views[i].corners->size() : 0, 1.0)
                                                : weights[i]);
    }
    return RefineChain(problem.setup, used_views(), problem.board, x, b, camera, free_camera, noise,
                       corners ? &used_weights : nullptr, corner_scale() * noise.pixel_px, prior_scale, options,
                       covariance);
  };
  // Re-estimates the noise and the corner weights from a solution (a few rounds converge).
  auto update_noise = [&](const ChainRefinement& r) {
    if (!corners) return;
    noise.pixel_px = pixel_scale(Flatten(r.corner_errors_px));
    size_t k = 0;
    for (size_t i = 0; i < views.size(); ++i) {
      if (!used[i]) continue;
      weights[i].clear();
      for (double e : r.corner_errors_px[k++]) {
        const double z = e / noise.pixel_px, c = corner_scale();
        weights[i].push_back(options.loss == Loss::kHuber    ? (z <= c ? 1.0 : c / z)
                             : options.loss == Loss::kCauchy ? 1.0 / (1.0 + (z / c) * (z / c))
                                                             : 1.0);
      }
    }
    if (model_robot && options.robot_noise == RobotNoise::kEstimate) {
      // Both corrections of each view, as one disagreement split evenly again.
      std::vector<double> rot, trans;
      for (size_t v = 0; v < r.corrections.size(); ++v) {
        const std::array<double, 6>& c = r.corrections[v];
        const std::array<double, 6>& u = r.camera_corrections[v];
        rot.push_back(std::hypot(Eigen::Vector3d(c[0], c[1], c[2]).norm(), Eigen::Vector3d(u[0], u[1], u[2]).norm()));
        trans.push_back(std::hypot(Eigen::Vector3d(c[3], c[4], c[5]).norm(), Eigen::Vector3d(u[3], u[4], u[5]).norm()));
      }
      noise.robot_rot_rad = noise.camera_rot_rad = std::max(1e-6, Median(rot) / 1.538 * dof / std::sqrt(2.0));
      noise.robot_trans_m = noise.camera_trans_m = std::max(1e-6, Median(trans) / 1.538 * dof / std::sqrt(2.0));
    }
  };

  ChainRefinement refined = refine(best->x, best->b, s.camera, /*free_camera=*/false);
  if (!refined.converged) return Fail("the hand-eye refinement failed: " + refined.message);
  for (int round = 0; round < 2 && corners; ++round) {
    update_noise(refined);
    refined = refine(refined.x, refined.b, s.camera, /*free_camera=*/false);
    if (!refined.converged) return Fail("the hand-eye refinement failed: " + refined.message);
  }
  s.x = refined.x;
  s.b = refined.b;
  Evaluate(views, sources, used, problem.board, options, s);
  const int flagged = FlagOutliers(options, corners, s.per_pose);
  if (flagged > 0 && !options.keep_outliers && static_cast<int>(views.size()) - flagged >= 3) {
    for (size_t i = 0; i < views.size(); ++i) used[i] = !s.per_pose[i].outlier;
    refined = refine(s.x, s.b, s.camera, /*free_camera=*/false);
    if (!refined.converged) return Fail("the hand-eye refinement without the outliers failed: " + refined.message);
    update_noise(refined);
    refined = refine(refined.x, refined.b, s.camera, /*free_camera=*/false);
    if (!refined.converged) return Fail("the hand-eye refinement without the outliers failed: " + refined.message);
    s.x = refined.x;
    s.b = refined.b;
    const std::vector<PoseError> flags = s.per_pose;
    Evaluate(views, sources, used, problem.board, options, s);
    for (size_t i = 0; i < views.size(); ++i) s.per_pose[i].outlier = flags[i].outlier;
  }
  s.loss_scale = corner_scale() * noise.pixel_px;
  s.pixel_noise_px = corners ? noise.pixel_px : 0;
  s.robot_rot_deg = noise.ModelsRobot() ? noise.robot_rot_rad * 180 / M_PI : 0;
  s.robot_trans_mm = noise.ModelsRobot() ? noise.robot_trans_m * 1000 : 0;
  s.camera_rot_deg = noise.ModelsCamera() ? noise.camera_rot_rad * 180 / M_PI : 0;
  s.camera_trans_mm = noise.ModelsCamera() ? noise.camera_trans_m * 1000 : 0;
  if (options.refine_intrinsics && corners) {
    s.fixed_camera_rms_px = s.rms_px;
    s.fixed_camera_pnp_mean_mm = s.pnp_mean_mm;
    s.fixed_camera_pnp_mean_deg = s.pnp_mean_deg;
    const ChainRefinement with_camera = refine(s.x, s.b, s.camera, /*free_camera=*/true);
    if (!with_camera.converged) return Fail("the hand-eye refinement with intrinsics failed: " + with_camera.message);
    refined = with_camera;
    s.x = refined.x;
    s.b = refined.b;
    s.camera = refined.camera;
    // PnP consistency against poses re-estimated with the refined camera.
    for (ChainView& view : views)
      if (const auto pose = EstimateBoardPose(s.camera, problem.board, *view.corners)) view.camera_from_target = *pose;
    const std::vector<PoseError> flags = s.per_pose;
    Evaluate(views, sources, used, problem.board, options, s);
    for (size_t i = 0; i < views.size(); ++i) s.per_pose[i].outlier = flags[i].outlier;
  }
  // The covariance of the final solution (one more, already converged, solve).
  refined = refine(s.x, s.b, s.camera, /*free_camera=*/options.refine_intrinsics && corners, /*covariance=*/true);
  if (refined.x_covariance) {
    const Eigen::Matrix<double, 6, 6>& c = *refined.x_covariance;
    s.std_rotation_deg = Eigen::Vector3d(c.diagonal().head<3>().cwiseSqrt() * 180.0 / M_PI);
    s.std_translation_mm = Eigen::Vector3d(c.diagonal().tail<3>().cwiseSqrt() * 1000.0);
  } else {
    s.warnings.push_back("the covariance could not be computed: the data do not determine every direction of the "
                         "result (see the motion check)");
  }

  s.motion = CheckMotions(problem.setup, robot_poses, options.min_rotation_deg, options.min_axis_spread);
  s.warnings.insert(s.warnings.end(), s.motion.warnings.begin(), s.motion.warnings.end());
  for (const PoseError& e : s.per_pose) {
    if (!e.outlier) continue;
    s.warnings.push_back(fmt::format(
        "pose {}: outlier{}: {}{:.2f} mm and {:.3f} deg between its chain pose and its own PnP pose (a bad robot "
        "pose, a moved board or a wrong image/pose match?)",
        e.name, e.used ? " (kept)" : " (dropped from the final solve)",
        corners ? fmt::format("RMS {:.2f} px, ", e.rms_px) : std::string(), e.pnp_mm, e.pnp_deg));
  }
  if (corners && !model_robot) {
    // Compare the chain's per-corner noise with what PnP alone leaves: when the chain is
    // much worse, robot pose error dominates and pixel-noise covariances are optimistic.
    std::vector<double> pnp_errors;
    for (size_t i = 0; i < views.size(); ++i) {
      if (!used[i]) continue;
      const std::vector<double> e = ReprojectionErrors(s.camera, problem.board, *views[i].corners, views[i].camera_from_target);
      pnp_errors.insert(pnp_errors.end(), e.begin(), e.end());
    }
    const double pnp_px = pixel_scale(pnp_errors);
    std::vector<ChainView> final_views = used_views();
    const double chain_px = pixel_scale(Flatten(ChainErrors(final_views, problem.board, s.camera, s.x, s.b, options)));
    if (chain_px > 2.0 * pnp_px)
      s.warnings.push_back(fmt::format(
          "robot pose error dominates the residuals (the chain leaves {:.2f} px of noise per corner, each view's own "
          "PnP {:.2f} px): the standard deviations assume independent corner noise and are optimistic; "
          "--robot-noise auto models the robot error and gives realistic ones",
          chain_px, pnp_px));
  }
  if (corners && s.rms_px > 10)
    s.warnings.push_back(fmt::format("RMS reprojection error {:.1f} px is large: check the pose units, quaternion "
                                     "order and direction, the setup, and that images and poses match",
                                     s.rms_px));
  return s;
}

}  // namespace graspkit::calib
