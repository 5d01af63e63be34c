// SPDX-License-Identifier: MIT
// `graspkit infer` and `graspkit eval --model` end to end: outputs, the timing log that
// eval --metric latency reads, model-assisted labels, and bad input (corrupt models,
// images that do not decode, wrong sizes and class lists) refused with nothing written.
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

using testing::ReadText;
using testing::RunGraspkit;
using testing::SourceDir;
using testing::TempDir;
using testing::WriteText;
namespace fs = std::filesystem;

std::string TestModel(const std::string& name) { return (SourceDir() / "tests/infer/models" / name).string(); }
std::string Tabletop() { return (SourceDir() / "samples/tabletop/labelme").string(); }

TEST(InferCli, CheckSaysWhatItFoundAndDid) {
  const auto r = RunGraspkit({"infer", "--check", TestModel("yolov8-seg.onnx")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("OpenCV DNN on the file as it is: OpenCV DNN cannot import the model"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("cut the graph at the raw head"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("recognised: yolov8-seg raw per-level maps, 2 classes"), std::string::npos) << r.out;
}

TEST(InferCli, DatasetToCocoResultsWithTimingsThatEvalReads) {
  TempDir dir;
  const auto r = RunGraspkit({"infer", "--model", TestModel("yolov8-detect.onnx"), "--images", Tabletop(), "--out",
                              (dir / "det.json").string(), "--timings", (dir / "t.csv").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto results = nlohmann::json::parse(ReadText(dir / "det.json"));
  ASSERT_TRUE(results.is_array());
  ASSERT_GT(results.size(), 10u);
  EXPECT_TRUE(results[0].contains("image_id") && results[0].contains("bbox") && results[0].contains("score"));
  const auto latency = RunGraspkit({"eval", "--metric", "latency", "--det", (dir / "t.csv").string(), "--json"});
  ASSERT_EQ(latency.exit_code, 0) << latency.err;
  const auto rows = nlohmann::json::parse(latency.out)["result"]["rows"];
  ASSERT_GE(rows.size(), 5u);
  EXPECT_EQ(rows[0]["stage"], "read");
  EXPECT_EQ(rows[0]["count"], 10);  // the ten tabletop photos
}

// One image at a time or two forward streams at once: the same bytes.
TEST(InferCli, OutputDoesNotDependOnThreadsOrStreams) {
  TempDir dir;
  std::string first;
  for (const char* threads : {"1", "2"}) {
    const auto out = (dir / (std::string("det") + threads + ".json")).string();
    const auto r = RunGraspkit({"infer", "--model", TestModel("yolov8-seg.onnx"), "--images", Tabletop(), "--out", out,
                                "--threads", threads, "--streams", threads, "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    if (first.empty()) first = ReadText(out);
    else EXPECT_EQ(ReadText(out), first);
  }
  EXPECT_GT(first.size(), 1000u);
}

TEST(InferCli, LabelsForALabellingToolCarryScores) {
  TempDir dir;
  const auto r = RunGraspkit({"infer", "--model", TestModel("yolov8-obb.onnx"), "--images", Tabletop(), "--out",
                              (dir / "pred").string(), "--to", "labelme", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto label = nlohmann::json::parse(ReadText(dir / "pred" / "tabletop_01.json"));
  ASSERT_FALSE(label["shapes"].empty());
  EXPECT_EQ(label["imageWidth"], 640);
}

TEST(InferCli, FolderOfImagesToDotaTask1) {
  TempDir dir;
  fs::create_directories(dir / "photos");
  fs::copy_file(SourceDir() / "samples/tabletop/labelme/tabletop_01.jpg", dir / "photos" / "a.jpg");
  const auto r = RunGraspkit({"infer", "--model", TestModel("yolov8-obb.onnx"), "--images", (dir / "photos").string(),
                              "--out", (dir / "task1").string(), "--to", "dota-task1", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "task1" / "Task1_class0.txt") || fs::exists(dir / "task1" / "Task1_class1.txt"));
}

// VOC per-class files as the devkit reads them: read back by eval, the same mAP as the
// detections scored in memory by eval --model.
TEST(InferCli, VocDetectionFilesScoreAsTheInMemoryDetections) {
  TempDir dir;
  const std::string model = (SourceDir() / "samples/models/tabletop-yolov8.onnx").string();
  const auto r = RunGraspkit({"infer", "--model", model, "--images", Tabletop(), "--out", (dir / "voc").string(), "--to",
                              "voc-det", "--conf", "0.001", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "voc" / "comp4_det_test_bottle.txt"));
  const auto files = RunGraspkit({"eval", "--det", (dir / "voc").string(), "--gt", Tabletop(), "--metric", "voc",
                                  "--json"});
  ASSERT_EQ(files.exit_code, 0) << files.err;
  const auto in_memory = RunGraspkit({"eval", "--model", model, "--gt", Tabletop(), "--metric", "voc", "--json",
                                      "--quiet"});
  ASSERT_EQ(in_memory.exit_code, 0) << in_memory.err;
  const double a = nlohmann::json::parse(files.out)["result"]["mAP"].get<double>();
  const double b = nlohmann::json::parse(in_memory.out)["result"]["mAP"].get<double>();
  EXPECT_NEAR(a, b, 1e-12);
  EXPECT_GT(a, 0.0);
}

TEST(InferCli, TruncatedModelIsRefusedAndNothingWritten) {
  TempDir dir;
  const std::string bytes = ReadText(TestModel("yolov8-detect.onnx"));
  WriteText(dir / "cut.onnx", bytes.substr(0, bytes.size() / 3));
  const auto r = RunGraspkit({"infer", "--model", (dir / "cut.onnx").string(), "--images", Tabletop(), "--out",
                              (dir / "det.json").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cut.onnx: not an ONNX model"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "det.json"));
}

TEST(InferCli, FileThatIsNoModelIsRefused) {
  TempDir dir;
  WriteText(dir / "model.onnx", "this is a text file\n");
  const auto r = RunGraspkit({"infer", "--check", (dir / "model.onnx").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("model.onnx: not an ONNX model"), std::string::npos) << r.err;
}

TEST(InferCli, ImageThatDoesNotDecodeStopsTheRunOrIsSkippedWhenLenient) {
  TempDir dir;
  fs::create_directories(dir / "photos");
  fs::copy_file(SourceDir() / "samples/tabletop/labelme/tabletop_01.jpg", dir / "photos" / "a.jpg");
  WriteText(dir / "photos" / "b.jpg", "not a jpeg");
  const std::vector<std::string> base = {"infer", "--model", TestModel("yolov8-detect.onnx"), "--images",
                                         (dir / "photos").string(), "--quiet"};
  auto strict = base;
  strict.insert(strict.end(), {"--out", (dir / "strict.json").string()});
  const auto r = RunGraspkit(strict);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("b.jpg: the image does not decode"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "strict.json"));
  auto lenient = base;
  lenient.insert(lenient.end(), {"--out", (dir / "lenient.json").string(), "--lenient"});
  const auto l = RunGraspkit(lenient);
  ASSERT_EQ(l.exit_code, 0) << l.err;
  EXPECT_NE(l.out.find("1 images skipped (unreadable or not decodable)"), std::string::npos) << l.out;
  EXPECT_TRUE(fs::exists(dir / "lenient.json"));
}

TEST(InferCli, WrongInputSizeAndClassCountAreRefused) {
  TempDir dir;
  const auto size = RunGraspkit({"infer", "--model", TestModel("yolov8-detect.onnx"), "--images", Tabletop(), "--out",
                                 (dir / "d.json").string(), "--imgsz", "640"});
  EXPECT_EQ(size.exit_code, 1);
  EXPECT_NE(size.err.find("--imgsz 640x640 is not the export's input size 320x320"), std::string::npos) << size.err;
  WriteText(dir / "names.txt", "a\nb\n");
  const auto classes = RunGraspkit({"infer", "--model", TestModel("yolov8-detect.onnx"), "--images", Tabletop(),
                                    "--out", (dir / "d.json").string(), "--classes", (dir / "names.txt").string()});
  EXPECT_EQ(classes.exit_code, 1);
  EXPECT_NE(classes.err.find("--classes lists 2 names but the model has 3 classes"), std::string::npos) << classes.err;
  EXPECT_FALSE(fs::exists(dir / "d.json"));
}

TEST(InferCli, UnknownOutputKindIsRefusedBeforeRunning) {
  TempDir dir;
  const auto r = RunGraspkit({"infer", "--model", TestModel("yolov8-detect.onnx"), "--images", Tabletop(), "--out",
                              (dir / "d").string(), "--to", "pascal"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--to 'pascal'"), std::string::npos) << r.err;
}

TEST(InferCli, ExistingOutputIsKeptWithoutOverwrite) {
  TempDir dir;
  WriteText(dir / "det.json", "[]");
  const auto r = RunGraspkit({"infer", "--model", TestModel("yolov8-detect.onnx"), "--images", Tabletop(), "--out",
                              (dir / "det.json").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(ReadText(dir / "det.json"), "[]");
}

// The bundled detector on composite scenes it was not trained on (training used seeds 11
// and 12): mAP@0.5 of at least 0.8, and eval --model gives the figures of infer + eval.
TEST(InferCli, BundledModelScoresOnUnseenScenesAndEvalModelEqualsInferThenEval) {
  TempDir dir;
  const auto scenes = RunGraspkit({"composite", "--objects", Tabletop(), "--backgrounds",
                                   (SourceDir() / "samples/synthesis/backgrounds").string(), "--count", "40", "--out",
                                   (dir / "scenes").string(), "--to", "coco", "--config",
                                   (SourceDir() / "samples/synthesis/composite.yaml").string(), "--seed", "2024",
                                   "--quiet"});
  ASSERT_EQ(scenes.exit_code, 0) << scenes.err;
  const std::string model = (SourceDir() / "samples/models/tabletop-yolov8.onnx").string();
  const auto in_one = RunGraspkit({"eval", "--model", model, "--gt", (dir / "scenes").string(), "--metric", "coco",
                                   "--json", "--quiet"});
  ASSERT_EQ(in_one.exit_code, 0) << in_one.err;
  const auto one = nlohmann::json::parse(in_one.out)["result"]["stats"];
  EXPECT_GE(one["AP50"].get<double>(), 0.8) << in_one.out;
  const auto infer = RunGraspkit({"infer", "--model", model, "--images", (dir / "scenes").string(), "--out",
                                  (dir / "det.json").string(), "--conf", "0.001", "--quiet"});
  ASSERT_EQ(infer.exit_code, 0) << infer.err;
  const auto separate = RunGraspkit({"eval", "--det", (dir / "det.json").string(), "--gt", (dir / "scenes").string(),
                                     "--metric", "coco", "--json"});
  ASSERT_EQ(separate.exit_code, 0) << separate.err;
  const auto two = nlohmann::json::parse(separate.out)["result"]["stats"];
  for (const char* key : {"AP", "AP50", "AP75", "AR100"}) {
    EXPECT_NEAR(one[key].get<double>(), two[key].get<double>(), 1e-9) << key;
  }
}

}  // namespace
}  // namespace graspkit

namespace graspkit {
namespace {

// Two shards' coco-results hold exactly the detections of one run (image ids included),
// each a valid results list of its own images, and each records its shard beside it.
TEST(InferCli, TwoShardsHoldTheDetectionsOfOneRun) {
  TempDir dir;
  const std::string model = (SourceDir() / "samples/models/tabletop-yolov8.onnx").string();
  auto run = [&](const std::string& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"infer", "--model", model, "--images", Tabletop(), "--out", (dir / out).string(),
                                     "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = RunGraspkit(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  run("one.json", {});
  run("s0.json", {"--shard", "0/2"});
  run("s1.json", {"--shard", "1/2"});
  const auto one = nlohmann::json::parse(ReadText(dir / "one.json"));
  ASSERT_GT(one.size(), 10u);
  std::multiset<std::string> whole, shards;
  for (const auto& d : one) whole.insert(d.dump());
  std::set<int64_t> images[2];
  const std::string names[2] = {"s0.json", "s1.json"};
  for (int k = 0; k < 2; ++k) {
    const auto part = nlohmann::json::parse(ReadText(dir / names[k]));
    EXPECT_GT(part.size(), 0u);
    EXPECT_LT(part.size(), one.size());
    for (const auto& d : part) {
      shards.insert(d.dump());
      images[k].insert(d.at("image_id").get<int64_t>());
    }
    const auto config = nlohmann::json::parse(ReadText(dir / (names[k] + ".graspkit.json")));
    EXPECT_EQ(config.at("shard").at("index"), k);
    EXPECT_EQ(config.at("shard").at("count"), 2);
    EXPECT_EQ(config.at("shard").at("items").size(), 5u);  // 10 photos
  }
  EXPECT_EQ(shards, whole);
  for (int64_t id : images[0]) EXPECT_EQ(images[1].count(id), 0u) << "image " << id << " in both shards";
  // The two shards are one run: the same run hash.
  EXPECT_EQ(nlohmann::json::parse(ReadText(dir / "s0.json.graspkit.json")).at("shard").at("run"),
            nlohmann::json::parse(ReadText(dir / "s1.json.graspkit.json")).at("shard").at("run"));
}

}  // namespace
}  // namespace graspkit
