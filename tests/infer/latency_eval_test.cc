// SPDX-License-Identifier: MIT
// Timing-log summaries and their bad-input messages.
#include "infer/latency_eval.h"

#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit::infer {
namespace {

using testing::TempDir;
using testing::WriteText;

TEST(Percentile, IsNumpysLinearMethod) {
  std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(Percentile(v, 50), 2.5);
  EXPECT_DOUBLE_EQ(Percentile(v, 95), 3.85);
  EXPECT_DOUBLE_EQ(Percentile({7}, 95), 7);
}

TEST(Latency, SummarisesStagesClassesAndTotals) {
  TempDir dir;
  WriteText(dir / "t.csv",
            "image,stage,milliseconds,class\n"
            "a.png,detect,10,cup\n"
            "a.png,grasp,2,cup\n"
            "b.png,detect,30,box\n"
            "b.png,grasp,4,box\n");
  Result<LatencyEvaluation> e = EvaluateLatency(dir / "t.csv");
  ASSERT_TRUE(e) << e.error().ToString();
  ASSERT_EQ(e->rows.size(), 3u + 3u + 3u);
  EXPECT_EQ(e->rows[0].stage, "detect");
  EXPECT_DOUBLE_EQ(e->rows[0].mean_ms, 20);
  EXPECT_DOUBLE_EQ(e->rows[0].median_ms, 20);
  EXPECT_DOUBLE_EQ(e->rows[0].p95_ms, 29);
  EXPECT_EQ(e->rows[2].stage, "total");
  EXPECT_DOUBLE_EQ(e->rows[2].max_ms, 34);
  EXPECT_EQ(e->rows[3].class_name, "cup");
  EXPECT_DOUBLE_EQ(e->rows[5].mean_ms, 12);
}

TEST(Latency, BadRowsNameFileAndLine) {
  TempDir dir;
  WriteText(dir / "t.csv", "image,stage,milliseconds\na,detect,fast\n");
  EXPECT_EQ(EvaluateLatency(dir / "t.csv").error().ToString(),
            (dir / "t.csv").string() + ":line 2: milliseconds 'fast' is not a finite number");
  WriteText(dir / "t.csv", "image,stage,milliseconds\na,detect,-3\n");
  EXPECT_EQ(EvaluateLatency(dir / "t.csv").error().ToString(), (dir / "t.csv").string() + ":line 2: negative time -3 ms");
  WriteText(dir / "t.csv", "image,ms\n");
  EXPECT_EQ(EvaluateLatency(dir / "t.csv").error().ToString(),
            (dir / "t.csv").string() + ":line 1: no column 'stage' in the header (image,ms)");
  WriteText(dir / "t.csv", "");
  EXPECT_EQ(EvaluateLatency(dir / "t.csv").error().ToString(),
            (dir / "t.csv").string() + ": empty file (a header line is needed)");
}

}  // namespace
}  // namespace graspkit::infer
