// SPDX-License-Identifier: MIT
// The Cornell/Jacquard rectangle metric.
#include "infer/grasp_eval.h"

#include <numbers>

#include <gtest/gtest.h>

#include "tests/infer/eval_fixtures.h"

namespace graspkit::infer {
namespace {

using testing::EmptyDataset;

constexpr double kDeg = std::numbers::pi / 180;

Object GraspObject(double cx, double angle_deg, std::optional<double> score = std::nullopt) {
  Object o;
  o.category_id = 1;
  o.geometry = Grasp{cx, 50, 40, 20, angle_deg * kDeg};
  o.score = score;
  return o;
}

GraspEvaluation Evaluate(const Dataset& truth, const Dataset& dets) {
  EvalSet set = testing::BuildSet(truth, dets);
  return EvaluateGrasps(set, {});
}

TEST(GraspAngleGap, IsSymmetricUnderHalfTurns) {
  EXPECT_NEAR(GraspAngleGap(89 * kDeg, -89 * kDeg), 2 * kDeg, 1e-12);
  EXPECT_NEAR(GraspAngleGap(10 * kDeg, 190 * kDeg), 0, 1e-12);
  EXPECT_NEAR(GraspAngleGap(0, 90 * kDeg), 90 * kDeg, 1e-12);
}

TEST(GraspEval, TopOnePredictionDecidesEachImage) {
  Dataset truth = EmptyDataset(3, 1), dets = EmptyDataset(3, 1);
  for (auto& s : truth.samples) s.objects.push_back(GraspObject(50, 0));
  // Image 0: the top grasp is right. Image 1: the top grasp is 40 degrees off (a lower
  // scored right one does not count). Image 2: no prediction.
  dets.samples[0].objects.push_back(GraspObject(52, 20, 0.9));
  dets.samples[1].objects.push_back(GraspObject(50, 40, 0.9));
  dets.samples[1].objects.push_back(GraspObject(50, 0, 0.5));
  GraspEvaluation e = Evaluate(truth, dets);
  EXPECT_EQ(e.images, 3);
  EXPECT_EQ(e.successes, 1);
  EXPECT_TRUE(e.per_image[0].success);
  EXPECT_FALSE(e.per_image[1].success);
  EXPECT_FALSE(e.per_image[2].predicted);
  EXPECT_NEAR(e.accuracy, 1.0 / 3, 1e-12);
}

TEST(GraspEval, IouMustExceedAQuarter) {
  // Same angle, shifted along the opening: 40x20 rectangles overlapping by 12 of 40 give
  // IoU 12 / 68 < 0.25; by 20 give 20 / 60 > 0.25.
  Dataset truth = EmptyDataset(2, 1), dets = EmptyDataset(2, 1);
  for (auto& s : truth.samples) s.objects.push_back(GraspObject(50, 0));
  dets.samples[0].objects.push_back(GraspObject(78, 0, 0.9));
  dets.samples[1].objects.push_back(GraspObject(70, 0, 0.9));
  GraspEvaluation e = Evaluate(truth, dets);
  EXPECT_NEAR(e.per_image[0].best_iou, 12.0 / 68, 1e-9);
  EXPECT_FALSE(e.per_image[0].success);
  EXPECT_TRUE(e.per_image[1].success);
}

}  // namespace
}  // namespace graspkit::infer
