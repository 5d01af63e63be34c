// SPDX-License-Identifier: MIT
// Eye-to-hand on industrial_calibration's real ChArUco photos (../shared/data).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "calib/hand_eye_command.h"
#include "tests/kit/test_kit.h"

namespace graspkit::calib {
namespace {

HandEyeOptions CharucoOptions(const std::filesystem::path& data) {
  HandEyeOptions options;
  options.setup = Setup::kEyeToHand;
  options.poses = data / "handeye-charuco" / "poses";
  options.images = data / "handeye-charuco" / "images";
  options.board = "charuco:5x7:0.036195:0.018256:DICT_6X6_250";
  options.intrinsics = data / "handeye-charuco" / "cal_data.yaml";
  return options;
}

// One test so that the photos are decoded and searched once (ctest runs every test in a
// process of its own).
TEST(HandEyeCharuco, MeetsTheReferenceFiguresAndRefiningIntrinsicsLowersTheError) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  std::vector<std::string> warnings;
  const Result<HandEyeProblem> problem = LoadHandEyeProblem(CharucoOptions(data), warnings);
  ASSERT_TRUE(problem) << problem.error().ToString();
  ASSERT_EQ(problem->views.size(), 16u);  // the board is found in every photo
  const Result<HandEyeSolution> s = SolveHandEye(*problem, {});
  ASSERT_TRUE(s) << s.error().ToString();
  // Converged from no initial guess; industrial_calibration's least-squares solution
  // reaches about 2.4 px, 5.3 mm, 0.89 deg.
  EXPECT_LE(s->rms_px, 2.5);
  EXPECT_LT(s->pnp_mean_mm, 5.5);
  EXPECT_LT(s->pnp_mean_deg, 0.9);
  // The poses whose chain and PnP disagree by far more than the rest are dropped.
  EXPECT_EQ(s->poses_used, 14);
  EXPECT_TRUE(s->per_pose[15].outlier);
  // TSAI's start is hundreds of pixels off on this data; the start is chosen by residual.
  EXPECT_GT(s->starts[0].median_error, 100.0);
  EXPECT_NE(s->start_method, "TSAI");
  // The camera hangs about 1.27 m out along base y, 0.29 m up (industrial_calibration's
  // guess: x -0.0196, y 1.278, z 0.284).
  EXPECT_NEAR(s->x.translation().x(), -0.02, 0.01);
  EXPECT_NEAR(s->x.translation().y(), 1.27, 0.01);
  EXPECT_NEAR(s->x.translation().z(), 0.286, 0.01);
  ASSERT_TRUE(s->std_translation_mm.has_value());
  // Issue 18: the default keeps the plain fit here (every held-out figure favours it), and
  // the stated deviations are the bootstrap's over the poses, 4-6 x the covariance's.
  EXPECT_EQ(s->noise_model, "none");
  ASSERT_TRUE(s->covariance_std_translation_mm && s->bootstrap_std_translation_mm);
  EXPECT_LT(s->covariance_std_translation_mm->maxCoeff(), 1.0);
  EXPECT_GT(s->bootstrap_std_translation_mm->minCoeff(), 2 * s->covariance_std_translation_mm->maxCoeff());
  EXPECT_EQ(*s->std_translation_mm, *s->bootstrap_std_translation_mm);
  EXPECT_LT(s->std_translation_mm->maxCoeff(), 2.0);
  ASSERT_TRUE(s->held_out.computed);
  EXPECT_GT(s->held_out.rms_px, s->rms_px);
  EXPECT_LT(s->held_out.pnp_mean_mm, 6.0);  // industrial_calibration's 6 mm, on poses the fit has not seen

  HandEyeSolveOptions refine;
  refine.robot_noise = RobotNoise::kNone;  // the same model as the default chose above
  refine.refine_intrinsics = true;
  const Result<HandEyeSolution> refined = SolveHandEye(*problem, refine);
  ASSERT_TRUE(refined) << refined.error().ToString();
  ASSERT_TRUE(refined->fixed_camera_rms_px.has_value());
  EXPECT_DOUBLE_EQ(*refined->fixed_camera_rms_px, s->rms_px);
  EXPECT_LT(refined->rms_px, *refined->fixed_camera_rms_px);
}

TEST(HandEyeCharucoCli, WritesTheResultFilesAndTheJsonReport) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  testing::TempDir tmp;
  const HandEyeOptions o = CharucoOptions(data);
  const testing::CommandResult r = testing::RunGraspkit(
      {"calib", "hand-eye", "--setup", "eye-to-hand", "--poses", o.poses.string(), "--images", o.images.string(),
       "--board", o.board, "--intrinsics", o.intrinsics.string(), "--out", (tmp / "result.yaml").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  const nlohmann::json& f = report["result"];
  EXPECT_LE(f["rms_reprojection_px"].get<double>(), 2.5);
  EXPECT_LT(f["pnp_consistency"]["mean_mm"].get<double>(), 5.5);
  EXPECT_LT(f["pnp_consistency"]["mean_deg"].get<double>(), 0.9);
  EXPECT_EQ(f["base_from_camera"]["translation_m"].size(), 3u);
  EXPECT_EQ(f["base_from_camera"]["quaternion_xyzw"].size(), 4u);
  EXPECT_EQ(f["base_from_camera"]["matrix"].size(), 4u);
  EXPECT_EQ(f["std_translation_mm"].size(), 3u);
  EXPECT_EQ(f["std_rotation_deg"].size(), 3u);
  EXPECT_EQ(f["per_pose"].size(), 16u);
  EXPECT_EQ(f["outliers"], nlohmann::json::array({"3", "15"}));
  EXPECT_FALSE(report["warnings"].empty());
  const std::string yaml = testing::ReadText(tmp / "result.yaml");
  EXPECT_NE(yaml.find("transform: base_from_camera"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("--frame-id base --child-frame-id camera"), std::string::npos) << yaml;
}

}  // namespace
}  // namespace graspkit::calib
