// SPDX-License-Identifier: MIT
// COCO's own fake bbox results on 100 val2014 images, against pycocotools' stats.
#include <gtest/gtest.h>

#include "infer/coco_eval.h"
#include "infer/evaluate.h"
#include "tests/kit/test_kit.h"

namespace graspkit::infer {
namespace {

TEST(CocoInterop, FakeBboxResultsGivePycocotoolsTwelveStats) {
  GRASPKIT_REQUIRE_SHARED_DATA(shared);
  EvalOptions options;
  options.metric = Metric::kCoco;
  options.truth = shared / "coco-eval" / "instances_val2014_100.json";
  options.detections = shared / "coco-eval" / "instances_val2014_fakebbox100_results.json";
  Report report;
  Status status = Evaluate(options, report);
  ASSERT_TRUE(status) << status.error().ToString();
  // cocoapi results/val2014_fake_eval_res.txt, to ten decimals (shared/data/README.md).
  const std::array<double, 12> expected = {0.5045806987, 0.6969727247, 0.5729816670, 0.5856257209,
                                           0.5193996948, 0.5013978986, 0.3868127796, 0.5936795763,
                                           0.5953529829, 0.6398109626, 0.5664205979, 0.5642905983};
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(report.figures()["stats"][kCocoStatNames[i]].get<double>(), expected[i], 1e-6) << kCocoStatNames[i];
}

}  // namespace
}  // namespace graspkit::infer
