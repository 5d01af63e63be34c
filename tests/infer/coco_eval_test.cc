// SPDX-License-Identifier: MIT
// COCOeval's rules on cases small enough to work out by hand.
#include "infer/coco_eval.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "tests/infer/eval_fixtures.h"

namespace graspkit::infer {
namespace {

using testing::BoxObject;
using testing::CrowdBox;
using testing::EmptyDataset;

CocoEvaluation Evaluate(const Dataset& truth, const Dataset& detections) {
  EvalSet set = testing::BuildSet(truth, detections);
  return EvaluateCoco(set, *MakeBoxIouModel(set));
}

TEST(CocoThresholds, AreNumpyLinspaceValues) {
  auto t = CocoIouThresholds();
  EXPECT_EQ(t[0], 0.5);
  EXPECT_EQ(t[5], 0.75);  // COCOeval selects AP75 with ==
  EXPECT_EQ(t[9], 0.95);
  EXPECT_EQ(t[1], 1 * ((0.95 - 0.5) / 9) + 0.5);
  auto r = CocoRecallPoints();
  EXPECT_EQ(r[3], 3 * 0.01);
  EXPECT_EQ(r[100], 1.0);
}

TEST(CocoEval, PerfectDetectionScoresOneWhereItsAreaBelongs) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].objects.push_back(BoxObject(1, 10, 10, 50, 50));  // area 2500: medium
  dets.samples[0].objects.push_back(BoxObject(1, 10, 10, 50, 50, 0.9));
  CocoEvaluation e = Evaluate(truth, dets);
  EXPECT_DOUBLE_EQ(e.stats[0], 1.0);
  EXPECT_DOUBLE_EQ(e.stats[1], 1.0);
  EXPECT_EQ(e.stats[3], -1.0);  // no small truths
  EXPECT_DOUBLE_EQ(e.stats[4], 1.0);
  EXPECT_EQ(e.stats[5], -1.0);
  EXPECT_DOUBLE_EQ(e.stats[6], 1.0);
  EXPECT_EQ(e.stats[9], -1.0);
  EXPECT_DOUBLE_EQ(e.stats[10], 1.0);
  ASSERT_EQ(e.classes.size(), 1u);
  EXPECT_DOUBLE_EQ(e.classes[0].ap, 1.0);
}

TEST(CocoEval, IouAtThresholdCountsAsMatch) {
  // IoU exactly 0.5: box [0,100]x[0,100] against [0,100]x[0,50] (IoU = 5000 / 10000).
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 100));
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 50, 0.5));
  CocoEvaluation e = Evaluate(truth, dets);
  EXPECT_DOUBLE_EQ(e.stats[1], 1.0);  // AP50: matched (>=)
  EXPECT_DOUBLE_EQ(e.stats[2], 0.0);  // AP75: not
  EXPECT_DOUBLE_EQ(e.stats[0], 0.1);  // one threshold of ten
}

TEST(CocoEval, CrowdRegionAbsorbsManyDetectionsWithoutFalsePositives) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].objects.push_back(BoxObject(1, 300, 300, 40, 40));
  truth.samples[0].objects.push_back(CrowdBox(1, 0, 0, 200, 200));
  // The crowd region holds three detections; intersection over detection area is 1.
  for (double x : {10.0, 60.0, 110.0}) dets.samples[0].objects.push_back(BoxObject(1, x, 10, 40, 40, 0.9));
  dets.samples[0].objects.push_back(BoxObject(1, 300, 300, 40, 40, 0.1));
  CocoEvaluation e = Evaluate(truth, dets);
  EXPECT_DOUBLE_EQ(e.stats[0], 1.0);
  EXPECT_EQ(e.classes[0].truths, 1);
}

TEST(CocoEval, DetectionBelowThresholdIsAFalsePositive) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 100));
  truth.samples[0].objects.push_back(BoxObject(1, 100, 0, 100, 100));
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 100, 0.9));
  dets.samples[0].objects.push_back(BoxObject(1, 40, 0, 120, 100, 0.8));  // IoU 0.375 with both
  CocoEvaluation e = Evaluate(truth, dets);
  // Recall 0.5 at precision 1, never more: the recall points up to 0.5 score 1.
  auto r = CocoRecallPoints();
  double reached = double(std::count_if(r.begin(), r.end(), [](double x) { return x <= 0.5; }));
  EXPECT_DOUBLE_EQ(e.stats[1], reached / 101);
}

TEST(CocoEval, SecondDetectionTakesTheOtherTruth) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 100));   // A
  truth.samples[0].objects.push_back(BoxObject(1, 20, 0, 100, 100));  // B
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 100, 0.9));   // A: 1, B: 80/120
  dets.samples[0].objects.push_back(BoxObject(1, 5, 0, 100, 100, 0.8));   // A: 95/105, B: 85/115
  CocoEvaluation e = Evaluate(truth, dets);
  // At 0.5 the second falls back to B (0.739): AP50 = 1. VOC's rule would make it a FP.
  EXPECT_DOUBLE_EQ(e.stats[1], 1.0);
  EXPECT_DOUBLE_EQ(e.stats[6], 0.5);  // AR1: the first detection finds one of two truths
}

TEST(CocoEval, AreaRangeEndsAreInclusive) {
  // A truth of area exactly 32^2 is both small and medium.
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  Object g = BoxObject(1, 0, 0, 32, 32);
  g.area = 1024;
  truth.samples[0].objects.push_back(g);
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 32, 32, 0.7));
  CocoEvaluation e = Evaluate(truth, dets);
  EXPECT_DOUBLE_EQ(e.stats[3], 1.0);
  EXPECT_DOUBLE_EQ(e.stats[4], 1.0);
  EXPECT_EQ(e.stats[5], -1.0);
}

TEST(CocoEval, StoredAreaDecidesTheRangeNotTheBox) {
  // COCO's truth `area` is the mask area: a 40x40 box with area 900 is small.
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  Object g = BoxObject(1, 0, 0, 40, 40);
  g.area = 900;
  truth.samples[0].objects.push_back(g);
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 40, 40, 0.7));
  CocoEvaluation e = Evaluate(truth, dets);
  EXPECT_DOUBLE_EQ(e.stats[3], 1.0);
  EXPECT_EQ(e.stats[4], -1.0);
}

TEST(CocoEval, MaxDetsIsPerImageAndClass) {
  // Two classes, one truth each, in one image: AR1 counts both because the limit of one
  // detection applies per class.
  Dataset truth = EmptyDataset(1, 2), dets = EmptyDataset(1, 2);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 50, 50));
  truth.samples[0].objects.push_back(BoxObject(2, 100, 100, 50, 50));
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 50, 50, 0.9));
  dets.samples[0].objects.push_back(BoxObject(2, 100, 100, 50, 50, 0.8));
  CocoEvaluation e = Evaluate(truth, dets);
  EXPECT_DOUBLE_EQ(e.stats[6], 1.0);
}

TEST(CocoEval, LowerScoredFalsePositiveBelowMaxDetOneOnlyCountsAtTen) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 50, 50));
  dets.samples[0].objects.push_back(BoxObject(1, 200, 200, 50, 50, 0.9));  // FP first
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 50, 50, 0.8));
  CocoEvaluation e = Evaluate(truth, dets);
  EXPECT_DOUBLE_EQ(e.stats[6], 0.0);  // AR1: only the false positive is kept
  EXPECT_DOUBLE_EQ(e.stats[7], 1.0);  // AR10
  // AP: precision envelope 0.5 at every recall point.
  EXPECT_NEAR(e.stats[0], 0.5, 1e-12);
}

TEST(CocoEval, ClassWithoutTruthsIsLeftOut) {
  Dataset truth = EmptyDataset(1, 2), dets = EmptyDataset(1, 2);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 50, 50));
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 50, 50, 0.9));
  dets.samples[0].objects.push_back(BoxObject(2, 0, 0, 50, 50, 0.9));  // class b: no truths
  CocoEvaluation e = Evaluate(truth, dets);
  EXPECT_DOUBLE_EQ(e.stats[0], 1.0);
  EXPECT_EQ(e.classes[1].ap, -1.0);
}

TEST(CocoEval, SummaryLinesLookLikePycocotools) {
  CocoEvaluation e;
  e.stats[0] = 0.5045806987;
  std::string text = CocoSummaryText(e);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            " Average Precision  (AP) @[ IoU=0.50:0.95 | area=   all | maxDets=100 ] = 0.505");
  EXPECT_NE(text.find(" Average Recall     (AR) @[ IoU=0.50:0.95 | area= small | maxDets=100 ] = -1.000"),
            std::string::npos);
}

}  // namespace
}  // namespace graspkit::infer
