// SPDX-License-Identifier: MIT
// VOC and DOTA matching and AP formulas on hand-worked cases.
#include "infer/voc_eval.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/infer/eval_fixtures.h"

namespace graspkit::infer {
namespace {

using testing::BoxObject;
using testing::EmptyDataset;

VocEvaluation Evaluate(const Dataset& truth, const Dataset& dets, VocOptions options = {}) {
  EvalSet set = testing::BuildSet(truth, dets);
  return EvaluateVoc(set, options);
}

TEST(VocAp, ElevenPointAndAllPointOnAWorkedCurve) {
  // TP, FP, TP over two truths.
  std::vector<double> rec = {0.5, 0.5, 1.0}, prec = {1.0, 0.5, 2.0 / 3.0};
  EXPECT_NEAR(ElevenPointAp(rec, prec), (6 + 5 * 2.0 / 3.0) / 11, 1e-12);
  EXPECT_NEAR(AllPointAp(rec, prec), 0.5 + 0.5 * 2.0 / 3.0, 1e-12);
}

TEST(VocAp, RecallOfExactlyPointThreeMissesNumpysGridValue) {
  // np.arange(0, 1.1, 0.1)[3] is 0.30000000000000004, so recall 0.3 does not reach it.
  std::vector<double> rec = {0.3}, prec = {1.0};
  EXPECT_NEAR(ElevenPointAp(rec, prec), 3.0 / 11, 1e-12);  // t = 0, 0.1, 0.2 only
}

TEST(VocEval, StrictThresholdByDefaultInclusiveOnRequest) {
  // IoU exactly 0.5: a false positive for py-faster-rcnn (>), a hit for the devkit (>=).
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 100));
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 50, 0.9));
  EXPECT_DOUBLE_EQ(Evaluate(truth, dets).map, 0.0);
  VocOptions inclusive;
  inclusive.test = IouTest::kGreaterEqual;
  EXPECT_DOUBLE_EQ(Evaluate(truth, dets, inclusive).map, 1.0);
}

TEST(VocEval, DuplicateIsAFalsePositiveWithoutFallback) {
  // The second detection's best truth is taken; COCO would fall back to the other truth.
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 100));
  truth.samples[0].objects.push_back(BoxObject(1, 20, 0, 100, 100));
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 100, 0.9));
  dets.samples[0].objects.push_back(BoxObject(1, 5, 0, 100, 100, 0.8));
  VocEvaluation e = Evaluate(truth, dets);
  EXPECT_EQ(e.classes[0].true_positives, 1);
  EXPECT_EQ(e.classes[0].false_positives, 1);
  EXPECT_NEAR(e.map, 6.0 / 11, 1e-12);  // recall 0.5 at precision 1
}

TEST(VocEval, DifficultTruthIsNeitherCountedNorPenalised) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  Object hard = BoxObject(1, 200, 200, 50, 50);
  hard.difficult = true;
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 100));
  truth.samples[0].objects.push_back(hard);
  dets.samples[0].objects.push_back(BoxObject(1, 200, 200, 50, 50, 0.95));  // on the difficult one
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 100, 100, 0.9));
  VocOptions all_point;
  all_point.mode = ApMode::kAllPoint;
  VocEvaluation e = Evaluate(truth, dets, all_point);
  EXPECT_EQ(e.classes[0].npos, 1);
  EXPECT_EQ(e.classes[0].false_positives, 0);
  EXPECT_DOUBLE_EQ(e.map, 1.0);
}

TEST(VocEval, AllPointClassWithoutTruthsIsLeftOutOfTheMean) {
  Dataset truth = EmptyDataset(1, 2), dets = EmptyDataset(1, 2);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 10, 10));
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 10, 10, 0.9));
  dets.samples[0].objects.push_back(BoxObject(2, 0, 0, 10, 10, 0.9));
  VocOptions all_point;
  all_point.mode = ApMode::kAllPoint;
  VocEvaluation e = Evaluate(truth, dets, all_point);
  EXPECT_TRUE(std::isnan(e.classes[1].ap));
  EXPECT_DOUBLE_EQ(e.map, 1.0);
  // The 11-point formula gives such a class 0, and DOTA_devkit averages it in.
  EXPECT_DOUBLE_EQ(Evaluate(truth, dets).map, 0.5);
}

TEST(DotaEval, QuadrilateralsMatchByPolygonOverlap) {
  // A diamond inside its box has polygon IoU 0.5 (not > 0.5) but box IoU 1.
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  Object diamond;
  diamond.category_id = 1;
  diamond.geometry = Polygon{{{Point(10, 0), Point(20, 10), Point(10, 20), Point(0, 10)}}};
  truth.samples[0].objects.push_back(diamond);
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 20, 20, 0.9));
  VocOptions dota;
  dota.overlap = Overlap::kDotaPolygon;
  EXPECT_DOUBLE_EQ(Evaluate(truth, dets, dota).map, 0.0);
  EXPECT_DOUBLE_EQ(Evaluate(truth, dets).map, 1.0);
}

}  // namespace
}  // namespace graspkit::infer
