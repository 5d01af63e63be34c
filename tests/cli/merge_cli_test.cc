// SPDX-License-Identifier: MIT
// `graspkit merge` of evaluation parts: four `eval --shard k/4 --partial` processes run at
// once, then merge, print what one eval prints; what is not one run is refused.
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

using testing::ReadText;
using testing::RunGraspkit;
using testing::SourceDir;
using testing::TempDir;
namespace fs = std::filesystem;

std::string Tabletop() { return (SourceDir() / "samples/tabletop/labelme").string(); }

// The tabletop sample's truth and the sample network's detections of it (LabelMe files
// with scores), made once.
class MergeCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const auto r = RunGraspkit({"infer", "--model", (SourceDir() / "samples/models/tabletop-yolov8.onnx").string(),
                                "--images", Tabletop(), "--out", (*dir_ / "det").string(), "--to", "labelme",
                                "--conf", "0.01", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }

  static std::vector<std::string> Eval(const std::string& metric) {
    return {"eval", "--gt", Tabletop(), "--det", (*dir_ / "det").string(), "--metric", metric};
  }

  // Four shards at once, each its own process; the parts' paths.
  static std::vector<std::string> ParallelParts(const std::string& metric, const std::string& tag) {
    std::vector<std::string> parts(4);
    std::vector<testing::CommandResult> results(4);
    std::vector<std::thread> shards;
    for (int k = 0; k < 4; ++k) {
      parts[k] = (*dir_ / (tag + "-" + metric + "-part" + std::to_string(k) + ".json")).string();
      shards.emplace_back([&, k] {
        std::vector<std::string> args = Eval(metric);
        args.insert(args.end(), {"--shard", std::to_string(k) + "/4", "--partial", parts[k], "--threads", "1"});
        results[k] = RunGraspkit(args);
      });
    }
    for (std::thread& t : shards) t.join();
    for (int k = 0; k < 4; ++k) EXPECT_EQ(results[k].exit_code, 0) << results[k].err;
    return parts;
  }

  static TempDir* dir_;
};

TempDir* MergeCli::dir_ = nullptr;

TEST_F(MergeCli, FourParallelShardsMergeToWhatOneEvalPrints) {
  for (const char* metric : {"coco", "voc07"}) {
    const std::vector<std::string> parts = ParallelParts(metric, "same");
    std::vector<std::string> args = Eval(metric);
    args.push_back("--json");
    const auto one = RunGraspkit(args), one_text = RunGraspkit(Eval(metric));
    ASSERT_EQ(one.exit_code, 0) << one.err;
    EXPECT_NE(one.out.find("\"classes\""), std::string::npos) << one.out;

    const std::string out = (*dir_ / (std::string(metric) + "-merged.json")).string();
    std::vector<std::string> merge = {"merge"};
    merge.insert(merge.end(), parts.rbegin(), parts.rend());
    merge.insert(merge.end(), {"--out", out, "--json"});
    const auto merged = RunGraspkit(merge);
    ASSERT_EQ(merged.exit_code, 0) << merged.err;
    EXPECT_EQ(merged.out, one.out) << metric;
    EXPECT_EQ(ReadText(out), one.out) << metric;
    merge.erase(merge.end() - 3, merge.end());
    const auto text = RunGraspkit(merge);
    EXPECT_EQ(text.out, one_text.out) << metric;
  }
}

TEST_F(MergeCli, RefusesAFileThatIsNotAnEvaluationPart) {
  const std::vector<std::string> parts = ParallelParts("voc", "not-a-part");
  const std::string truth = Tabletop() + "/tabletop_01.json";
  const auto r = RunGraspkit({"merge", parts[0], parts[1], truth});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: merge: " + truth + " is not an evaluation part but " + parts[0] +
                       " is (merge the parts of one eval run, or datasets)\n");
}

TEST_F(MergeCli, RefusesAMissingShardAndWritesNothing) {
  const std::vector<std::string> parts = ParallelParts("voc", "missing");
  const std::string out = (*dir_ / "never.json").string();
  const auto r = RunGraspkit({"merge", parts[0], parts[2], parts[3], "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("graspkit: error: merge: 1 of 4 shards missing: shard 1 (given 3 parts of run ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(MergeCli, ShardWithoutPartialIsAUsageError) {
  std::vector<std::string> args = Eval("coco");
  args.insert(args.end(), {"--shard", "0/2"});
  const auto r = RunGraspkit(args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "graspkit: error: --shard needs --partial PART.json: where the shard writes what `graspkit merge` reads\n");
}

}  // namespace
}  // namespace graspkit
