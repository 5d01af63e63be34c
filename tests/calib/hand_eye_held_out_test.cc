// SPDX-License-Identifier: MIT
// Issue 18: held-out figures, the noise model chosen by them, and the bootstrap spread.
#include <algorithm>

#include <gtest/gtest.h>

#include "calib/hand_eye.h"
#include "calib/intrinsics.h"
#include "calib/pnp.h"
#include "calib/simulate.h"

namespace graspkit::calib {
namespace {

// The situation of issue 18's rendered set: robot pose noise and one bad pose.
Simulation NoisySetWithABadPose(uint64_t seed = 1, int poses = 20) {
  SimulationOptions o;
  o.seed = seed;
  o.poses = poses;
  o.rot_noise_deg = 0.1;
  o.trans_noise_mm = 1.0;
  o.outliers = 0.05;
  return *Simulate(o);
}

bool HasWarningStarting(const HandEyeSolution& s, const std::string& prefix) {
  return std::any_of(s.warnings.begin(), s.warnings.end(), [&](const std::string& w) { return w.rfind(prefix, 0) == 0; });
}

// The warm-started leave-one-out figure of a pose equals a cold solve without that pose
// (plain least squares, so both reach the same optimum).
TEST(HandEyeHeldOut, EachPoseIsPredictedByTheSolveWithoutIt) {
  SimulationOptions o;
  o.poses = 8;
  o.rot_noise_deg = 0.05;
  o.trans_noise_mm = 0.5;
  const Simulation sim = *Simulate(o);
  HandEyeSolveOptions options;
  options.robot_noise = RobotNoise::kNone;
  options.loss = Loss::kNone;
  options.bootstrap = 0;
  const HandEyeSolution s = *SolveHandEye(sim.problem, options);
  ASSERT_TRUE(s.held_out.computed);
  ASSERT_EQ(s.poses_used, 8);
  for (size_t k : {size_t{0}, size_t{5}}) {
    HandEyeProblem without = sim.problem;
    without.views.erase(without.views.begin() + k);
    HandEyeSolveOptions cold = options;
    cold.held_out = false;
    const HandEyeSolution w = *SolveHandEye(without, cold);
    const HandEyeView& view = sim.problem.views[k];
    const Rigid predicted = w.x.inverse() * ChainRobot(sim.problem.setup, view.base_from_gripper) * w.b;
    const std::vector<double> e = ReprojectionErrors(sim.problem.camera, sim.problem.board, view.corners, predicted);
    double sum = 0;
    for (double x : e) sum += x * x;
    EXPECT_NEAR(s.per_pose[k].held_out_px, std::sqrt(sum / e.size()), 1e-6) << "pose " << k;
    const Rigid pnp = *EstimateBoardPose(sim.problem.camera, sim.problem.board, view.corners);
    EXPECT_NEAR(s.per_pose[k].held_out_mm, TranslationErrorMm(predicted, pnp), 1e-4);
    EXPECT_NEAR(s.per_pose[k].held_out_deg, RotationErrorDeg(predicted, pnp), 1e-5);
  }
  // A pose the fit has not seen is predicted worse than the poses it has.
  EXPECT_GT(s.held_out.rms_px, s.rms_px);
  EXPECT_GT(s.held_out.pnp_mean_mm, s.pnp_mean_mm);
}

TEST(HandEyeHeldOut, DefaultPicksTheModelThatPredictsHeldOutPosesAndSaysWhy) {
  const Simulation sim = NoisySetWithABadPose();
  const HandEyeSolution s = *SolveHandEye(sim.problem, {});
  ASSERT_TRUE(s.noise_selected);
  ASSERT_EQ(s.noise_candidates.size(), 2u);
  EXPECT_EQ(s.noise_candidates[0].model, "none");
  EXPECT_EQ(s.noise_candidates[1].model, "auto");
  EXPECT_EQ(s.noise_model, "auto");
  EXPECT_LT(s.noise_candidates[1].score_deg, s.noise_candidates[0].score_deg);
  EXPECT_EQ(s.noise_reason.rfind("auto (robot and camera pose noise modelled) predicts left-out poses better: held-out "
                                 "rotation consistency ", 0), 0u) << s.noise_reason;
  // The default lands as close as the better of the two explicit models (it is one of them).
  HandEyeSolveOptions explicit_options;
  explicit_options.bootstrap = 0;
  double best = 1e9;
  for (RobotNoise model : {RobotNoise::kNone, RobotNoise::kEstimate}) {
    explicit_options.robot_noise = model;
    const HandEyeSolution e = *SolveHandEye(sim.problem, explicit_options);
    EXPECT_FALSE(e.noise_selected);
    EXPECT_TRUE(e.noise_candidates.empty());
    EXPECT_EQ(e.noise_model, model == RobotNoise::kNone ? "none" : "auto");
    best = std::min(best, TranslationErrorMm(e.x, sim.true_x));
  }
  EXPECT_LE(TranslationErrorMm(s.x, sim.true_x), best + 1e-9);
  EXPECT_EQ(s.per_pose[7].outlier, sim.outlier[7]);
}

// Over a few seeds of the rendered set's situation, the default's median error is the
// better model's.
TEST(HandEyeHeldOut, DefaultIsAsGoodAsTheBetterModelOverSeeds) {
  std::vector<double> chosen, none, modelled;
  for (uint64_t seed = 2; seed <= 6; ++seed) {
    const Simulation sim = NoisySetWithABadPose(seed, 12);
    HandEyeSolveOptions options;
    options.bootstrap = 0;
    const HandEyeSolution s = *SolveHandEye(sim.problem, options);
    chosen.push_back(RotationErrorDeg(s.x, sim.true_x));
    none.push_back(RotationErrorDeg(s.noise_candidates[0].x, sim.true_x));
    modelled.push_back(RotationErrorDeg(s.noise_candidates[1].x, sim.true_x));
  }
  for (auto* v : {&chosen, &none, &modelled}) std::sort(v->begin(), v->end());
  EXPECT_LE(chosen[2], 1.2 * std::min(none[2], modelled[2]));
}

TEST(HandEyeHeldOut, StatedDeviationIsTheLargerOfCovarianceAndBootstrapAndIsDeterministic) {
  const Simulation sim = NoisySetWithABadPose(3, 12);
  HandEyeSolveOptions options;
  options.robot_noise = RobotNoise::kEstimate;
  options.bootstrap = 16;
  const HandEyeSolution s = *SolveHandEye(sim.problem, options);
  ASSERT_TRUE(s.bootstrap_std_translation_mm && s.covariance_std_translation_mm && s.std_translation_mm);
  EXPECT_EQ(s.bootstrap_resamples, 16);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT((*s.bootstrap_std_translation_mm)(k), 0);
    EXPECT_EQ((*s.std_translation_mm)(k),
              std::max((*s.bootstrap_std_translation_mm)(k), (*s.covariance_std_translation_mm)(k)));
    EXPECT_EQ((*s.std_rotation_deg)(k),
              std::max((*s.bootstrap_std_rotation_deg)(k), (*s.covariance_std_rotation_deg)(k)));
  }
  const HandEyeSolution again = *SolveHandEye(sim.problem, options);
  EXPECT_EQ(*again.bootstrap_std_translation_mm, *s.bootstrap_std_translation_mm);
  options.bootstrap = 0;
  const HandEyeSolution off = *SolveHandEye(sim.problem, options);
  EXPECT_FALSE(off.bootstrap_std_translation_mm);
  EXPECT_EQ(*off.std_translation_mm, *off.covariance_std_translation_mm);
}

// When the other model's answer lies outside 3 stated standard deviations the output says
// plainly that the data do not determine the transform; when inside, it does not.
TEST(HandEyeHeldOut, WarnsWhenTheStatedUncertaintyDoesNotCoverTheOtherModel) {
  int warned = 0, quiet = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const Simulation sim = NoisySetWithABadPose(seed, 12);
    const HandEyeSolution s = *SolveHandEye(sim.problem, {});
    const NoiseCandidate& other = s.noise_candidates[s.noise_model == "auto" ? 0 : 1];
    const Eigen::Vector3d d = (other.x.translation() - s.x.translation()).cwiseAbs() * 1000;
    const Eigen::AngleAxisd dr(other.x.rotation() * s.x.rotation().transpose());
    const Eigen::Vector3d r = (dr.axis() * dr.angle() * 180 / M_PI).cwiseAbs();
    const bool outside = (d.array() > 3 * s.std_translation_mm->array()).any() ||
                         (r.array() > 3 * s.std_rotation_deg->array()).any();
    EXPECT_EQ(HasWarningStarting(s, "the data do not determine the transform to the stated level"), outside)
        << "seed " << seed;
    (outside ? warned : quiet)++;
  }
  EXPECT_GT(warned, 0);  // the case the issue reports occurs in this set
}

TEST(HandEyeHeldOut, TargetPosesOnlyUseThePoseFitAndStillGetHeldOutFigures) {
  const Simulation sim = NoisySetWithABadPose(1, 10);
  HandEyeProblem problem = sim.problem;
  problem.board.clear();
  for (size_t i = 0; i < problem.views.size(); ++i) {
    problem.views[i].corners = {};
    problem.views[i].camera_from_target = sim.seen_camera_from_target[i];
  }
  const HandEyeSolution s = *SolveHandEye(problem, {});
  EXPECT_EQ(s.noise_model, "none");
  EXPECT_FALSE(s.noise_selected);
  ASSERT_TRUE(s.held_out.computed);
  EXPECT_EQ(s.held_out.rms_px, -1);
  EXPECT_GT(s.held_out.pnp_mean_mm, s.pnp_mean_mm);
}

TEST(HandEyeHeldOut, NegativeBootstrapIsRejected) {
  HandEyeSolveOptions options;
  options.bootstrap = -1;
  EXPECT_EQ(options.Validate().error().ToString(), "bootstrap is -1; it must be at least 0 (0: off)");
}

Views SimulatedViews(int count) {
  SimulationOptions o;
  o.poses = count;
  o.pixel_noise_px = 0.3;
  o.rot_noise_deg = 0;
  o.trans_noise_mm = 0;
  const Simulation sim = *Simulate(o);
  Views views;
  views.image_size = cv::Size(o.camera.width, o.camera.height);
  for (const HandEyeView& v : sim.problem.views) views.views.push_back({v.name, {}, v.corners});
  return views;
}

// Intrinsics: each view posed by PnP with the camera calibrated without it.
TEST(IntrinsicsHeldOut, EachViewIsMeasuredWithTheCameraSolvedWithoutIt) {
  const Views views = SimulatedViews(8);
  const BoardSpec board = *ParseBoardSpec("chessboard:9x6:0.03");
  IntrinsicsOptions options;
  const IntrinsicsResult r = *CalibrateIntrinsics(views, board, options);
  ASSERT_GT(r.held_out_rms_px, 0);
  EXPECT_GT(r.held_out_rms_px, r.rms_px);
  EXPECT_GT(r.held_out_max_focal_change_px, 0);
  Views without = views;
  without.views.erase(without.views.begin() + 2);
  options.held_out = false;
  const IntrinsicsResult w = *CalibrateIntrinsics(without, board, options);
  EXPECT_EQ(w.held_out_rms_px, -1);
  const std::vector<Eigen::Vector3d> points = BoardPoints(board);
  const Rigid pose = *EstimateBoardPose(w.camera, points, views.views[2].corners);
  const std::vector<double> e = ReprojectionErrors(w.camera, points, views.views[2].corners, pose);
  double sum = 0;
  for (double x : e) sum += x * x;
  EXPECT_NEAR(r.images[2].held_out_px, std::sqrt(sum / e.size()), 1e-5);
}

}  // namespace
}  // namespace graspkit::calib

namespace graspkit::calib {
namespace {

// A board printed at 98 %: the data's scale is estimated and warned about; refining it
// brings the result closer to the truth and reports the figures before.
TEST(HandEyeBoardScale, APrintedBoardAt98PercentIsFoundAndRefined) {
  SimulationOptions o;
  o.poses = 15;
  o.rot_noise_deg = 0.05;
  o.trans_noise_mm = 0.5;
  o.board_print_scale = 0.98;
  const Simulation sim = *Simulate(o);
  HandEyeSolveOptions options;
  options.bootstrap = 0;
  const HandEyeSolution plain = *SolveHandEye(sim.problem, options);
  EXPECT_NEAR(plain.board_scale, 0.98, 0.006);
  ASSERT_TRUE(plain.board_scale_std);
  EXPECT_FALSE(plain.before_board_scale);
  EXPECT_TRUE(HasWarningStarting(plain, "the data want the board at 98."));
  options.refine_board_scale = true;
  const HandEyeSolution refined = *SolveHandEye(sim.problem, options);
  ASSERT_TRUE(refined.before_board_scale);
  EXPECT_EQ(refined.board_scale_applied, plain.board_scale);
  EXPECT_NEAR(refined.board_scale, 0.98, 0.003);  // the re-solve refines it a little more
  EXPECT_EQ(refined.before_board_scale->rms_px, plain.rms_px);
  EXPECT_LT(refined.rms_px, 0.8 * plain.rms_px);
  EXPECT_LT(TranslationErrorMm(refined.x, sim.true_x), 0.5 * TranslationErrorMm(plain.x, sim.true_x));
  EXPECT_FALSE(HasWarningStarting(refined, "the data want the board"));
  EXPECT_TRUE(HasWarningStarting(refined, "the board was refined to 98."));
}

TEST(HandEyeBoardScale, ABoardPrintedTrueIsLeftAlone) {
  SimulationOptions o;
  o.poses = 12;
  const Simulation sim = *Simulate(o);
  HandEyeSolveOptions options;
  options.bootstrap = 0;
  const HandEyeSolution s = *SolveHandEye(sim.problem, options);
  EXPECT_NEAR(s.board_scale, 1.0, 3 * s.board_scale_std.value_or(1));
  EXPECT_FALSE(HasWarningStarting(s, "the data want the board"));
}

}  // namespace
}  // namespace graspkit::calib
