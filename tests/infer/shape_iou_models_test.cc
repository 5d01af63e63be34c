// SPDX-License-Identifier: MIT
// The segm (mask) and polygon IoU models of the COCO matcher.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/rle.h"
#include "infer/coco_eval.h"
#include "infer/iou_model.h"
#include "tests/infer/eval_fixtures.h"

namespace graspkit::infer {
namespace {

using testing::EmptyDataset;

Object MaskObject(int x, int y, int w, int h, std::optional<double> score = std::nullopt) {
  cv::Mat m = cv::Mat::zeros(480, 640, CV_8U);
  cv::rectangle(m, cv::Rect(x, y, w, h), cv::Scalar(1), cv::FILLED);
  Object o;
  o.category_id = 1;
  o.geometry = rle::Encode(m);
  o.score = score;
  return o;
}

TEST(MaskIouModel, CountsPixelsAndCrowdUsesDetectionArea) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].objects.push_back(MaskObject(0, 0, 10, 10));
  Object crowd = MaskObject(100, 100, 50, 50);
  crowd.iscrowd = true;
  truth.samples[0].objects.push_back(crowd);
  dets.samples[0].objects.push_back(MaskObject(5, 0, 10, 10, 0.9));     // 50 / 150 with the first
  dets.samples[0].objects.push_back(MaskObject(110, 110, 10, 10, 0.8));  // inside the crowd: 1
  EvalSet set = testing::BuildSet(truth, dets);
  Result<std::unique_ptr<IouModel>> model = MakeMaskIouModel(set);
  ASSERT_TRUE(model) << model.error().ToString();
  std::vector<int> d = {0, 1}, g = {0, 1};
  double iou[4];
  (*model)->Compute(d, g, iou);
  EXPECT_DOUBLE_EQ(iou[0], 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(iou[1], 0.0);
  EXPECT_DOUBLE_EQ(iou[3], 1.0);
  EXPECT_DOUBLE_EQ((*model)->DetectionArea(1), 100.0);
}

TEST(MaskIouModel, RasterisesPolygonsAtTheImageSize) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  Object square;
  square.category_id = 1;
  square.geometry = Polygon{{{Point(0, 0), Point(10, 0), Point(10, 10), Point(0, 10)}}};
  truth.samples[0].objects.push_back(square);
  dets.samples[0].objects.push_back(MaskObject(0, 0, 10, 10, 0.9));
  EvalSet set = testing::BuildSet(truth, dets);
  CocoEvaluation e = EvaluateCoco(set, **MakeMaskIouModel(set));
  EXPECT_GT(e.stats[1], 0.99);  // frPoly's square matches the 10x10 mask at IoU 0.5
}

TEST(MaskIouModel, NeedsImageSizesForPolygons) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  truth.samples[0].width = truth.samples[0].height = 0;
  Object square;
  square.category_id = 1;
  square.geometry = Polygon{{{Point(0, 0), Point(10, 0), Point(10, 10)}}};
  truth.samples[0].objects.push_back(square);
  dets.samples[0].objects.push_back(MaskObject(0, 0, 10, 10, 0.9));
  EvalSet set = testing::BuildSet(truth, dets);
  EXPECT_EQ(MakeMaskIouModel(set).error().ToString(),
            "image 'img0' has no size, needed to rasterise its polygon for segm IoU");
}

TEST(PolygonIouModel, RotatedBoxesAndCrowd) {
  Dataset truth = EmptyDataset(1, 1), dets = EmptyDataset(1, 1);
  Object t;
  t.category_id = 1;
  t.geometry = RotatedBox{50, 50, 20, 10, 0.0};
  truth.samples[0].objects.push_back(t);
  Object d = t;
  d.geometry = RotatedBox{55, 50, 20, 10, 0.0};  // overlap 15 x 10 of 200: 150 / 250
  d.score = 0.5;
  dets.samples[0].objects.push_back(d);
  EvalSet set = testing::BuildSet(truth, dets);
  auto model = MakePolygonIouModel(set);
  std::vector<int> one = {0};
  double iou = 0;
  model->Compute(one, one, &iou);
  EXPECT_NEAR(iou, 150.0 / 250.0, 1e-12);
}

}  // namespace
}  // namespace graspkit::infer
