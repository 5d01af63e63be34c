// SPDX-License-Identifier: MIT
#include "calib/hand_eye.h"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <numeric>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "calib/hand_eye_closed_form.h"
#include "calib/hand_eye_refine.h"
#include "calib/pnp.h"
#include "core/random.h"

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

const char* RobotNoiseName(RobotNoise noise) {
  switch (noise) {
    case RobotNoise::kNone: return "none";
    case RobotNoise::kEstimate: return "auto";
    case RobotNoise::kGiven: return "given";
    case RobotNoise::kSelect: return "held-out";
  }
  return "?";
}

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
  if (!(board_scale_warn >= 0))
    return Fail(fmt::format("board_scale_warn is {}; it must be at least 0", board_scale_warn));
  if (bootstrap < 0) return Fail(fmt::format("bootstrap is {}; it must be at least 0 (0: off)", bootstrap));
  if (!(min_axis_spread >= 0 && min_axis_spread < 1))
    return Fail(fmt::format("min_axis_spread is {}; it must be in [0, 1)", min_axis_spread));
  return {};
}

namespace {

// One noise model's solve (options.robot_noise is not kSelect).
Result<HandEyeSolution> SolveOneModel(const HandEyeProblem& problem, const HandEyeSolveOptions& options) {
  HandEyeSolution s;
  s.noise_model = RobotNoiseName(options.robot_noise);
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
  // Re-solves on a subset of the views (indices may repeat), warm-started from the final
  // solution with its noise levels and robust weights; the camera stays fixed. Reads
  // only, so the held-out and bootstrap loops run them in parallel.
  auto resolve = [&](const std::vector<size_t>& subset) {
    std::vector<ChainView> chosen;
    std::vector<std::vector<double>> chosen_weights;
    for (size_t i : subset) {
      chosen.push_back(views[i]);
      chosen_weights.push_back(weights[i].empty() ? std::vector<double>(views[i].corners ? views[i].corners->size() : 0, 1.0)
                                                  : weights[i]);
    }
    return RefineChain(problem.setup, chosen, problem.board, s.x, s.b, s.camera, /*free_camera=*/false, noise,
                       corners ? &chosen_weights : nullptr, corner_scale() * noise.pixel_px, prior_scale, options,
                       /*want_covariance=*/false);
  };
  std::vector<size_t> used_indices;
  for (size_t i = 0; i < views.size(); ++i)
    if (used[i]) used_indices.push_back(i);
  if (options.held_out && used_indices.size() >= 4) {
    // Leave-one-out: each used pose predicted from its reported robot pose by the solve
    // without it; a pose dropped as an outlier is predicted by the final solve.
    const auto begin = std::chrono::steady_clock::now();
    std::vector<std::optional<std::pair<Rigid, Rigid>>> without(views.size());
    tbb::parallel_for(size_t{0}, used_indices.size(), [&](size_t k) {
      std::vector<size_t> subset;
      for (size_t j : used_indices)
        if (j != used_indices[k]) subset.push_back(j);
      const ChainRefinement r = resolve(subset);
      if (r.converged) without[used_indices[k]] = std::make_pair(r.x, r.b);
    });
    std::vector<double> held_px, held_mm, held_deg;
    bool complete = true;
    for (size_t i = 0; i < views.size(); ++i) {
      if (used[i] && !without[i]) {
        complete = false;
        continue;
      }
      const Rigid& x = used[i] ? without[i]->first : s.x;
      const Rigid& b = used[i] ? without[i]->second : s.b;
      const Rigid predicted = x.inverse() * views[i].p * b;
      PoseError& e = s.per_pose[i];
      e.held_out_mm = TranslationErrorMm(predicted, views[i].camera_from_target);
      e.held_out_deg = RotationErrorDeg(predicted, views[i].camera_from_target);
      if (corners) {
        const std::vector<double> px = ReprojectionErrors(s.camera, problem.board, *views[i].corners, predicted);
        e.held_out_px = Rms(px);
        if (used[i]) held_px.insert(held_px.end(), px.begin(), px.end());
      }
      if (!used[i]) continue;
      held_mm.push_back(e.held_out_mm);
      held_deg.push_back(e.held_out_deg);
    }
    if (complete) {
      HeldOutFigures& h = s.held_out;
      h.computed = true;
      h.rms_px = corners ? Rms(held_px) : -1;
      h.pnp_mean_mm = std::accumulate(held_mm.begin(), held_mm.end(), 0.0) / held_mm.size();
      h.pnp_mean_deg = std::accumulate(held_deg.begin(), held_deg.end(), 0.0) / held_deg.size();
      h.pnp_max_mm = *std::max_element(held_mm.begin(), held_mm.end());
      h.pnp_max_deg = *std::max_element(held_deg.begin(), held_deg.end());
      h.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    } else {
      s.warnings.push_back("a leave-one-out re-solve did not converge: no held-out figures");
    }
  }
  if (options.bootstrap > 0 && used_indices.size() >= 4) {
    // Bootstrap over the poses: the spread of X over resolves on resampled pose sets
    // (with replacement, at least 3 distinct poses), about the full solution.
    std::vector<std::optional<Eigen::Matrix<double, 6, 1>>> deltas(options.bootstrap);
    tbb::parallel_for(0, options.bootstrap, [&](int k) {
      RandomStream random(options.bootstrap_seed, "hand-eye bootstrap", k);
      std::vector<size_t> subset;
      for (int attempt = 0; attempt < 20; ++attempt) {
        subset.clear();
        std::vector<bool> seen(views.size(), false);
        int distinct = 0;
        for (size_t n = 0; n < used_indices.size(); ++n) {
          const size_t i = used_indices[random.UniformInt(0, static_cast<int64_t>(used_indices.size()) - 1)];
          subset.push_back(i);
          distinct += !seen[i];
          seen[i] = true;
        }
        if (distinct >= 3) break;
      }
      const ChainRefinement r = resolve(subset);
      if (!r.converged) return;
      Eigen::Matrix<double, 6, 1> d;
      const Eigen::AngleAxisd dr(r.x.rotation() * s.x.rotation().transpose());
      d.head<3>() = dr.axis() * dr.angle() * 180.0 / M_PI;
      d.tail<3>() = (r.x.translation() - s.x.translation()) * 1000.0;
      deltas[k] = d;
    });
    Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
    int count = 0;
    for (const auto& d : deltas)
      if (d) sum += d->cwiseAbs2(), ++count;
    s.bootstrap_resamples = count;
    if (count >= 2) {
      const Eigen::Matrix<double, 6, 1> std_dev = (sum / count).cwiseSqrt();
      s.bootstrap_std_rotation_deg = Eigen::Vector3d(std_dev.head<3>());
      s.bootstrap_std_translation_mm = Eigen::Vector3d(std_dev.tail<3>());
    }
  }
  // The covariance of the final solution (one more, already converged, solve).
  refined = refine(s.x, s.b, s.camera, /*free_camera=*/options.refine_intrinsics && corners, /*covariance=*/true);
  if (refined.x_covariance) {
    const Eigen::Matrix<double, 6, 6>& c = *refined.x_covariance;
    s.covariance_std_rotation_deg = Eigen::Vector3d(c.diagonal().head<3>().cwiseSqrt() * 180.0 / M_PI);
    s.covariance_std_translation_mm = Eigen::Vector3d(c.diagonal().tail<3>().cwiseSqrt() * 1000.0);
    s.std_rotation_deg = s.covariance_std_rotation_deg;
    s.std_translation_mm = s.covariance_std_translation_mm;
    if (s.bootstrap_std_rotation_deg) {
      s.std_rotation_deg = s.std_rotation_deg->cwiseMax(*s.bootstrap_std_rotation_deg);
      s.std_translation_mm = s.std_translation_mm->cwiseMax(*s.bootstrap_std_translation_mm);
    }
  } else {
    s.warnings.push_back("the covariance could not be computed: the data do not determine every direction of the "
                         "result (see the motion check)");
  }

  if (corners) {
    // The board scale the data want: one more refinement with the scale free.
    std::vector<std::vector<double>> used_weights;
    for (size_t i : used_indices)
      used_weights.push_back(weights[i].empty() ? std::vector<double>(views[i].corners->size(), 1.0) : weights[i]);
    const ChainRefinement r = RefineChain(problem.setup, used_views(), problem.board, s.x, s.b, s.camera,
                                          /*free_camera=*/false, noise, &used_weights, corner_scale() * noise.pixel_px,
                                          prior_scale, options, /*want_covariance=*/true, /*free_board_scale=*/true);
    if (r.converged) {
      s.board_scale = r.board_scale;
      s.board_scale_std = r.board_scale_std;
      const double off = std::abs(s.board_scale - 1);
      if (!options.refine_board_scale && off > options.board_scale_warn && off > 3 * s.board_scale_std.value_or(0))
        s.warnings.push_back(fmt::format(
            "the data want the board at {:.2f} % of its specified size (scale {:.4f} +- {:.4f}): a board printed at "
            "another scale? Measure the printed spacing and put it in the board spec, or pass --refine-board-scale",
            100 * s.board_scale, s.board_scale, s.board_scale_std.value_or(0)));
    }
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
          "PnP {:.2f} px): the covariance's standard deviations assume independent corner noise and are "
          "optimistic; {}",
          chain_px, pnp_px,
          s.bootstrap_std_translation_mm ? "the stated ones are the bootstrap's over the poses where larger"
                                         : "the bootstrap over the poses (--bootstrap) or --robot-noise auto gives "
                                           "realistic ones"));
  }
  if (corners && s.rms_px > 10)
    s.warnings.push_back(fmt::format("RMS reprojection error {:.1f} px is large: check the pose units, quaternion "
                                     "order and direction, the setup, and that images and poses match",
                                     s.rms_px));
  return s;
}

// Held-out figures of a solution over the poses `both` marks.
struct HeldOutScore {
  double deg = 0, mm = 0, px = -1;
};
HeldOutScore Score(const HandEyeSolution& s, const std::vector<bool>& both) {
  HeldOutScore out;
  double sum_px = 0;
  int poses = 0, corners = 0;
  for (size_t i = 0; i < s.per_pose.size(); ++i) {
    if (!both[i]) continue;
    const PoseError& e = s.per_pose[i];
    out.deg += e.held_out_deg;
    out.mm += e.held_out_mm;
    ++poses;
    sum_px += e.held_out_px * e.held_out_px * e.corners;
    corners += e.corners;
  }
  if (poses > 0) out.deg /= poses, out.mm /= poses;
  if (corners > 0) out.px = std::sqrt(sum_px / corners);
  return out;
}

NoiseCandidate Candidate(const HandEyeSolution& s, const HeldOutScore& score) {
  NoiseCandidate c;
  c.model = s.noise_model;
  c.held_out = s.held_out;
  c.score_deg = score.deg;
  c.score_px = score.px;
  c.score_mm = score.mm;
  c.rms_px = s.rms_px;
  c.x = s.x;
  c.std_translation_mm = s.std_translation_mm;
  c.std_rotation_deg = s.std_rotation_deg;
  return c;
}

// One board: the chosen (or given) noise model.
Result<HandEyeSolution> SolveWithBoard(const HandEyeProblem& problem, const HandEyeSolveOptions& options) {
  if (options.robot_noise != RobotNoise::kSelect) return SolveOneModel(problem, options);
  HandEyeSolveOptions one = options;
  one.robot_noise = RobotNoise::kNone;
  if (problem.board.empty()) {
    // Target poses only: there is no robot-noise model to choose.
    GRASPKIT_TRY(HandEyeSolution s, SolveOneModel(problem, one));
    s.noise_reason = "target poses only: the pose-residual fit (no robot-noise model without corners)";
    return s;
  }
  one.held_out = true;
  Result<HandEyeSolution> plain = SolveOneModel(problem, one);
  one.robot_noise = RobotNoise::kEstimate;
  Result<HandEyeSolution> modelled = SolveOneModel(problem, one);
  if (!plain && !modelled) return plain;
  if (!plain || !modelled || !plain->held_out.computed || !modelled->held_out.computed) {
    // Too few poses for held-out figures, or one model failed: the other, or the plain fit.
    HandEyeSolution s = !modelled ? *plain : !plain ? *modelled : *plain;
    s.noise_reason = !plain || !modelled
                         ? fmt::format("the {} model failed: {}", !plain ? "none" : "auto",
                                       (!plain ? plain : modelled).error().ToString())
                         : "too few poses for held-out figures: the plain reprojection fit";
    return s;
  }
  std::vector<bool> both(plain->per_pose.size());
  for (size_t i = 0; i < both.size(); ++i) both[i] = plain->per_pose[i].used && modelled->per_pose[i].used;
  const HeldOutScore plain_score = Score(*plain, both), modelled_score = Score(*modelled, both);
  const bool pick_modelled = modelled_score.deg < plain_score.deg;
  HandEyeSolution s = pick_modelled ? *modelled : *plain;
  const HandEyeSolution& other = pick_modelled ? *plain : *modelled;
  const HeldOutScore& mine = pick_modelled ? modelled_score : plain_score;
  const HeldOutScore& theirs = pick_modelled ? plain_score : modelled_score;
  s.noise_selected = true;
  s.noise_candidates = {Candidate(*plain, plain_score), Candidate(*modelled, modelled_score)};
  s.noise_reason = fmt::format(
      "{} predicts left-out poses better: held-out rotation consistency {:.3f} deg against {:.3f} deg for {} "
      "(translation {:.2f} mm against {:.2f} mm, RMS {:.3f} px against {:.3f} px; over the {} poses both used)",
      pick_modelled ? "auto (robot and camera pose noise modelled)" : "none (robot poses exact)", mine.deg,
      theirs.deg, pick_modelled ? "none" : "auto", mine.mm, theirs.mm, mine.px, theirs.px,
      std::count(both.begin(), both.end(), true));
  // Does the stated uncertainty cover the other model's answer? Per axis of X's parent.
  if (s.std_translation_mm && s.std_rotation_deg) {
    const Eigen::AngleAxisd dr(other.x.rotation() * s.x.rotation().transpose());
    const Eigen::Vector3d d_rot = dr.axis() * dr.angle() * 180.0 / M_PI;
    const Eigen::Vector3d d_mm = (other.x.translation() - s.x.translation()) * 1000.0;
    const Eigen::Vector3d z_rot = d_rot.cwiseAbs().cwiseQuotient(s.std_rotation_deg->cwiseMax(1e-9));
    const Eigen::Vector3d z_mm = d_mm.cwiseAbs().cwiseQuotient(s.std_translation_mm->cwiseMax(1e-9));
    Eigen::Index worst_rot, worst_mm;
    const double max_rot = z_rot.maxCoeff(&worst_rot), max_mm = z_mm.maxCoeff(&worst_mm);
    if (std::max(max_rot, max_mm) > 3.0) {
      static const char* kAxes = "xyz";
      const bool translation = max_mm >= max_rot;
      const int axis = static_cast<int>(translation ? worst_mm : worst_rot);
      s.warnings.push_back(fmt::format(
          "the data do not determine the transform to the stated level: the other noise model ({}) gives a result "
          "{:.2f} mm and {:.3f} deg away, {:.1f} standard deviations along {} {} of the result's parent frame; more "
          "poses that rotate the {} about axes perpendicular to {} (and a wider spread of rotation axes) would fix it",
          other.noise_model, d_mm.norm(), dr.angle() * 180.0 / M_PI, std::max(max_rot, max_mm),
          translation ? "the translation's" : "the rotation about", kAxes[axis],
          problem.setup == Setup::kEyeInHand ? "gripper" : "board on the gripper", kAxes[axis]));
    }
  }
  return s;
}

}  // namespace

Result<HandEyeSolution> SolveHandEye(const HandEyeProblem& problem, const HandEyeSolveOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  if (!options.refine_board_scale || problem.board.empty()) return SolveWithBoard(problem, options);
  // Board refinement: solve, scale the board by the factor the data want, solve again.
  HandEyeSolveOptions plain = options;
  plain.refine_board_scale = false;
  GRASPKIT_TRY(const HandEyeSolution first, SolveWithBoard(problem, plain));
  if (first.board_scale <= 0) return first;
  HandEyeProblem scaled = problem;
  for (Eigen::Vector3d& p : scaled.board) p *= first.board_scale;
  HandEyeSolveOptions quiet = plain;
  quiet.board_scale_warn = 1e9;  // the scale is applied: no advice to apply it
  GRASPKIT_TRY(HandEyeSolution s, SolveWithBoard(scaled, quiet));
  s.board_scale_applied = first.board_scale;
  s.board_scale *= first.board_scale;  // relative to the spec again
  if (s.board_scale_std) s.board_scale_std = *s.board_scale_std * first.board_scale;
  s.before_board_scale = HandEyeSolution::BeforeScale{first.rms_px, first.held_out.rms_px, first.held_out.pnp_mean_mm,
                                                      first.held_out.pnp_mean_deg, first.x};
  if (std::abs(first.board_scale - 1) > options.board_scale_warn)
    s.warnings.push_back(fmt::format("the board was refined to {:.2f} % of its specified size (scale {:.4f}): check "
                                     "the printed spacing; the spec's size is what every other tool will assume",
                                     100 * first.board_scale, first.board_scale));
  return s;
}

}  // namespace graspkit::calib
