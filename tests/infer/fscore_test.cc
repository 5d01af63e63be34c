// SPDX-License-Identifier: MIT
// F-beta at fixed thresholds, the best confidence, and the confusion matrix.
#include "infer/fscore.h"

#include <gtest/gtest.h>

#include "tests/infer/eval_fixtures.h"

namespace graspkit::infer {
namespace {

using testing::BoxObject;
using testing::EmptyDataset;

FScoreEvaluation Evaluate(const Dataset& truth, const Dataset& dets, FScoreOptions options = {}) {
  EvalSet set = testing::BuildSet(truth, dets);
  return EvaluateFScore(set, options);
}

TEST(FBeta, FollowsTheDefinition) {
  EXPECT_DOUBLE_EQ(FBeta(0.5, 1.0, 1), 2 * 0.5 / 1.5);
  EXPECT_DOUBLE_EQ(FBeta(0.5, 1.0, 2), 5 * 0.5 / (4 * 0.5 + 1));
  EXPECT_DOUBLE_EQ(FBeta(0, 0, 1), 0);
}

TEST(FScore, CountsAtTheConfidenceAndFindsTheBestOne) {
  // Two truths. Detections: TP 0.9, FP 0.8, TP 0.3 (below conf 0.5).
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 10, 10));
  truth.samples[0].objects.push_back(BoxObject(1, 50, 50, 10, 10));
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 10, 10, 0.9));
  dets.samples[0].objects.push_back(BoxObject(1, 100, 100, 10, 10, 0.8));
  dets.samples[0].objects.push_back(BoxObject(1, 50, 50, 10, 10, 0.3));
  FScoreEvaluation e = Evaluate(truth, dets);
  EXPECT_EQ(e.overall.tp, 1);
  EXPECT_EQ(e.overall.fp, 1);
  EXPECT_EQ(e.overall.fn, 1);
  EXPECT_DOUBLE_EQ(e.overall.f, 0.5);
  // At 0.3: P = 2/3, R = 1, F = 0.8 (at 0.9: P = 1, R = 0.5, F = 2/3).
  EXPECT_DOUBLE_EQ(e.overall.best_confidence, 0.3);
  EXPECT_DOUBLE_EQ(e.overall.best_f, 0.8);
}

TEST(FScore, DifficultTruthsAreNeitherFoundNorMissed) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  Object hard = BoxObject(1, 0, 0, 10, 10);
  hard.difficult = true;
  truth.samples[0].objects.push_back(hard);
  dets.samples[0].objects.push_back(BoxObject(1, 0, 0, 10, 10, 0.9));
  FScoreEvaluation e = Evaluate(truth, dets);
  EXPECT_EQ(e.overall.tp + e.overall.fp + e.overall.fn, 0);
}

TEST(FScore, ConfusionMatrixMatchesAcrossClasses) {
  Dataset truth = EmptyDataset(1, 2), dets = EmptyDataset(1, 2);
  truth.samples[0].objects.push_back(BoxObject(1, 0, 0, 10, 10));    // a, seen as b
  truth.samples[0].objects.push_back(BoxObject(2, 50, 50, 10, 10));  // b, missed
  dets.samples[0].objects.push_back(BoxObject(2, 0, 0, 10, 10, 0.9));
  dets.samples[0].objects.push_back(BoxObject(1, 200, 200, 10, 10, 0.9));  // on nothing
  FScoreEvaluation e = Evaluate(truth, dets);
  EXPECT_EQ(e.confusion[0][1], 1);
  EXPECT_EQ(e.confusion[1][2], 1);
  EXPECT_EQ(e.confusion[2][0], 1);
  EXPECT_EQ(e.confusion[0][0], 0);
}

TEST(FScore, RotatedBoxesMatchByPolygonOverlap) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  Object t, d;
  t.category_id = d.category_id = 1;
  t.geometry = RotatedBox{50, 50, 40, 10, 0.0};
  d.geometry = RotatedBox{50, 50, 40, 10, 1.0};  // same centre, turned: IoU about 0.17
  d.score = 0.9;
  truth.samples[0].objects.push_back(t);
  dets.samples[0].objects.push_back(d);
  FScoreOptions rbox;
  rbox.iou_type = IouType::kRbox;
  EXPECT_EQ(Evaluate(truth, dets, rbox).overall.tp, 0);
  rbox.iou_threshold = 0.1;
  EXPECT_EQ(Evaluate(truth, dets, rbox).overall.tp, 1);
}

}  // namespace
}  // namespace graspkit::infer
