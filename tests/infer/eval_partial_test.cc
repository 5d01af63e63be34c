// SPDX-License-Identifier: MIT
// Sharded evaluation: the parts of every shard merge into the Report one eval prints (text
// and JSON, to the last bit), for each metric; and the merge refuses what is not one run.
#include "infer/eval_partial.h"

#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit::infer {
namespace {

using testing::ReadText;
using testing::TempDir;
using testing::WriteText;
namespace fs = std::filesystem;

// Scores on a coarse grid, so that ties between images and within them are common.
double GridScore(std::mt19937& rng) { return std::uniform_int_distribution<int>(1, 20)(rng) / 20.0; }

// COCO truth and a results list on 40 images of 640 x 480, 3 classes: boxes of every area
// range, a crowd now and then, detections near the truths (some shifted off), duplicates,
// and false positives; segmentations are the boxes' quadrilaterals, slightly skewed.
void WriteCoco(const fs::path& dir) {
  std::mt19937 rng(7);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  nlohmann::json gt, dt = nlohmann::json::array();
  for (int c = 1; c <= 3; ++c) gt["categories"].push_back({{"id", c}, {"name", fmt::format("class{}", c)}});
  int annotation = 1;
  auto polygon = [&](double x, double y, double w, double h) {
    const double skew = uniform(0, std::min(w, h) / 4);
    return nlohmann::json::array({nlohmann::json::array({x + skew, y, x + w, y + skew, x + w - skew, y + h, x, y + h - skew})});
  };
  for (int i = 0; i < 40; ++i) {
    const int id = 100 + i * 3;  // ids not in file order
    gt["images"].push_back({{"id", id}, {"file_name", fmt::format("img{:02}.jpg", i)}, {"width", 640}, {"height", 480}});
    const int truths = std::uniform_int_distribution<int>(0, 7)(rng);
    for (int t = 0; t < truths; ++t) {
      const double side = std::vector<double>{12, 25, 50, 90, 150}[std::uniform_int_distribution<int>(0, 4)(rng)];
      const double w = side * uniform(0.7, 1.3), h = side * uniform(0.7, 1.3);
      const double x = uniform(0, 630 - w), y = uniform(0, 470 - h);
      const int c = std::uniform_int_distribution<int>(1, 3)(rng);
      const bool crowd = uniform(0, 1) < 0.08;
      gt["annotations"].push_back({{"id", annotation++}, {"image_id", id}, {"category_id", c}, {"bbox", {x, y, w, h}},
                                   {"area", w * h}, {"iscrowd", crowd ? 1 : 0}, {"segmentation", polygon(x, y, w, h)}});
      const int copies = std::uniform_int_distribution<int>(0, 3)(rng);
      for (int d = 0; d < copies; ++d) {
        const double dx = uniform(-0.3, 0.3) * w, dy = uniform(-0.3, 0.3) * h;
        dt.push_back({{"image_id", id}, {"category_id", uniform(0, 1) < 0.85 ? c : 1 + c % 3},
                      {"bbox", {x + dx, y + dy, w, h}}, {"score", GridScore(rng)},
                      {"segmentation", polygon(x + dx, y + dy, w, h)}});
      }
    }
    const int false_positives = std::uniform_int_distribution<int>(0, 3)(rng);
    for (int f = 0; f < false_positives; ++f) {
      const double w = uniform(10, 120), h = uniform(10, 120), x = uniform(0, 630 - w), y = uniform(0, 470 - h);
      dt.push_back({{"image_id", id}, {"category_id", std::uniform_int_distribution<int>(1, 3)(rng)},
                    {"bbox", {x, y, w, h}}, {"score", GridScore(rng)}, {"segmentation", polygon(x, y, w, h)}});
    }
  }
  WriteText(dir / "gt.json", gt.dump());
  WriteText(dir / "det.json", dt.dump());
}

// COCO keypoints: 24 images of persons with 3 keypoints (some with none labelled, which
// OKS ignores), detections with jittered keypoints and a box.
void WriteKeypoints(const fs::path& dir) {
  std::mt19937 rng(13);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  nlohmann::json gt, dt = nlohmann::json::array();
  gt["categories"].push_back({{"id", 1}, {"name", "person"}, {"keypoints", {"head", "hand", "foot"}}});
  int annotation = 1;
  for (int i = 0; i < 24; ++i) {
    gt["images"].push_back({{"id", i + 1}, {"file_name", fmt::format("k{:02}.jpg", i)}, {"width", 640}, {"height", 480}});
    for (int p = std::uniform_int_distribution<int>(1, 3)(rng); p > 0; --p) {
      const double w = uniform(30, 200), h = uniform(60, 300), x = uniform(0, 630 - w), y = uniform(0, 470 - h);
      const bool labelled = uniform(0, 1) > 0.15;
      nlohmann::json points = nlohmann::json::array(), jittered = nlohmann::json::array();
      for (int k = 0; k < 3; ++k) {
        const double px = x + uniform(0, w), py = y + uniform(0, h);
        points.insert(points.end(), {labelled ? px : 0, labelled ? py : 0, labelled ? 2 : 0});
        jittered.insert(jittered.end(), {px + uniform(-12, 12), py + uniform(-12, 12), 1});
      }
      gt["annotations"].push_back({{"id", annotation++}, {"image_id", i + 1}, {"category_id", 1}, {"iscrowd", 0},
                                   {"area", w * h * 0.6}, {"bbox", {x, y, w, h}},
                                   {"num_keypoints", labelled ? 3 : 0}, {"keypoints", points}});
      dt.push_back({{"image_id", i + 1}, {"category_id", 1}, {"score", GridScore(rng)}, {"bbox", {x, y, w, h}},
                    {"keypoints", jittered}});
    }
  }
  WriteText(dir / "kp_gt.json", gt.dump());
  WriteText(dir / "kp_det.json", dt.dump());
}

std::string VocObject(const std::string& name, bool difficult, double score, int x0, int y0, int x1, int y1) {
  std::string s = "<object><name>" + name + "</name><difficult>" + (difficult ? "1" : "0") + "</difficult>";
  if (score >= 0) s += fmt::format("<score>{}</score>", score);
  return s + fmt::format("<bndbox><xmin>{}</xmin><ymin>{}</ymin><xmax>{}</xmax><ymax>{}</ymax></bndbox></object>\n", x0,
                         y0, x1, y1);
}

// VOC truth (difficult ones among them) and detections with scores on 30 images; DOTA
// labelTxt truth and Task1 detections of the same boxes as quadrilaterals.
void WriteVocAndDota(const fs::path& dir) {
  std::mt19937 rng(11);
  auto whole = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const std::vector<std::string> classes = {"cup", "box", "can"};
  std::map<std::string, std::string> task1;
  for (int i = 0; i < 30; ++i) {
    const std::string stem = fmt::format("p{:02}", i);
    std::string truth, detections, label_txt = "imagesource:test\ngsd:0.5\n";
    const int n = whole(0, 6);
    for (int t = 0; t < n; ++t) {
      const int w = whole(10, 120), h = whole(10, 120), x = whole(1, 390 - w), y = whole(1, 290 - h);
      const std::string& c = classes[whole(0, 2)];
      const bool difficult = whole(0, 9) == 0;
      truth += VocObject(c, difficult, -1, x, y, x + w, y + h);
      label_txt += fmt::format("{} {} {} {} {} {} {} {} {} {}\n", x, y, x + w, y, x + w, y + h, x, y + h, c, difficult ? 1 : 0);
      for (int d = whole(0, 2); d > 0; --d) {
        const int dx = whole(-w / 3, w / 3), dy = whole(-h / 3, h / 3);
        const double s = GridScore(rng);
        const std::string& dc = whole(0, 9) == 0 ? classes[whole(0, 2)] : c;
        detections += VocObject(dc, false, s, x + dx, y + dy, x + dx + w, y + dy + h);
        task1[dc] += fmt::format("{} {} {} {} {} {} {} {} {} {}\n", stem, s, x + dx, y + dy, x + dx + w, y + dy, x + dx + w,
                                 y + dy + h, x + dx, y + dy + h);
      }
    }
    const std::string head = fmt::format(
        "<annotation><filename>{}.jpg</filename><size><width>400</width><height>300</height><depth>3</depth></size>\n",
        stem);
    WriteText(dir / "voc_gt" / "Annotations" / (stem + ".xml"), head + truth + "</annotation>\n");
    WriteText(dir / "voc_det" / "Annotations" / (stem + ".xml"), head + detections + "</annotation>\n");
    WriteText(dir / "dota_gt" / "labelTxt" / (stem + ".txt"), label_txt);
  }
  for (const auto& [c, lines] : task1) WriteText(dir / "dota_det" / ("Task1_" + c + ".txt"), lines);
}

// Cornell rectangles on 12 images, predictions without scores (one image without any).
void WriteCornell(const fs::path& dir) {
  std::mt19937 rng(5);
  auto whole = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int i = 0; i < 12; ++i) {
    const std::string id = fmt::format("pcd{:04}", 100 + i);
    cv::imwrite((dir / "cornell_gt" / (id + "r.png")).string(), cv::Mat(100, 100, CV_8UC3, cv::Scalar(0, 0, 0)));
    const int x = whole(10, 40), y = whole(10, 40);
    WriteText(dir / "cornell_gt" / (id + "cpos.txt"), fmt::format("{} {}\n{} {}\n{} {}\n{} {}\n", x, y, x + 40, y, x + 40, y + 20, x, y + 20));
    WriteText(dir / "cornell_gt" / (id + "cneg.txt"), "40 30\n40 70\n60 70\n60 30\n");
    const int dx = whole(-15, 15);
    if (i != 7)
      WriteText(dir / "cornell_pred" / (id + "cpos.txt"),
                fmt::format("{} {}\n{} {}\n{} {}\n{} {}\n", x + dx, y, x + dx + 40, y, x + dx + 40, y + 20, x + dx, y + 20));
  }
}

// Grasp-point sequences: 25 truth samples of 3 steps, predictions of most, in another order.
void WriteSequences(const fs::path& dir) {
  std::mt19937 rng(3);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::string truth = "sample,step,x,y,angle_deg,class\n";
  nlohmann::json predicted = nlohmann::json::array();
  for (int s = 24; s >= 0; --s) {
    const std::string id = fmt::format("seq{}", s);
    nlohmann::json steps = nlohmann::json::array();
    for (int k = 1; k <= 3; ++k) {
      const double x = uniform(0, 600), y = uniform(0, 400), a = uniform(0, 180);
      truth += fmt::format("{},{},{},{},{},{}\n", id, k, x, y, a, s % 3 == 0 ? "bottle" : "can");
      steps.push_back({{"x", x + uniform(-9, 9)}, {"y", y + uniform(-9, 9)}, {"angle_deg", a + uniform(-40, 40)}});
    }
    if (s % 5 != 2) predicted.push_back({{"id", id}, {"steps", steps}});
  }
  WriteText(dir / "truth.csv", truth);
  WriteText(dir / "pred.json", nlohmann::json{{"samples", predicted}}.dump());
}

class EvalPartial : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    WriteCoco(dir_->path());
    WriteKeypoints(dir_->path());
    WriteVocAndDota(dir_->path());
    WriteCornell(dir_->path());
    WriteSequences(dir_->path());
  }
  static void TearDownTestSuite() { delete dir_; }

  static EvalOptions Options(Metric metric, const std::string& truth, const std::string& detections) {
    EvalOptions o;
    o.metric = metric;
    o.truth = *dir_ / truth;
    o.detections = *dir_ / detections;
    return o;
  }

  // Writes the parts of `shards` shards of `options` below a fresh folder; their paths.
  std::vector<fs::path> WriteParts(const EvalOptions& options, int shards, const std::string& tag) {
    std::vector<fs::path> parts;
    for (int k = 0; k < shards; ++k) {
      const fs::path part = *dir_ / fmt::format("{}-{}-of-{}.json", tag, k, shards);
      std::filesystem::remove(part);
      Report report;
      const Status written = EvaluatePart(options, Shard{k, shards}, part, report);
      EXPECT_TRUE(written) << written.error().ToString();
      // Each shard holds some of the images, never all of them.
      const int images = report.figures().value("images", 0), all = report.figures().value("images_in_run", 0);
      EXPECT_GT(images, 0);
      EXPECT_LT(images, all);
      parts.push_back(part);
    }
    return parts;
  }

  // Every shard's part merged gives what one eval gives: text and JSON, byte for byte.
  void ExpectMergeIsOneRun(const EvalOptions& options, int shards, const std::string& tag) {
    Report one;
    const Status evaluated = Evaluate(options, one);
    ASSERT_TRUE(evaluated) << evaluated.error().ToString();
    std::vector<fs::path> parts = WriteParts(options, shards, tag);
    std::reverse(parts.begin(), parts.end());  // any order
    const Result<Report> merged = MergeEvaluationParts(parts);
    ASSERT_TRUE(merged) << merged.error().ToString();
    EXPECT_EQ(merged->ToJson().dump(2), one.ToJson().dump(2));
    EXPECT_EQ(merged->ToText(), one.ToText());
    // A single part of the whole run (--partial without --shard) merges alone.
    const fs::path whole = *dir_ / (tag + "-whole.json");
    std::filesystem::remove(whole);
    Report ignored;
    ASSERT_TRUE(EvaluatePart(options, Shard{}, whole, ignored));
    const Result<Report> alone = MergeEvaluationParts({whole});
    ASSERT_TRUE(alone) << alone.error().ToString();
    EXPECT_EQ(alone->ToJson().dump(2), one.ToJson().dump(2));
  }

  static TempDir* dir_;
};

TempDir* EvalPartial::dir_ = nullptr;

TEST_F(EvalPartial, CocoBboxFourShardsGiveOneRunsFigures) {
  EvalOptions o = Options(Metric::kCoco, "gt.json", "det.json");
  ExpectMergeIsOneRun(o, 4, "coco-bbox");
}

TEST_F(EvalPartial, CocoBboxWithAreaRangesAndPerImageRows) {
  EvalOptions o = Options(Metric::kCoco, "gt.json", "det.json");
  o.area_ranges = *ParseAreaRanges("tiny:0:200,mid:200:5000,big:5000:inf,huge:20000:inf");
  o.per_image_iou = 0.75;
  ExpectMergeIsOneRun(o, 3, "coco-ranges");
}

TEST_F(EvalPartial, CocoSegmThreeShardsGiveOneRunsFigures) {
  EvalOptions o = Options(Metric::kCoco, "gt.json", "det.json");
  o.iou_type = IouType::kSegm;
  ExpectMergeIsOneRun(o, 3, "coco-segm");
}

TEST_F(EvalPartial, CocoKeypointsThreeShardsGiveOneRunsFigures) {
  EvalOptions o = Options(Metric::kCoco, "kp_gt.json", "kp_det.json");
  o.iou_type = IouType::kKeypoints;
  o.kpt_sigmas = {0.08, 0.1, 0.12};
  ExpectMergeIsOneRun(o, 3, "coco-keypoints");
}

TEST_F(EvalPartial, Voc07FourShards) { ExpectMergeIsOneRun(Options(Metric::kVoc07, "voc_gt", "voc_det"), 4, "voc07"); }

TEST_F(EvalPartial, VocAllPointThreeShardsWithNumpyTies) {
  EvalOptions o = Options(Metric::kVoc, "voc_gt", "voc_det");
  ExpectMergeIsOneRun(o, 3, "voc");
  // numpy's quicksort orders equal scores by the whole list: each shard sorts all of them.
  o.ties = TieOrder::kNumpy;
  ExpectMergeIsOneRun(o, 3, "voc-numpy");
}

TEST_F(EvalPartial, DotaFourShards) { ExpectMergeIsOneRun(Options(Metric::kDota, "dota_gt", "dota_det"), 4, "dota"); }

TEST_F(EvalPartial, FScoreThreeShards) {
  EvalOptions o = Options(Metric::kFScore, "gt.json", "det.json");
  o.confidence = 0.4;
  ExpectMergeIsOneRun(o, 3, "fscore");
}

TEST_F(EvalPartial, GraspFourShards) {
  ExpectMergeIsOneRun(Options(Metric::kGrasp, "cornell_gt", "cornell_pred"), 4, "grasp");
}

TEST_F(EvalPartial, PredictionFourShards) {
  EvalOptions o = Options(Metric::kPrediction, "truth.csv", "pred.json");
  o.cm_per_px = 0.1;
  ExpectMergeIsOneRun(o, 4, "prediction");
}

// The refusals name the files.

std::string RunOf(const fs::path& part) {
  return nlohmann::json::parse(ReadText(part)).at("shard").at("run").get<std::string>();
}

TEST_F(EvalPartial, MergeRefusesPartsOfDifferentRuns) {
  EvalOptions o = Options(Metric::kVoc, "voc_gt", "voc_det");
  const std::vector<fs::path> a = WriteParts(o, 2, "run-a");
  o.iou = 0.6;
  const std::vector<fs::path> b = WriteParts(o, 2, "run-b");
  const Result<Report> merged = MergeEvaluationParts({a[0], b[1]});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().ToString(), fmt::format("merge: {} and {} are parts of different runs (run {} and {}; iou differ)",
                                                   a[0].string(), b[1].string(), RunOf(a[0]), RunOf(b[1])));
}

// Detections rewritten between two shards' runs (same paths, same options): the inputs'
// hashes in the run hash tell them apart.
TEST_F(EvalPartial, MergeRefusesPartsOfInputsThatChangedBetweenShards) {
  TempDir own;
  fs::copy_file(*dir_ / "gt.json", own / "gt.json");
  fs::copy_file(*dir_ / "det.json", own / "det.json");
  EvalOptions o = Options(Metric::kCoco, "gt.json", "det.json");
  o.truth = own / "gt.json";
  o.detections = own / "det.json";
  Report report;
  ASSERT_TRUE(EvaluatePart(o, Shard{0, 2}, own / "p0.json", report));
  nlohmann::json detections = nlohmann::json::parse(ReadText(own / "det.json"));
  detections[0]["score"] = 0.01;
  WriteText(own / "det.json", detections.dump());
  ASSERT_TRUE(EvaluatePart(o, Shard{1, 2}, own / "p1.json", report));
  const Result<Report> merged = MergeEvaluationParts({own / "p0.json", own / "p1.json"});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().ToString(),
            fmt::format("merge: {} and {} are parts of different runs (run {} and {}; inputs differ)",
                        (own / "p0.json").string(), (own / "p1.json").string(), RunOf(own / "p0.json"),
                        RunOf(own / "p1.json")));
}

TEST_F(EvalPartial, MergeRefusesAMissingShard) {
  const std::vector<fs::path> p = WriteParts(Options(Metric::kCoco, "gt.json", "det.json"), 4, "missing");
  const Result<Report> merged = MergeEvaluationParts({p[0], p[1], p[3]});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().ToString(),
            fmt::format("merge: 1 of 4 shards missing: shard 2 (given 3 parts of run {})", RunOf(p[0])));
}

TEST_F(EvalPartial, MergeRefusesADuplicateShard) {
  const std::vector<fs::path> p = WriteParts(Options(Metric::kCoco, "gt.json", "det.json"), 3, "duplicate");
  const fs::path copy = *dir_ / "duplicate-copy.json";
  std::filesystem::copy_file(p[1], copy, std::filesystem::copy_options::overwrite_existing);
  const Result<Report> merged = MergeEvaluationParts({p[0], p[1], p[2], copy});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().ToString(),
            fmt::format("merge: {} and {} are both shard 1/3", p[1].string(), copy.string()));
}

TEST_F(EvalPartial, MergeRefusesPartsThatDisagreeOnTheShardCount) {
  const EvalOptions o = Options(Metric::kCoco, "gt.json", "det.json");
  const std::vector<fs::path> two = WriteParts(o, 2, "count-2"), three = WriteParts(o, 3, "count-3");
  const Result<Report> merged = MergeEvaluationParts({two[0], three[1], three[2]});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().ToString(),
            fmt::format("merge: {} is shard 0/2 but {} is shard 1/3: the parts disagree on the shard count",
                        two[0].string(), three[1].string()));
}

TEST_F(EvalPartial, MergeRefusesAFileThatIsNotAPart) {
  const fs::path truth = *dir_ / "gt.json";
  EXPECT_FALSE(IsEvaluationPart(truth));
  EXPECT_FALSE(IsEvaluationPart(*dir_ / "no-such-file.json"));
  const Result<Report> merged = MergeEvaluationParts({truth});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().ToString(), truth.string() + ": not an evaluation part (eval --partial writes them)");
}

TEST_F(EvalPartial, ReIndentedPartMergesAndOneCutShortIsRefused) {
  const std::vector<fs::path> p = WriteParts(Options(Metric::kVoc07, "voc_gt", "voc_det"), 2, "cut");
  EXPECT_TRUE(IsEvaluationPart(p[0]));
  // Re-indented (as jq prints it), a part is still one, and merges the same.
  const fs::path indented = *dir_ / "cut-indented.json";
  WriteText(indented, nlohmann::ordered_json::parse(ReadText(p[1])).dump(2));
  EXPECT_TRUE(IsEvaluationPart(indented));
  const Result<Report> with_indented = MergeEvaluationParts({p[0], indented}), as_written = MergeEvaluationParts(p);
  ASSERT_TRUE(with_indented) << with_indented.error().ToString();
  ASSERT_TRUE(as_written) << as_written.error().ToString();
  EXPECT_EQ(with_indented->ToJson(), as_written->ToJson());
  const std::string bytes = ReadText(p[0]);
  WriteText(p[0], bytes.substr(0, bytes.size() / 2));
  const Result<Report> merged = MergeEvaluationParts(p);
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().ToString(), p[0].string() + ": not valid JSON (a part cut short?)");
}

TEST_F(EvalPartial, PartIsDeterministicAndNotReplacedWithoutOverwrite) {
  EvalOptions o = Options(Metric::kCoco, "gt.json", "det.json");
  const std::vector<fs::path> p = WriteParts(o, 2, "again");
  const std::string first = ReadText(p[0]);
  Report report;
  EXPECT_FALSE(EvaluatePart(o, Shard{0, 2}, p[0], report));  // exists
  o.overwrite = Overwrite::kYes;
  o.threads = 1;  // the bytes do not depend on the thread count
  ASSERT_TRUE(EvaluatePart(o, Shard{0, 2}, p[0], report));
  EXPECT_EQ(ReadText(p[0]), first);
}

TEST_F(EvalPartial, RefusesMetricsAndOptionsItDoesNotShard) {
  Report report;
  const Status latency = EvaluatePart(Options(Metric::kLatency, "", "truth.csv"), Shard{0, 2}, *dir_ / "x.json", report);
  ASSERT_FALSE(latency);
  EXPECT_EQ(latency.error().message, "--partial: metric latency is not sharded (it reads one timing log: evaluate it whole)");
  EvalOptions o = Options(Metric::kCoco, "gt.json", "det.json");
  o.plots = *dir_ / "plots";
  const Status plots = EvaluatePart(o, Shard{0, 2}, *dir_ / "x.json", report);
  ASSERT_FALSE(plots);
  EXPECT_EQ(plots.error().message, "--partial: a part draws no plots; give --plots to one eval over the whole run");
  EXPECT_FALSE(fs::exists(*dir_ / "x.json"));
}

}  // namespace
}  // namespace graspkit::infer
