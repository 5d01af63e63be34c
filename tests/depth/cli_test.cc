// SPDX-License-Identifier: MIT
// `graspkit scenes`, `graspkit grasp` and `eval --metric grasp3d` end to end: the real
// binary on scenes it renders, and on broken inputs.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

using testing::CommandResult;
using testing::RunGraspkit;
using testing::TempDir;
namespace fs = std::filesystem;

const fs::path kSamples = testing::SourceDir() / "samples/depth";

CommandResult Scenes(const fs::path& out, const std::vector<std::string>& extra = {}, int count = 6) {
  std::vector<std::string> args = {"scenes", "--config", (kSamples / "scenes.yaml").string(), "--count",
                                   std::to_string(count), "--out", out.string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return RunGraspkit(args);
}

std::vector<std::string> GraspArgs(const fs::path& scenes, const fs::path& out, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"grasp", "--images", (scenes / "images").string(), "--depth", (scenes / "depth").string(),
                                   "--camera", (scenes / "camera.yaml").string(), "--det", (scenes / "labels.json").string(),
                                   "--base-from-camera", (scenes / "base_from_camera.json").string(), "--rules",
                                   (kSamples / "rules.yaml").string(), "--out", out.string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// Every file below `dir` with its bytes, by relative path.
std::map<std::string, std::string> Tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), dir).string()] = testing::ReadText(entry.path());
  return files;
}

TEST(DepthCli, ScenesAreByteIdenticalWhateverTheThreadCount) {
  TempDir tmp;
  ASSERT_EQ(Scenes(tmp / "one", {"--threads", "1", "--noise", "sensor"}).exit_code, 0);
  ASSERT_EQ(Scenes(tmp / "two", {"--threads", "2", "--noise", "sensor"}).exit_code, 0);
  const auto one = Tree(tmp / "one"), two = Tree(tmp / "two");
  ASSERT_EQ(one.size(), two.size());
  for (const auto& [name, bytes] : one) {
    if (name == "labels.json.graspkit.json") continue;  // names its own output path
    EXPECT_EQ(bytes, two.at(name)) << name;
  }
  // 6 scenes: colour, 16-bit depth in millimetres, instance ids.
  EXPECT_TRUE(one.count("images/scene_000005.png"));
  const cv::Mat depth = cv::imread((tmp / "one/depth/scene_000000.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(depth.type(), CV_16U);
  EXPECT_EQ(depth.cols, 640);
  double lo, hi;
  cv::minMaxLoc(depth, &lo, &hi);
  EXPECT_EQ(lo, 0);     // sensor noise: missing readings
  EXPECT_GT(hi, 700);   // the table 0.75 m away
  EXPECT_LT(hi, 800);
}

TEST(DepthCli, RenderedScenesGraspedAndScoredWithinAFractionOfAMillimetre) {
  TempDir tmp;
  ASSERT_EQ(Scenes(tmp / "s", {}, 12).exit_code, 0);
  const CommandResult grasp = RunGraspkit(GraspArgs(tmp / "s", tmp / "g.json",
                                                    {"--arm", (kSamples / "arm-4dof.yaml").string(), "--draw",
                                                     (tmp / "drawn").string(), "--json"}));
  ASSERT_EQ(grasp.exit_code, 0) << grasp.err;
  const auto summary = nlohmann::json::parse(grasp.out)["result"];
  EXPECT_EQ(summary["found"], summary["objects"]);
  EXPECT_GT(summary["reachable"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(tmp / "drawn/scene_000000.png"));
  const auto grasps = nlohmann::json::parse(testing::ReadText(tmp / "g.json"));
  const auto& first = grasps["images"][0]["objects"][0];
  for (const char* key : {"pixel", "point_camera_m", "point_base_m", "approach", "yaw_deg", "width_m", "normal", "curvature",
                          "mean_depth_m", "order", "order_reason", "rule", "reachable", "time_ms"})
    EXPECT_TRUE(first.contains(key)) << key;
  const CommandResult eval = RunGraspkit({"eval", "--metric", "grasp3d", "--gt", (tmp / "s/truth.json").string(), "--det",
                                          (tmp / "g.json").string(), "--json"});
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const auto f = nlohmann::json::parse(eval.out)["result"];
  EXPECT_EQ(f["all"]["found_share"], 1.0);
  EXPECT_LT(f["all"]["position_error_mm"]["mean"].get<double>(), 0.6);
  EXPECT_LT(f["all"]["normal_error_deg"]["mean"].get<double>(), 0.5);
  EXPECT_EQ(f["pick_order"]["pairwise_accuracy"], 1.0);
  EXPECT_EQ(f["pick_order"]["first_pick_free_share"], 1.0);
  // The labels are an ordinary dataset: other commands read them.
  EXPECT_EQ(RunGraspkit({"info", (tmp / "s/labels.json").string()}).exit_code, 0);
}

TEST(DepthCli, LearnedPriorsAreARulesFileGraspReads) {
  TempDir tmp;
  ASSERT_EQ(Scenes(tmp / "s").exit_code, 0);
  ASSERT_EQ(RunGraspkit(GraspArgs(tmp / "s", tmp / "g.json", {"--learn-priors", (tmp / "rules.yaml").string()})).exit_code, 0);
  const std::string rules = testing::ReadText(tmp / "rules.yaml");
  EXPECT_NE(rules.find("mug: {rule: handle, prior_sigma_m:"), std::string::npos) << rules;
  const std::vector<std::string> again = {"grasp", "--depth", (tmp / "s/depth").string(), "--camera",
                                          (tmp / "s/camera.yaml").string(), "--det", (tmp / "s/labels.json").string(),
                                          "--rules", (tmp / "rules.yaml").string(), "--out", (tmp / "g2.json").string()};
  EXPECT_EQ(RunGraspkit(again).exit_code, 0);
}

TEST(DepthCli, WithoutACameraPoseTheTableIsFitted) {
  TempDir tmp;
  ASSERT_EQ(Scenes(tmp / "s").exit_code, 0);
  const CommandResult r = RunGraspkit({"grasp", "--depth", (tmp / "s/depth").string(), "--camera",
                                       (tmp / "s/camera.yaml").string(), "--det", (tmp / "s/labels.json").string(), "--out",
                                       (tmp / "g.json").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto g = nlohmann::json::parse(testing::ReadText(tmp / "g.json"));
  EXPECT_EQ(g["images"][0]["table"], "fitted (RANSAC)");
  EXPECT_TRUE(g["images"][0]["objects"][0]["point_base_m"].is_null());
  // Camera-frame points are as good as with the pose.
  const CommandResult eval = RunGraspkit({"eval", "--metric", "grasp3d", "--gt", (tmp / "s/truth.json").string(), "--det",
                                          (tmp / "g.json").string(), "--json"});
  ASSERT_EQ(eval.exit_code, 0);
  EXPECT_LT(nlohmann::json::parse(eval.out)["result"]["all"]["position_error_mm"]["median"].get<double>(), 1.0);
}

TEST(DepthCli, ADepthImageOfAnotherSizeIsRefusedOrSkipped) {
  TempDir tmp;
  ASSERT_EQ(Scenes(tmp / "s").exit_code, 0);
  cv::imwrite((tmp / "s/depth/scene_000002.png").string(), cv::Mat(240, 320, CV_16U, cv::Scalar(750)));
  const CommandResult r = RunGraspkit(GraspArgs(tmp / "s", tmp / "g.json"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("scene_000002.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("320x240"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "g.json"));
  const CommandResult lenient = RunGraspkit(GraspArgs(tmp / "s", tmp / "g.json", {"--lenient", "--json"}));
  ASSERT_EQ(lenient.exit_code, 0) << lenient.err;
  EXPECT_EQ(nlohmann::json::parse(lenient.out)["result"]["skipped_images"], 1);
}

TEST(DepthCli, MissingInputsAreNamed) {
  TempDir tmp;
  ASSERT_EQ(Scenes(tmp / "s").exit_code, 0);
  fs::remove(tmp / "s/depth/scene_000001.png");
  CommandResult r = RunGraspkit(GraspArgs(tmp / "s", tmp / "g.json"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no depth image for images/scene_000001.png"), std::string::npos) << r.err;
  std::vector<std::string> no_camera = GraspArgs(tmp / "s", tmp / "g.json");
  no_camera[6] = (tmp / "missing.yaml").string();
  r = RunGraspkit(no_camera);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("camera file not found"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "g.json"));
  testing::WriteText(tmp / "truth.json", "{\"scenes\": [{\"image\": \"a.png\", \"objects\": [");
  r = RunGraspkit({"eval", "--metric", "grasp3d", "--gt", (tmp / "truth.json").string(), "--det", (tmp / "truth.json").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not valid JSON"), std::string::npos) << r.err;
}

TEST(DepthCli, TruthMembersOfTheWrongTypeAreNamed) {
  TempDir tmp;
  testing::WriteText(tmp / "truth.json",
                     R"({"scenes": [{"image": "a.png", "objects": [{"class": "box", "id": "one", "box": [0, 0, 1, 1],)"
                     R"( "grasp_camera_m": [0, 0, 1], "approach_camera": [0, 0, 1], "normal_camera": [0, 0, -1],)"
                     R"( "top_height_m": 0.1}]}]})");
  testing::WriteText(tmp / "grasps.json", R"({"images": []})");
  const CommandResult r = RunGraspkit({"eval", "--metric", "grasp3d", "--gt", (tmp / "truth.json").string(), "--det",
                                       (tmp / "grasps.json").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("$.scenes[0].objects[0].id: expected a number"), std::string::npos) << r.err;
}

TEST(DepthCli, BadConfigurationsNameTheLineAndNothingIsWritten) {
  TempDir tmp;
  testing::WriteText(tmp / "bad.yaml", "seed: 1\nnoise:\n  model: kinect\n");
  CommandResult r = RunGraspkit({"scenes", "--config", (tmp / "bad.yaml").string(), "--out", (tmp / "s").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("noise.model must be clean or sensor"), std::string::npos) << r.err;
  testing::WriteText(tmp / "bad2.yaml", "camera:\n  fx: -5\n");
  r = RunGraspkit({"scenes", "--config", (tmp / "bad2.yaml").string(), "--out", (tmp / "s").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "s"));
  ASSERT_EQ(Scenes(tmp / "s").exit_code, 0);
  r = Scenes(tmp / "s");
  EXPECT_EQ(r.exit_code, 1) << "an existing output is not replaced without --overwrite";
  testing::WriteText(tmp / "arm.yaml", "links_m: [0.3, 0.3, 0.1]\n");
  r = RunGraspkit(GraspArgs(tmp / "s", tmp / "g.json", {"--arm", (tmp / "arm.yaml").string()}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("joints is required"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace graspkit
