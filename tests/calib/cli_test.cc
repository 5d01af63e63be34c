// SPDX-License-Identifier: MIT
// `graspkit calib ...` end to end: the real binary on data `calib simulate` writes.
#include <cmath>
#include <sstream>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

using testing::RunGraspkit;
using testing::TempDir;

namespace fs = std::filesystem;

testing::CommandResult Simulate(const fs::path& out, const std::vector<std::string>& extra = {}, int poses = 12) {
  std::vector<std::string> args = {"calib", "simulate", "--setup", "eye-in-hand", "--poses", std::to_string(poses),
                                   "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return RunGraspkit(args);
}

std::vector<std::string> HandEyeArgs(const fs::path& sim, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"calib", "hand-eye", "--setup", "eye-in-hand", "--poses", (sim / "poses").string(),
                                   "--corners", (sim / "corners.json").string(), "--intrinsics",
                                   (sim / "camera.yaml").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(CalibCli, SimulateThenHandEyeRecoversTheTruth) {
  TempDir tmp;
  ASSERT_EQ(Simulate(tmp / "sim").exit_code, 0);
  const testing::CommandResult r = RunGraspkit(HandEyeArgs(tmp / "sim", {"--json", "--out", (tmp / "he.yaml").string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json result = nlohmann::json::parse(r.out)["result"];
  EXPECT_EQ(result["transform"], "gripper_from_camera");
  const std::string truth = testing::ReadText(tmp / "sim" / "truth.yaml");
  // truth.yaml: "translation_m: [x, y, z]" of gripper_from_camera comes first.
  const size_t at = truth.find("translation_m: [");
  ASSERT_NE(at, std::string::npos);
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(truth.c_str() + at, "translation_m: [%lf, %lf, %lf]", &x, &y, &z), 3);
  const auto& t = result["gripper_from_camera"]["translation_m"];
  EXPECT_NEAR(t[0].get<double>(), x, 0.01);
  EXPECT_NEAR(t[1].get<double>(), y, 0.01);
  EXPECT_NEAR(t[2].get<double>(), z, 0.01);
  EXPECT_TRUE(fs::exists(tmp / "he.yaml"));
  // Issue 18: held-out figures, the chosen noise model with both candidates, both spreads.
  ASSERT_TRUE(result["held_out"].is_object());
  EXPECT_GT(result["held_out"]["rms_reprojection_px"].get<double>(), result["rms_reprojection_px"].get<double>());
  EXPECT_TRUE(result["noise_selection"]["selected_by_held_out"].get<bool>());
  EXPECT_EQ(result["noise_selection"]["candidates"].size(), 2u);
  const std::string model = result["noise_selection"]["model"];
  EXPECT_TRUE(model == "none" || model == "auto") << model;
  EXPECT_EQ(result["uncertainty"]["bootstrap_resamples"], 32);
  EXPECT_EQ(result["uncertainty"]["bootstrap_std_translation_mm"].size(), 3u);
  EXPECT_TRUE(result["per_pose"][0].contains("held_out_px"));
  EXPECT_NE(testing::ReadText(tmp / "he.yaml").find("held_out:"), std::string::npos);
  // Text: the held-out line and the choice with its reason; the explicit flags still work.
  const testing::CommandResult text = RunGraspkit(HandEyeArgs(tmp / "sim", {"--robot-noise", "none", "--bootstrap", "0"}));
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("held out (leave-one-out, each pose predicted without it; the honest figures): RMS "),
            std::string::npos) << text.out;
  EXPECT_NE(text.out.find("noise model: none\n"), std::string::npos) << text.out;
  const testing::CommandResult chosen = RunGraspkit(HandEyeArgs(tmp / "sim", {"--no-held-out", "--robot-noise", "auto"}));
  ASSERT_EQ(chosen.exit_code, 0) << chosen.err;
  EXPECT_EQ(chosen.out.find("held out ("), std::string::npos);
  const testing::CommandResult defaulted = RunGraspkit(HandEyeArgs(tmp / "sim"));
  EXPECT_NE(defaulted.out.find(" predicts left-out poses better: held-out rotation consistency "), std::string::npos)
      << defaulted.out;
  // The output is not replaced without --overwrite.
  const testing::CommandResult again = RunGraspkit(HandEyeArgs(tmp / "sim", {"--out", (tmp / "he.yaml").string()}));
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_EQ(again.err, "graspkit: error: " + (tmp / "he.yaml").string() + ": output exists (use --overwrite to replace it)\n");
}

// Issue 18: a board printed at 98 % seen by a small camera; the scale is found and refined.
TEST(CalibCli, PrintedBoardScaleIsEstimatedAndRefined) {
  TempDir tmp;
  const testing::CommandResult sim = Simulate(
      tmp / "sim", {"--board", "chessboard:10x10:0.0254", "--camera", "640,480,550,550,320,240", "--board-print-scale",
                    "0.98", "--rot-noise", "0.05", "--trans-noise", "0.5"}, 15);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_NE(testing::ReadText(tmp / "sim" / "camera.yaml").find("640"), std::string::npos);
  const testing::CommandResult r =
      RunGraspkit(HandEyeArgs(tmp / "sim", {"--json", "--refine-board-scale", "--bootstrap", "0"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json scale = nlohmann::json::parse(r.out)["result"]["board_scale"];
  EXPECT_TRUE(scale["refined"].get<bool>());
  EXPECT_NEAR(scale["estimate"].get<double>(), 0.98, 0.006);
  // Refining lowers the held-out error (the board is what the photos show).
  EXPECT_LT(nlohmann::json::parse(r.out)["result"]["held_out"]["rms_reprojection_px"].get<double>(),
            scale["before"]["held_out_rms_reprojection_px"].get<double>());
  EXPECT_EQ(RunGraspkit({"calib", "simulate", "--setup", "eye-in-hand", "--camera", "640,480", "--out",
                         (tmp / "bad").string()})
                .exit_code,
            2);
}

TEST(CalibCli, RenderedImagesGiveIntrinsicsAndHandEye) {
  TempDir tmp;
  ASSERT_EQ(
      Simulate(tmp / "sim", {"--render", "--board", "charuco:7x5:0.04:0.03:DICT_5X5_100", "--pixel-noise", "0"}, 8).exit_code,
      0);
  const testing::CommandResult intrinsics =
      RunGraspkit({"calib", "intrinsics", "--images", (tmp / "sim" / "images").string(), "--board",
                   "charuco:7x5:0.04:0.03:DICT_5X5_100", "--json", "--out", (tmp / "camera.yaml").string(), "--ros-out",
                   (tmp / "camera_info.yaml").string()});
  ASSERT_EQ(intrinsics.exit_code, 0) << intrinsics.err;
  const nlohmann::json camera = nlohmann::json::parse(intrinsics.out)["result"]["camera"];
  EXPECT_NEAR(camera["fx"].get<double>(), 1000.0, 5.0);
  EXPECT_NEAR(camera["cx"].get<double>(), 639.5, 5.0);
  EXPECT_GT(nlohmann::json::parse(intrinsics.out)["result"]["held_out"]["rms_reprojection_px"].get<double>(), 0.0);
  EXPECT_NE(RunGraspkit({"calib", "intrinsics", "--images", (tmp / "sim" / "images").string(), "--board",
                         "charuco:7x5:0.04:0.03:DICT_5X5_100"})
                .out.find("held out (leave-one-out over the views, the honest figure): RMS "),
            std::string::npos);
  const testing::CommandResult he = RunGraspkit(
      {"calib", "hand-eye", "--setup", "eye-in-hand", "--poses", (tmp / "sim" / "poses").string(), "--images",
       (tmp / "sim" / "images").string(), "--board", "charuco:7x5:0.04:0.03:DICT_5X5_100", "--intrinsics",
       (tmp / "camera_info.yaml").string(), "--json"});
  ASSERT_EQ(he.exit_code, 0) << he.err;
  EXPECT_LT(nlohmann::json::parse(he.out)["result"]["rms_reprojection_px"].get<double>(), 5.0);
}

TEST(CalibCli, BadBoardSpecIsAUsageProblemNamingTheSpec) {
  const testing::CommandResult r = RunGraspkit({"calib", "intrinsics", "--images", ".", "--board", "chessboard:9x6"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "graspkit: error: board spec 'chessboard:9x6': 2 fields, a chessboard spec has 3 (expected "
            "chessboard:COLSxROWS:SQUARE_M, circles:COLSxROWS:SPACING_M[:asymmetric], "
            "charuco:SQUARESXxSQUARESY:SQUARE_M:MARKER_M:DICT_NAME or modified-circles:COLSxROWS:SPACING_M)\n");
}

TEST(CalibCli, ImagesWithoutTheBoardAreNamedAndNothingIsWritten) {
  TempDir tmp;
  ASSERT_EQ(Simulate(tmp / "sim", {}, 3).exit_code, 0);
  fs::create_directories(tmp / "images");
  for (const char* name : {"0", "1", "2"})
    cv::imwrite((tmp / "images" / (std::string(name) + ".png")).string(), cv::Mat(1024, 1280, CV_8U, cv::Scalar(200)));
  const testing::CommandResult r = RunGraspkit(
      {"calib", "hand-eye", "--setup", "eye-in-hand", "--poses", (tmp / "sim" / "poses").string(), "--images",
       (tmp / "images").string(), "--board", "chessboard:9x6:0.03", "--intrinsics",
       (tmp / "sim" / "camera.yaml").string(), "--out", (tmp / "he.yaml").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (tmp / "images").string() +
                       ": board chessboard:9x6:0.03 found in 0 of 3 images; hand-eye calibration needs at least 3 (not "
                       "found in 0.png, 1.png, 2.png)\n");
  EXPECT_FALSE(fs::exists(tmp / "he.yaml"));
}

TEST(CalibCli, TooFewPosesWithTheBoardIsAnError) {
  TempDir tmp;
  ASSERT_EQ(Simulate(tmp / "sim", {}, 3).exit_code, 0);
  nlohmann::json corners = nlohmann::json::parse(testing::ReadText(tmp / "sim" / "corners.json"));
  corners["views"][2]["ids"] = nlohmann::json::array();
  corners["views"][2]["pixels"] = nlohmann::json::array();
  testing::WriteText(tmp / "sim" / "corners.json", corners.dump());
  const testing::CommandResult r = RunGraspkit(HandEyeArgs(tmp / "sim"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (tmp / "sim" / "corners.json").string() +
                       ": board chessboard:9x6:0.03 found in 2 of 3 views; hand-eye calibration needs at least 3 (not "
                       "found in 2)\n");
}

TEST(CalibCli, MismatchedPoseAndViewCountsAreAnError) {
  TempDir tmp;
  ASSERT_EQ(Simulate(tmp / "sim").exit_code, 0);
  testing::WriteText(tmp / "poses.csv", "0.5,0,0.3,0,0,0,1\n0.5,0.1,0.3,0,0,0,1\n0.4,0,0.3,0,0,0,1\n");
  std::vector<std::string> args = HandEyeArgs(tmp / "sim");
  args[5] = (tmp / "poses.csv").string();
  const testing::CommandResult r = RunGraspkit(args);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (tmp / "poses.csv").string() + ": mismatched pose/view counts: 3 robot poses in " +
                       (tmp / "poses.csv").string() + ", 12 views in " + (tmp / "sim" / "corners.json").string() +
                       " (unnamed poses are matched by order)\n");
}

TEST(CalibCli, NonUnitQuaternionAndNanInAPoseFileAreErrors) {
  TempDir tmp;
  ASSERT_EQ(Simulate(tmp / "sim").exit_code, 0);
  const fs::path pose = tmp / "sim" / "poses" / "4.yaml";
  testing::WriteText(pose, "x: 0.5\ny: 0\nz: 0.4\nqx: 0\nqy: 0\nqz: 0\nqw: 2\n");
  testing::CommandResult r = RunGraspkit(HandEyeArgs(tmp / "sim"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + pose.string() +
                       ": quaternion (qx 0, qy 0, qz 0, qw 2) has norm 2, not 1 (check the quaternion order and the "
                       "values)\n");
  testing::WriteText(pose, "x: 0.5\ny: .nan\nz: 0.4\nqx: 0\nqy: 0\nqz: 0\nqw: 1\n");
  r = RunGraspkit(HandEyeArgs(tmp / "sim"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + pose.string() + ": y is nan (not a finite number)\n");
}

TEST(CalibCli, HelpStatesTheConventions) {
  const testing::CommandResult r = RunGraspkit({"calib", "hand-eye", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("base_from_gripper"), std::string::npos);
  EXPECT_NE(r.out.find("xyzw"), std::string::npos);
  EXPECT_NE(r.out.find("--pose-units"), std::string::npos);
}

Eigen::Vector3d PointOf(int i, const double (&pts)[6][3]) { return Eigen::Vector3d(pts[i][0], pts[i][1], pts[i][2]); }

// The fetch-robot thesis' object-centre-to-base step: calibrate from points, then apply.
TEST(CalibCli, PointsThenApply) {
  TempDir tmp;
  // Points in the camera frame and, through -90 deg about z then 120 deg about y and
  // (-130, 0, 310) mm, in the base frame (mm, named, given in different orders).
  const double c = std::cos(2 * M_PI / 3), s = std::sin(2 * M_PI / 3);
  const Eigen::Matrix3d r = (Eigen::Matrix3d() << 0, 1, 0, -1, 0, 0, 0, 0, 1).finished() *
                            (Eigen::Matrix3d() << c, 0, s, 0, 1, 0, -s, 0, c).finished();
  std::ostringstream camera, base;
  camera << "name,x,y,z\n";
  base << "name,x,y,z\n";
  const double pts[6][3] = {{0, 0, 500}, {100, 0, 600}, {0, 120, 550}, {-90, 40, 700}, {60, -80, 450}, {-20, -30, 800}};
  camera.precision(17);
  base.precision(17);
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d p(pts[i][0], pts[i][1], pts[i][2]);
    const Eigen::Vector3d q = r * PointOf(5 - i, pts) + Eigen::Vector3d(-130, 0, 310);
    camera << "p" << i << "," << p.x() << "," << p.y() << "," << p.z() << "\n";
    base << "p" << 5 - i << "," << q.x() << "," << q.y() << "," << q.z() << "\n";
  }
  testing::WriteText(tmp / "camera.csv", camera.str());
  testing::WriteText(tmp / "base.csv", base.str());
  const testing::CommandResult fit = RunGraspkit({"calib", "points", "--camera", (tmp / "camera.csv").string(), "--base",
                                                  (tmp / "base.csv").string(), "--units", "mm", "--out",
                                                  (tmp / "base_from_camera.yaml").string()});
  ASSERT_EQ(fit.exit_code, 0) << fit.err;
  const testing::CommandResult applied =
      RunGraspkit({"calib", "apply", "--transform", (tmp / "base_from_camera.yaml").string(), "--point", "0", "0", "500",
                   "--units", "mm", "--json"});
  ASSERT_EQ(applied.exit_code, 0) << applied.err;
  const nlohmann::json xyz = nlohmann::json::parse(applied.out)["result"]["points"][0]["xyz"];
  const Eigen::Vector3d expected = r * Eigen::Vector3d(0, 0, 500) + Eigen::Vector3d(-130, 0, 310);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(xyz[k].get<double>(), expected[k], 0.01);
}

}  // namespace
}  // namespace graspkit
