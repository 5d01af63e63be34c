// SPDX-License-Identifier: MIT
#include "calib/hand_eye.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "calib/hand_eye_closed_form.h"
#include "calib/pnp.h"
#include "calib/simulate.h"

namespace graspkit::calib {
namespace {

SimulationOptions Noiseless(Setup setup, int poses = 10) {
  SimulationOptions o;
  o.setup = setup;
  o.poses = poses;
  o.rot_noise_deg = 0;
  o.trans_noise_mm = 0;
  o.pixel_noise_px = 0;
  return o;
}

class BothSetups : public ::testing::TestWithParam<Setup> {};

// Every OpenCV closed form, fed through hand_eye_closed_form.h's direction handling,
// recovers the true transform from perfect data in both mountings: the convention test
// the research note asks for before touching real data.
TEST_P(BothSetups, EveryClosedFormRecoversTheTruthFromPerfectData) {
  const Simulation sim = *Simulate(Noiseless(GetParam()));
  std::vector<Rigid> p, c;
  for (size_t i = 0; i < sim.problem.views.size(); ++i) {
    p.push_back(ChainRobot(GetParam(), sim.problem.views[i].base_from_gripper));
    c.push_back(sim.true_camera_from_target[i]);
  }
  for (ClosedForm method : kAllClosedForms) {
    const ClosedFormResult r = SolveClosedForm(method, p, c);
    ASSERT_TRUE(r.valid) << ClosedFormName(method);
    EXPECT_LT(RotationErrorDeg(r.x, sim.true_x), 1e-4) << ClosedFormName(method);
    EXPECT_LT(TranslationErrorMm(r.x, sim.true_x), 1e-3) << ClosedFormName(method);
    EXPECT_LT(TranslationErrorMm(r.b, sim.true_b), 1e-3) << ClosedFormName(method);
  }
}

TEST_P(BothSetups, RefinementIsExactOnPerfectCorners) {
  const Simulation sim = *Simulate(Noiseless(GetParam()));
  const Result<HandEyeSolution> s = SolveHandEye(sim.problem, {});
  ASSERT_TRUE(s) << s.error().ToString();
  EXPECT_LT(RotationErrorDeg(s->x, sim.true_x), 1e-6);
  EXPECT_LT(TranslationErrorMm(s->x, sim.true_x), 1e-5);
  EXPECT_LT(s->rms_px, 1e-6);
  EXPECT_EQ(s->poses_used, 10);
}

TEST_P(BothSetups, OutlierPosesAreFlaggedDroppedAndDoNotSpoilTheResult) {
  SimulationOptions o = Noiseless(GetParam(), 20);
  o.rot_noise_deg = 0.05;
  o.trans_noise_mm = 0.5;
  o.pixel_noise_px = 0.3;
  o.outliers = 0.1;
  const Simulation sim = *Simulate(o);
  const Result<HandEyeSolution> s = SolveHandEye(sim.problem, {});
  ASSERT_TRUE(s) << s.error().ToString();
  for (size_t i = 0; i < sim.outlier.size(); ++i) {
    EXPECT_EQ(s->per_pose[i].outlier, sim.outlier[i]) << "pose " << i;
    EXPECT_EQ(s->per_pose[i].used, !sim.outlier[i]) << "pose " << i;
  }
  EXPECT_EQ(s->poses_used, 18);
  EXPECT_LT(RotationErrorDeg(s->x, sim.true_x), 0.5);
  EXPECT_LT(TranslationErrorMm(s->x, sim.true_x), 5.0);
  const auto dropped = std::count_if(s->warnings.begin(), s->warnings.end(), [](const std::string& w) {
    return w.find("outlier (dropped from the final solve)") != std::string::npos;
  });
  EXPECT_EQ(dropped, 2);
}

TEST_P(BothSetups, TargetPosesAloneGiveTheTransform) {
  const Simulation sim = *Simulate(Noiseless(GetParam()));
  HandEyeProblem problem = sim.problem;
  problem.board.clear();
  for (size_t i = 0; i < problem.views.size(); ++i) {
    problem.views[i].corners = {};
    problem.views[i].camera_from_target = sim.true_camera_from_target[i];
  }
  const Result<HandEyeSolution> s = SolveHandEye(problem, {});
  ASSERT_TRUE(s) << s.error().ToString();
  EXPECT_FALSE(s->corners_used);
  EXPECT_LT(RotationErrorDeg(s->x, sim.true_x), 1e-5);
  EXPECT_LT(TranslationErrorMm(s->x, sim.true_x), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Setups, BothSetups, ::testing::Values(Setup::kEyeInHand, Setup::kEyeToHand));

// The median error over a few seeds, with and without the robot-noise model.
TEST(HandEye, ModellingRobotNoiseBeatsPlainReprojectionWhenPoseNoiseDominates) {
  std::vector<double> plain, modelled;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SimulationOptions o;
    o.seed = seed;
    o.rot_noise_deg = 0.1;
    o.trans_noise_mm = 1.0;
    const Simulation sim = *Simulate(o);
    HandEyeSolveOptions options;
    options.robot_noise = RobotNoise::kNone;
    plain.push_back(RotationErrorDeg(SolveHandEye(sim.problem, options)->x, sim.true_x));
    options.robot_noise = RobotNoise::kEstimate;
    modelled.push_back(RotationErrorDeg(SolveHandEye(sim.problem, options)->x, sim.true_x));
  }
  std::sort(plain.begin(), plain.end());
  std::sort(modelled.begin(), modelled.end());
  EXPECT_LT(modelled[2], 0.7 * plain[2]);
}

// auto models the robot's and the camera's pose errors as one size (the simulation's
// case): the estimated levels come out near the simulated ones, and only auto sets them.
TEST(HandEye, AutoNoiseEstimatesRobotAndCameraPoseNoise) {
  std::vector<double> robot_deg, camera_deg, camera_mm;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SimulationOptions o;
    o.seed = seed;
    o.poses = 15;
    o.rot_noise_deg = 0.3;
    o.trans_noise_mm = 2.0;
    const Simulation sim = *Simulate(o);
    HandEyeSolveOptions options;
    options.robot_noise = RobotNoise::kEstimate;
    const HandEyeSolution s = *SolveHandEye(sim.problem, options);
    robot_deg.push_back(s.robot_rot_deg);
    camera_deg.push_back(s.camera_rot_deg);
    camera_mm.push_back(s.camera_trans_mm);
    options.robot_noise = RobotNoise::kGiven;
    EXPECT_EQ(SolveHandEye(sim.problem, options)->camera_rot_deg, 0);
  }
  EXPECT_EQ(robot_deg, camera_deg);  // one size for both, by design
  std::sort(camera_deg.begin(), camera_deg.end());
  std::sort(camera_mm.begin(), camera_mm.end());
  EXPECT_GT(camera_deg[2], 0.3 / 3);
  EXPECT_LT(camera_deg[2], 0.3 * 3);
  EXPECT_GT(camera_mm[2], 2.0 / 4);
  EXPECT_LT(camera_mm[2], 2.0 * 4);
}

TEST(HandEye, StandardDeviationsMatchTheErrorsWhenTheNoiseModelIsRight) {
  // Pixel noise only: the reprojection model is exact, so |error| / std should be O(1).
  std::vector<double> ratios;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    SimulationOptions o = Noiseless(Setup::kEyeInHand, 12);
    o.seed = seed;
    o.pixel_noise_px = 0.5;
    const Simulation sim = *Simulate(o);
    const HandEyeSolution s = *SolveHandEye(sim.problem, {});
    ASSERT_TRUE(s.std_translation_mm.has_value());
    const Eigen::Vector3d error = (s.x.translation() - sim.true_x.translation()) * 1000;
    for (int k = 0; k < 3; ++k) ratios.push_back(std::abs(error(k)) / (*s.std_translation_mm)(k));
  }
  std::sort(ratios.begin(), ratios.end());
  // |N(0,1)| has median 0.674; allow a factor of two either way for 24 samples.
  EXPECT_GT(ratios[ratios.size() / 2], 0.674 / 2);
  EXPECT_LT(ratios[ratios.size() / 2], 0.674 * 2);
}

TEST(HandEye, RotationsAboutOneAxisAreReportedAsDegenerate) {
  std::vector<Rigid> poses;
  for (int i = 0; i < 6; ++i)
    poses.push_back(MakeRigid(AxisAngle(Eigen::Vector3d::UnitZ(), 0.3 * i), Eigen::Vector3d(0.4, 0.1 * i, 0.3)));
  const MotionCheck check = CheckMotions(Setup::kEyeToHand, poses, 10.0, 0.05);
  EXPECT_LT(check.axis_spread, 1e-9);
  ASSERT_EQ(check.warnings.size(), 1u);
  EXPECT_EQ(check.warnings[0],
            "rotation axes of the robot motions are nearly parallel (axis spread 0.000, under 0.05): they all turn about "
            "(0.000, 0.000, 1.000) in the base frame, so the camera's translation along that axis in the base frame is "
            "unobservable and the rotation about it weakly determined; rotate about at least two different axes");
}

TEST(HandEye, SmallRotationsAreReported) {
  std::vector<Rigid> poses;
  for (int i = 0; i < 5; ++i)
    poses.push_back(MakeRigid(AxisAngle(Eigen::Vector3d(i % 2, 1 - i % 2, 0.3), 0.01 * i), Eigen::Vector3d(0.4, 0, 0.3)));
  const MotionCheck check = CheckMotions(Setup::kEyeInHand, poses, 10.0, 0.05);
  ASSERT_FALSE(check.warnings.empty());
  EXPECT_EQ(check.warnings[0].rfind("rotations too small: the largest rotation between two poses is 2.", 0), 0u)
      << check.warnings[0];
}

TEST(HandEye, TooFewPosesIsAnError) {
  Simulation sim = *Simulate(Noiseless(Setup::kEyeInHand, 3));
  sim.problem.views.pop_back();
  const Result<HandEyeSolution> s = SolveHandEye(sim.problem, {});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().ToString(), "2 usable poses; hand-eye calibration needs at least 3 (10 to 20 recommended)");
}

TEST(HandEye, FewPosesAreSolvedWithAWarning) {
  const Simulation sim = *Simulate(Noiseless(Setup::kEyeInHand, 4));
  const Result<HandEyeSolution> s = SolveHandEye(sim.problem, {});
  ASSERT_TRUE(s);
  EXPECT_NE(std::find(s->warnings.begin(), s->warnings.end(),
                      "only 4 usable poses: the result is weak; 10 to 20 well-spread poses are recommended"),
            s->warnings.end());
}

TEST(HandEye, RefiningIntrinsicsRecoversAWrongFocalLength) {
  SimulationOptions o = Noiseless(Setup::kEyeToHand, 15);
  o.pixel_noise_px = 0.1;
  Simulation sim = *Simulate(o);
  sim.problem.camera.fx *= 1.01;
  sim.problem.camera.fy *= 1.01;
  HandEyeSolveOptions options;
  options.refine_intrinsics = true;
  const Result<HandEyeSolution> s = SolveHandEye(sim.problem, options);
  ASSERT_TRUE(s) << s.error().ToString();
  ASSERT_TRUE(s->fixed_camera_rms_px.has_value());
  EXPECT_LT(s->rms_px, 0.5 * *s->fixed_camera_rms_px);
  EXPECT_NEAR(s->camera.fx, 1000.0, 1.0);
}

TEST(HandEyeOptions, ValidateNamesFieldValueAndRule) {
  HandEyeSolveOptions o;
  o.outlier_factor = 0.5;
  EXPECT_EQ(o.Validate().error().ToString(), "outlier_factor is 0.5; it must be greater than 1");
  o = {};
  o.loss_scale = -1;
  EXPECT_EQ(o.Validate().error().ToString(), "loss_scale is -1; it must be at least 0 (0: automatic)");
}

}  // namespace
}  // namespace graspkit::calib
