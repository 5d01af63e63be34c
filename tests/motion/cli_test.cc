// SPDX-License-Identifier: MIT
// graspkit track and eval --metric mot end to end: the real binary on the fixture
// sequences, on datasets with track ids, and on broken inputs.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

using testing::RunGraspkit;
using testing::TempDir;
namespace fs = std::filesystem;

const fs::path kData = testing::SourceDir() / "tests/motion/data";

TEST(MotionCli, EvalMotPrintsTrackEvalsFigures) {
  const auto r = RunGraspkit({"eval", "--metric", "mot", "--gt", (kData / "busy_gt.txt").string(), "--det",
                              (kData / "busy_tracks.txt").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto got = nlohmann::json::parse(r.out)["result"]["combined"];
  const auto want = nlohmann::json::parse(testing::ReadText(kData / "expected.json"))["busy"];
  for (const char* key : {"HOTA", "DetA", "AssA", "LocA", "MOTA", "MOTP", "IDF1", "IDP", "IDR"})
    EXPECT_NEAR(got[key].get<double>(), want[key].get<double>(), 1e-9) << key;
  EXPECT_EQ(got["IDSW"].get<double>(), want["IDSW"].get<double>());
}

TEST(MotionCli, EvalMotPairsSequencesOfFolders) {
  TempDir dir;
  for (const char* name : {"busy", "crossing"}) {
    fs::create_directories(dir / "split" / name / "gt");
    fs::copy_file(kData / (std::string(name) + "_gt.txt"), dir / "split" / name / "gt" / "gt.txt");
    testing::WriteText(dir / "split" / name / "seqinfo.ini", "[Sequence]\nname=x\nseqLength=90\n");
    fs::create_directories(dir / "tracker" / "data");
    fs::copy_file(kData / (std::string(name) + "_tracks.txt"), dir / "tracker" / "data" / (std::string(name) + ".txt"));
  }
  const auto r = RunGraspkit({"eval", "--metric", "mot", "--gt", (dir / "split").string(), "--det",
                              (dir / "tracker").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(r.out)["result"];
  ASSERT_EQ(result["sequences"].size(), 2u);
  EXPECT_EQ(result["sequences"][0]["sequence"], "busy");
  EXPECT_EQ(result["sequences"][0]["frames"], 90);  // seqinfo.ini's length
  const auto want = nlohmann::json::parse(testing::ReadText(kData / "expected.json"));
  EXPECT_NEAR(result["sequences"][1]["HOTA"].get<double>(), want["crossing"]["HOTA"].get<double>(), 1e-9);
  EXPECT_EQ(result["combined"]["CLR_TP"].get<double>(),
            want["busy"]["TP"].get<double>() + want["crossing"]["TP"].get<double>());
  // A results folder missing a sequence is refused by name.
  fs::remove(dir / "tracker" / "data" / "crossing.txt");
  const auto missing = RunGraspkit({"eval", "--metric", "mot", "--gt", (dir / "split").string(), "--det",
                                    (dir / "tracker").string()});
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("no results for sequence 'crossing'"), std::string::npos) << missing.err;
}

TEST(MotionCli, TrackWritesMotResultsAndScoresThem) {
  TempDir dir;
  const auto r = RunGraspkit({"track", "--det", (kData / "crossing_tracks.txt").string(), "--out",
                              (dir / "tracks.txt").string(), "--method", "bytetrack", "--gt",
                              (kData / "crossing_gt.txt").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto result = nlohmann::json::parse(r.out)["result"];
  EXPECT_EQ(result["method"], "bytetrack");
  EXPECT_GT(result["scores"]["combined"]["IDF1"].get<double>(), 0.9);
  // The file written scores the same through eval.
  const auto e = RunGraspkit({"eval", "--metric", "mot", "--gt", (kData / "crossing_gt.txt").string(), "--det",
                              (dir / "tracks.txt").string(), "--json"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NEAR(nlohmann::json::parse(e.out)["result"]["combined"]["IDF1"].get<double>(),
              result["scores"]["combined"]["IDF1"].get<double>(), 1e-12);
  // An existing output is kept without --overwrite.
  const auto again = RunGraspkit({"track", "--det", (kData / "crossing_tracks.txt").string(), "--out",
                                  (dir / "tracks.txt").string()});
  EXPECT_NE(again.exit_code, 0);
}

TEST(MotionCli, TrackWritesTrackIdsIntoADataset) {
  TempDir dir;
  // A COCO dataset of three frames, one object moving right.
  nlohmann::json coco = {{"images", nlohmann::json::array()}, {"annotations", nlohmann::json::array()},
                         {"categories", {{{"id", 1}, {"name", "bottle"}}}}};
  for (int f = 0; f < 3; ++f) {
    const std::string file = fmt::format("f{}.jpg", f);  // (not "f" + to_string: GCC 12 warns falsely, -Wrestrict)
    coco["images"].push_back({{"id", f + 1}, {"file_name", file}, {"width", 200}, {"height", 100}});
    coco["annotations"].push_back({{"id", f + 1}, {"image_id", f + 1}, {"category_id", 1},
                                   {"bbox", {10 + 5 * f, 10, 30, 20}}, {"area", 600}, {"iscrowd", 0}, {"score", 0.9}});
  }
  testing::WriteText(dir / "det.json", coco.dump());
  const auto r = RunGraspkit({"track", "--det", (dir / "det.json").string(), "--out", (dir / "out.json").string(),
                              "--to", "coco", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = nlohmann::json::parse(testing::ReadText(dir / "out.json"));
  ASSERT_EQ(out["annotations"].size(), 3u);
  for (const auto& a : out["annotations"]) EXPECT_EQ(a["attributes"]["track_id"], 1) << a.dump();
}

TEST(MotionCli, BadInputIsNamed) {
  TempDir dir;
  testing::WriteText(dir / "det.txt", "1,-1,0,0,10,10,0.9\n2,-1,0,0,10,inf,0.9\n");
  auto r = RunGraspkit({"track", "--det", (dir / "det.txt").string(), "--out", (dir / "t.txt").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("det.txt:line 2: not a finite number: 'inf'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "t.txt"));
  r = RunGraspkit({"track", "--det", (kData / "busy_tracks.txt").string(), "--out", (dir / "t.txt").string(), "--method",
                   "kalman"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("unknown tracking method 'kalman'"), std::string::npos) << r.err;
  // Detections without ids are not tracks.
  testing::WriteText(dir / "det.txt", "1,-1,0,0,10,10,0.9\n");
  r = RunGraspkit({"eval", "--metric", "mot", "--gt", (kData / "busy_gt.txt").string(), "--det", (dir / "det.txt").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("without a track id"), std::string::npos) << r.err;
}

const fs::path kSamples = testing::SourceDir() / "samples";

testing::CommandResult Videos(const fs::path& out, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"videos", "--objects", (kSamples / "tabletop/labelme").string(), "--config",
                                   (kSamples / "motion/videos-turntable.yaml").string(), "--out", out.string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return RunGraspkit(args);
}

TEST(MotionCli, VideosTrackedAndScored) {
  TempDir dir;
  auto r = Videos(dir / "v", {"--count", "1", "--frames", "300", "--no-images"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "v/video_0000/gt/gt.txt"));
  ASSERT_TRUE(fs::exists(dir / "v/video_0000/det/det.txt"));
  EXPECT_FALSE(fs::exists(dir / "v/video_0000/img1"));
  auto idf1 = [&](const std::vector<std::string>& method) {
    std::vector<std::string> args = {"track", "--det", (dir / "v").string(), "--out", (dir / "t").string(), "--overwrite",
                                     "--gt", (dir / "v").string(), "--json"};
    args.insert(args.end(), method.begin(), method.end());
    const auto t = RunGraspkit(args);
    EXPECT_EQ(t.exit_code, 0) << t.err;
    return nlohmann::json::parse(t.out)["result"]["scores"]["combined"];
  };
  const auto greedy = idf1({"--method", "greedy"});
  const auto byte = idf1({"--method", "bytetrack", "--fill-gaps", "20"});
  // The paper's numbering renumbers an object after every missed detection; ByteTrack
  // carries it through.
  EXPECT_GT(greedy["IDSW"].get<int>(), 10 * std::max(1, byte["IDSW"].get<int>()));
  EXPECT_GT(byte["IDF1"].get<double>(), 0.9);
  EXPECT_LT(greedy["IDF1"].get<double>(), 0.5);
}

TEST(MotionCli, VideosAreTheSameWithOneOrTwoThreads) {
  TempDir dir;
  ASSERT_EQ(Videos(dir / "a", {"--count", "2", "--frames", "12", "--threads", "1"}).exit_code, 0);
  ASSERT_EQ(Videos(dir / "b", {"--count", "2", "--frames", "12", "--threads", "2"}).exit_code, 0);
  for (const char* file : {"video_0001/gt/gt.txt", "video_0001/det/det.txt", "video_0001/truth.json",
                           "video_0001/img1/000012.jpg", "video_0001/masks/000012.png"})
    EXPECT_EQ(testing::ReadText(dir / "a" / file), testing::ReadText(dir / "b" / file)) << file;
  const auto info = testing::ReadText(dir / "a/video_0000/seqinfo.ini");
  EXPECT_NE(info.find("seqLength=12"), std::string::npos) << info;
  EXPECT_TRUE(fs::exists(dir / "a.graspkit.json"));
  // With frames, the truth and the detections as COCO masks too; tracked on mask centroids.
  const auto masked = RunGraspkit({"track", "--det", (dir / "a/video_0000/det/det.json").string(), "--gt",
                                   (dir / "a/video_0000/gt/gt.json").string(), "--out", (dir / "m.json").string(), "--to",
                                   "coco", "--method", "bytetrack", "--json"});
  ASSERT_EQ(masked.exit_code, 0) << masked.err;
  const double idf1 = nlohmann::json::parse(masked.out)["result"]["scores"]["combined"]["IDF1"];
  EXPECT_GT(idf1, 0.8);
  // eval reads the two datasets with track ids the same way.
  const auto e = RunGraspkit({"eval", "--metric", "mot", "--gt", (dir / "a/video_0000/gt/gt.json").string(), "--det",
                              (dir / "m.json").string(), "--json"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(e.out)["result"]["combined"]["IDF1"].get<double>(), idf1);
  // COCO results (a bare list of detections) over the frames of an instances file.
  const auto det = nlohmann::json::parse(testing::ReadText(dir / "a/video_0000/det/det.json"));
  nlohmann::json results = nlohmann::json::array();
  for (const auto& a : det["annotations"])
    results.push_back({{"image_id", a["image_id"]}, {"category_id", a["category_id"]}, {"bbox", a["bbox"]}, {"score", a["score"]}});
  testing::WriteText(dir / "results.json", results.dump());
  const auto listed = RunGraspkit({"track", "--det", (dir / "results.json").string(), "--frames",
                                   (dir / "a/video_0000/gt/gt.json").string(), "--gt", (dir / "a/video_0000/gt/gt.json").string(),
                                   "--out", (dir / "r.txt").string(), "--method", "bytetrack", "--json"});
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_GT(nlohmann::json::parse(listed.out)["result"]["scores"]["combined"]["IDF1"].get<double>(), 0.8);
  // Their tracks drawn on the frames, a folder per video.
  const auto t = RunGraspkit({"track", "--det", (dir / "a").string(), "--out", (dir / "t").string(), "--method", "bytetrack",
                              "--draw", (dir / "drawn").string()});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_TRUE(fs::exists(dir / "drawn/video_0001/000012.jpg"));
  EXPECT_NE(t.out.find("drew 24 frames"), std::string::npos) << t.out;
}

TEST(MotionCli, VideosRefuseBadConfigurations) {
  TempDir dir;
  testing::WriteText(dir / "bad.yaml", "detector: {miss_p: 1.5}\n");
  const auto r = RunGraspkit({"videos", "--objects", (kSamples / "tabletop/labelme").string(), "--config",
                              (dir / "bad.yaml").string(), "--out", (dir / "v").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("detector.miss_p"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "v"));
}

fs::path Sequences(const TempDir& dir, const char* config) {
  const fs::path out = dir / config;
  const auto r = RunGraspkit({"sequences", "--objects", (kSamples / "tabletop/labelme").string(), "--config",
                              (kSamples / "motion" / (std::string("sequences-test-") + config + ".yaml")).string(), "--count",
                              "60", "--out", out.string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

nlohmann::json PredictionErrors(const fs::path& sequences, const fs::path& predictions) {
  const auto e = RunGraspkit({"eval", "--metric", "prediction", "--gt", (sequences / "shard_00000.json").string(), "--det",
                              predictions.string(), "--json"});
  EXPECT_EQ(e.exit_code, 0) << e.err;
  return nlohmann::json::parse(e.out)["result"];
}

double MeanDistance(const nlohmann::json& errors) {
  for (const auto& row : errors["rows"])
    if (row["class"] == "all" && row["step"] == "all") return row["mean_distance_px"];
  return -1;
}

TEST(MotionCli, PredictOnATurntableCircleBeatsConstantVelocity) {
  TempDir dir;
  const fs::path seq = Sequences(dir, "turntable");
  for (const char* method : {"cv", "ca", "kalman", "circle"}) {
    const auto r = RunGraspkit({"predict", "--sequences", seq.string(), "--out", (dir / (std::string(method) + ".json")).string(),
                                "--method", method, "--centre-from-all", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const double cv = MeanDistance(PredictionErrors(seq, dir / "cv.json"));
  const double circle = MeanDistance(PredictionErrors(seq, dir / "circle.json"));
  // A picture of the first 16.
  const auto drawn = RunGraspkit({"predict", "--sequences", seq.string(), "--out", (dir / "d.json").string(), "--method",
                                  "circle", "--draw", (dir / "drawn").string()});
  ASSERT_EQ(drawn.exit_code, 0) << drawn.err;
  EXPECT_TRUE(fs::exists(dir / "drawn/sheet_0001.png"));
  EXPECT_NE(drawn.out.find("drew 16 samples on 1 sheet(s)"), std::string::npos) << drawn.out;
  EXPECT_GT(cv, 0);
  EXPECT_LT(circle, cv / 2) << "circle " << circle << " cv " << cv;
  EXPECT_LT(circle, 2.0);
}

TEST(MotionCli, PredictWithTheBundledNetworks) {
  TempDir dir;
  const fs::path seq = Sequences(dir, "conveyor");
  for (const char* layout : {"net1", "net2"}) {
    const fs::path out = dir / (std::string(layout) + ".json");
    const auto r = RunGraspkit({"predict", "--sequences", seq.string(), "--out", out.string(), "--method", "model", "--model",
                                (kSamples / "models" / (std::string("predict-") + layout + ".onnx")).string(), "--layout",
                                layout, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_GT(nlohmann::json::parse(r.out)["result"]["predicted"].get<int>(), 50);
    const double distance = MeanDistance(PredictionErrors(seq, out));
    EXPECT_GT(distance, 0);
    EXPECT_LT(distance, 20) << layout;  // pixels of a 128 x 128 view; trained, not guessing
  }
  // A net1 file is not a net2.
  const auto r = RunGraspkit({"predict", "--sequences", seq.string(), "--out", (dir / "x.json").string(), "--method",
                              "model", "--model", (kSamples / "models/predict-net1.onnx").string(), "--layout", "net2"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("a net2 network is expected"), std::string::npos) << r.err;
}

TEST(MotionCli, PredictFromTracks) {
  TempDir dir;
  ASSERT_EQ(Videos(dir / "v", {"--count", "1", "--frames", "300", "--no-images"}).exit_code, 0);
  const fs::path gt = dir / "v/video_0000/gt/gt.txt";
  for (const char* method : {"cv", "circle"}) {
    const auto r = RunGraspkit({"predict", "--tracks", gt.string(), "--method", method, "--turntable-centre", "320,240",
                                "--out", (dir / (std::string(method) + ".json")).string(), "--future-truth",
                                (dir / "truth.json").string(), "--overwrite", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto result = nlohmann::json::parse(r.out)["result"];
    EXPECT_GT(result["with_future"].get<int>(), 100);
    EXPECT_GT(result["predicted"].get<int>(), result["with_future"].get<int>());  // tracks end before some horizons
  }
  auto errors = [&](const char* method) {
    const auto e = RunGraspkit({"eval", "--metric", "prediction", "--gt", (dir / "truth.json").string(), "--det",
                                (dir / (std::string(method) + ".json")).string(), "--lenient", "--json"});
    EXPECT_EQ(e.exit_code, 0) << e.err;
    return MeanDistance(nlohmann::json::parse(e.out)["result"]);
  };
  EXPECT_LT(errors("circle"), errors("cv") / 5);  // the turntable's rotation, not a straight line
  // Ids must be there, and the model needs masks.
  auto r = RunGraspkit({"predict", "--tracks", (dir / "v/video_0000/det/det.txt").string(), "--out", (dir / "x.json").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("without a track id"), std::string::npos) << r.err;
  r = RunGraspkit({"predict", "--tracks", gt.string(), "--sequences", dir.path().string(), "--out", (dir / "x.json").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("one of them"), std::string::npos) << r.err;
}

TEST(MotionCli, PredictRefusesWhatItCannotRead) {
  TempDir dir;
  fs::create_directories(dir / "empty");
  auto r = RunGraspkit({"predict", "--sequences", (dir / "empty").string(), "--out", (dir / "p.json").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("no shard_*.json here"), std::string::npos) << r.err;
  fs::create_directories(dir / "broken");
  testing::WriteText(dir / "broken/shard_00000.json", R"({"samples": [{"id": "a", "index": "zero"}]})");
  r = RunGraspkit({"predict", "--sequences", (dir / "broken").string(), "--out", (dir / "p.json").string(), "--observe",
                   "labels"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("shard_00000.json:$.samples[0]: 'index' must be a number"), std::string::npos) << r.err;
  r = RunGraspkit({"predict", "--sequences", (dir / "broken").string(), "--out", (dir / "p.json").string(), "--method",
                   "model"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--method model needs --model"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "p.json"));
}

}  // namespace
}  // namespace graspkit
