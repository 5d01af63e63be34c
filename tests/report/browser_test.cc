// SPDX-License-Identifier: MIT
// Every kind of `graspkit report` page, made from the samples by the real binary and
// loaded in headless chromium: it renders without console messages, needs nothing from
// the network, every figure on it equals the --json of the command that computes it, and
// every picture and plot is there. Screenshots: <build>/test-artifacts/report/*.png.
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/kit/test_kit.h"
#include "tests/report/browser.h"

namespace graspkit::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

const fs::path kSamples = SourceDir() / "samples";

ordered_json JsonOf(const CommandResult& run) {
  EXPECT_FALSE(run.out.empty()) << run.err;
  return ordered_json::parse(run.out);
}

std::vector<std::string> Join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// What `graspkit eval FLAGS --json` prints under "result".
ordered_json EvalFigures(const std::vector<std::string>& flags) {
  return JsonOf(RunGraspkit(Join(Join({"eval"}, flags), {"--json"})))["result"];
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class ReportBrowser : public ::testing::Test {
 protected:
  // What the pages are made of, made once: a hand-eye result, an augment output, composite
  // scenes, and detections and timings of the bundled detector on those scenes.
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const fs::path d = dir_->path();
    const fs::path calib = kSamples / "calib/eye-in-hand-charuco";
    const CommandResult he = RunGraspkit({"calib", "hand-eye", "--setup", "eye-in-hand", "--poses", (calib / "poses").string(),
                                          "--images", (calib / "images").string(), "--board",
                                          "charuco:7x5:0.04:0.03:DICT_5X5_100", "--intrinsics",
                                          (calib / "camera.yaml").string(), "--json"});
    ASSERT_EQ(he.exit_code, 0) << he.err;
    WriteText(d / "hand-eye.json", he.out);
    const CommandResult augment = RunGraspkit({"augment", (kSamples / "tabletop/labelme").string(), (d / "augmented").string(),
                                               "--config", (kSamples / "sorting_paper.yaml").string(), "--copies", "2",
                                               "--quiet"});
    ASSERT_EQ(augment.exit_code, 0) << augment.err;
    const CommandResult composite = RunGraspkit({"composite", "--objects", (kSamples / "tabletop/labelme").string(),
                                                 "--backgrounds", (kSamples / "synthesis/backgrounds").string(), "--count",
                                                 "12", "--out", (d / "scenes").string(), "--to", "coco", "--config",
                                                 (kSamples / "synthesis/composite.yaml").string(), "--quiet"});
    ASSERT_EQ(composite.exit_code, 0) << composite.err;
    const CommandResult infer = RunGraspkit({"infer", "--model", (kSamples / "models/tabletop-yolov8.onnx").string(),
                                             "--images", (d / "scenes").string(), "--out",
                                             (d / "det.json").string(), "--conf", "0.05", "--timings",
                                             (d / "timings.csv").string(), "--quiet"});
    ASSERT_EQ(infer.exit_code, 0) << infer.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    if (ChromiumBinary().empty()) GTEST_SKIP() << "chromium is not installed (scripts/install-deps --tests installs it)";
  }

  static fs::path Dir() { return dir_->path(); }

  // Makes the page with `args` (+ --out, --json), loads it in chromium, and checks what
  // every page must hold. Returns the DOM.
  static std::string MakeAndCheck(std::vector<std::string> args, const std::string& name, const ordered_json& expected,
                                  size_t min_figures, size_t min_svgs) {
    const fs::path page = Dir() / (name + ".html");
    args.insert(args.begin(), "report");
    for (const char* a : {"--json", "--quiet", "--overwrite"}) args.push_back(a);
    args.push_back("--out");
    args.push_back(page.string());
    const CommandResult made = RunGraspkit(args);
    EXPECT_EQ(made.exit_code, 0) << made.err;
    if (made.exit_code != 0) return "";
    const ordered_json report = JsonOf(made);
    const BrowserLoad load = LoadInChromium(page, fs::path(GRASPKIT_ARTIFACTS_DIR) / (name + ".png"));
    EXPECT_TRUE(load.ok) << load.log;
    EXPECT_TRUE(load.console.empty()) << "console: " << load.console.front();
    // Nothing fetched: no script, no stylesheet, no remote source.
    for (const char* outside : {"<script", "<link", "src=\"http", "href=\"http", "url(http", "@import"})
      EXPECT_EQ(load.dom.find(outside), std::string::npos) << outside;
    // Every figure on the page is the command's, exactly.
    const auto figures = DomFigures(load.dom);
    EXPECT_GE(figures.size(), min_figures);
    for (const auto& [path, value] : figures) {
      const ordered_json want = FigureAt(expected, path);
      EXPECT_FALSE(want.is_null() && !value.is_null()) << name << ": " << path << " is not in the command's --json";
      EXPECT_EQ(value, want) << name << ": " << path;
    }
    // Every picture is a JPEG that decodes; as many as the report says it drew.
    const std::vector<std::string> jpegs = DomJpegs(load.dom);
    const int64_t drawn = report["counts"].value("pictures drawn", int64_t(0));
    EXPECT_EQ(int64_t(jpegs.size()), drawn) << name;
    for (const std::string& jpeg : jpegs) {
      const cv::Mat image = cv::imdecode(cv::Mat(1, int(jpeg.size()), CV_8U, const_cast<char*>(jpeg.data())), cv::IMREAD_COLOR);
      EXPECT_FALSE(image.empty()) << name << ": a picture does not decode";
    }
    EXPECT_GE(Count(load.dom, "<svg"), min_svgs) << name;
    EXPECT_TRUE(fs::exists(fs::path(GRASPKIT_ARTIFACTS_DIR) / (name + ".png"))) << name;
    return load.dom;
  }

 private:
  static TempDir* dir_;
};

TempDir* ReportBrowser::dir_ = nullptr;

TEST_F(ReportBrowser, EvalCocoShowsEvalsFiguresCurvesScoresAndTheWorstImages) {
  const std::vector<std::string> eval = {"--gt", (Dir() / "scenes").string(), "--det", (Dir() / "det.json").string(),
                                         "--metric", "coco"};
  const ordered_json expected = EvalFigures(eval);
  const std::vector<std::string> args = Join(Join({"eval"}, eval), {"--max-images", "4"});
  // 12 stats as tiles and tables, 5 classes: AP bars, 5 curves, the score histogram.
  const std::string dom = MakeAndCheck(args, "eval-coco", expected, 30, 1 + 5 + 1);
  for (const char* id : {"id=\"plot-pr_cup\"", "id=\"score-histogram\"", "id=\"worst-0\"", "id=\"worst-3\""})
    EXPECT_NE(dom.find(id), std::string::npos) << id;
  EXPECT_EQ(dom.find("id=\"worst-4\""), std::string::npos);  // --max-images 4
  EXPECT_NE(dom.find("data-figure=\"stats.AP\""), std::string::npos);
}

TEST_F(ReportBrowser, EvalFscoreShowsTheConfusionMatrix) {
  const std::vector<std::string> eval = {"--gt", (Dir() / "scenes").string(), "--det", (Dir() / "det.json").string(),
                                         "--metric", "fscore"};
  const ordered_json expected = EvalFigures(eval);
  const std::vector<std::string> args = Join({"eval"}, eval);
  const std::string dom = MakeAndCheck(args, "eval-fscore", expected, 20, 3);
  EXPECT_NE(dom.find("id=\"plot-confusion\""), std::string::npos);
  EXPECT_NE(dom.find("data-figure=\"overall.f\""), std::string::npos);
}

TEST_F(ReportBrowser, EvalLatencyShowsStageBars) {
  const std::vector<std::string> eval = {"--metric", "latency", "--det", (Dir() / "timings.csv").string()};
  const std::string dom = MakeAndCheck(Join({"eval"}, eval), "eval-latency", EvalFigures(eval), 20, 2);
  EXPECT_NE(dom.find(">median time per stage, all classes<"), std::string::npos);
}

TEST_F(ReportBrowser, EvalMotShowsTrackEvalsTables) {
  // A short conveyor video, its truth and its detections numbered by graspkit track.
  const fs::path videos = Dir() / "videos";
  ASSERT_EQ(RunGraspkit({"videos", "--objects", (kSamples / "tabletop/labelme").string(), "--config",
                         (kSamples / "motion/videos-conveyor.yaml").string(), "--count", "1", "--frames", "30", "--out",
                         videos.string(), "--quiet"}).exit_code, 0);
  const fs::path sequence = videos / "video_0000";
  const CommandResult track =
      RunGraspkit({"track", "--det", videos.string(), "--method", "bytetrack", "--out", (Dir() / "tracks.txt").string()});
  ASSERT_EQ(track.exit_code, 0) << track.err;
  const std::vector<std::string> eval = {"--metric", "mot", "--gt", (sequence / "gt/gt.txt").string(), "--det",
                                         (Dir() / "tracks.txt").string()};
  const ordered_json expected = EvalFigures(eval);
  const std::vector<std::string> args = Join({"eval"}, eval);
  const std::string dom = MakeAndCheck(args, "eval-mot", expected, 40, 0);
  EXPECT_NE(dom.find("data-figure=\"combined.HOTA\""), std::string::npos);
}

TEST_F(ReportBrowser, DatasetShowsInfoLintFindingsAndImages) {
  const std::string dataset = (kSamples / "tabletop/labelme").string();
  ordered_json expected;
  expected["info"] = JsonOf(RunGraspkit({"info", dataset, "--json"}))["result"];
  expected["lint"] = JsonOf(RunGraspkit({"lint", dataset, "--json"}))["result"];  // exits 1: it finds an error
  const std::string dom = MakeAndCheck({"dataset", dataset, "--max-images", "6"}, "dataset", expected, 20, 2);
  EXPECT_NE(dom.find("self-intersecting"), std::string::npos);  // the sample's one finding
  EXPECT_NE(dom.find("id=\"finding-0\""), std::string::npos);
  EXPECT_NE(dom.find("id=\"sample-4\""), std::string::npos);
  EXPECT_NE(dom.find("id=\"class-counts\""), std::string::npos);
}

TEST_F(ReportBrowser, CalibShowsTheTransformPosesAndResiduals) {
  ordered_json expected = ordered_json::parse(ReadText(Dir() / "hand-eye.json"))["result"];
  const std::string dom = MakeAndCheck({"calib", (Dir() / "hand-eye.json").string()}, "calib-hand-eye", expected, 20, 3);
  for (const char* id : {"id=\"pose-rms\"", "id=\"pose-pnp\"", "id=\"residuals\""})
    EXPECT_NE(dom.find(id), std::string::npos) << id;
  EXPECT_NE(dom.find("3 (dropped)"), std::string::npos);  // the sample's bad pose, marked
}

TEST_F(ReportBrowser, AugmentShowsPairsAndTheRunsCounts) {
  ordered_json expected;
  expected["info"] = JsonOf(RunGraspkit({"info", (Dir() / "augmented").string(), "--json"}))["result"];
  expected["source"] = JsonOf(RunGraspkit({"info", (kSamples / "tabletop/labelme").string(), "--json"}))["result"];
  expected["counts"] = ordered_json::parse(ReadText(Dir() / "augmented.graspkit.json"))["counts"];
  ASSERT_FALSE(expected["counts"].empty());
  const std::string dom =
      MakeAndCheck({"augment", (Dir() / "augmented").string(), "--source", (kSamples / "tabletop/labelme").string(),
                    "--max-images", "3"},
                   "augment", expected, 8, 0);
  EXPECT_NE(dom.find("id=\"picture-2\""), std::string::npos);
  EXPECT_NE(dom.find("tabletop_01_aug1.jpg"), std::string::npos);
}

TEST_F(ReportBrowser, CompositeShowsTheScenes) {
  ordered_json expected;
  expected["info"] = JsonOf(RunGraspkit({"info", (Dir() / "scenes").string(), "--json"}))["result"];
  expected["counts"] = ordered_json::parse(ReadText(Dir() / "scenes.graspkit.json"))["counts"];
  const std::string dom = MakeAndCheck({"composite", (Dir() / "scenes").string()}, "composite", expected, 8, 0);
  EXPECT_NE(dom.find("id=\"picture-11\""), std::string::npos);  // all 12 scenes
}

TEST(ReportCli, BadInputIsNamedAndNothingIsWritten) {
  TempDir dir;
  const CommandResult not_calib = RunGraspkit(
      {"report", "calib", (SourceDir() / "samples/calib/eye-in-hand-charuco/corners.json").string(), "--out",
       (dir / "c.html").string()});
  EXPECT_EQ(not_calib.exit_code, 1);
  EXPECT_NE(not_calib.err.find("not the --json of graspkit calib hand-eye or calib intrinsics"), std::string::npos)
      << not_calib.err;
  const CommandResult missing = RunGraspkit({"report", "dataset", (dir / "absent").string(), "--out", (dir / "d.html").string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("absent"), std::string::npos) << missing.err;
  const CommandResult no_config = RunGraspkit({"report", "augment", (SourceDir() / "samples/tabletop/labelme").string(), "--out",
                                               (dir / "a.html").string()});
  EXPECT_EQ(no_config.exit_code, 1);
  EXPECT_NE(no_config.err.find("labelme.graspkit.json"), std::string::npos) << no_config.err;
  const CommandResult bad_flag = RunGraspkit({"report", "dataset", (SourceDir() / "samples/tabletop/labelme").string(),
                                              "--thumb-px", "10", "--out", (dir / "d.html").string()});
  EXPECT_EQ(bad_flag.exit_code, 1);
  EXPECT_NE(bad_flag.err.find("thumb_px = 10 must be in [64, 4096]"), std::string::npos) << bad_flag.err;
  EXPECT_TRUE(TreeOf(dir.path()).empty());
}

}  // namespace
}  // namespace graspkit::testing
