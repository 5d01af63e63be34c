// SPDX-License-Identifier: MIT
#include "annotate/detection_match.h"

#include <gtest/gtest.h>

namespace graspkit::annotate {
namespace {

Object Obj(int category, Geometry g, std::optional<double> score = std::nullopt) {
  Object o;
  o.category_id = category;
  o.geometry = std::move(g);
  o.score = score;
  return o;
}

TEST(GeometryIou, BoxesExactlyAndRotatedBoxesByPixels) {
  EXPECT_DOUBLE_EQ(GeometryIou(Box{0, 0, 10, 10}, Box{5, 0, 15, 10}, 0, 0), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(GeometryIou(Box{0, 0, 10, 10}, Box{20, 20, 30, 30}, 0, 0), 0.0);
  // An unrotated rotated box equal to the box: IoU 1 through rasterisation.
  EXPECT_NEAR(GeometryIou(Box{10, 10, 30, 20}, RotatedBox{20, 15, 20, 10, 0}, 64, 64), 1.0, 1e-9);
}

TEST(MatchDetections, GreedyByScoreSameClassAboveThreshold) {
  const std::vector<Object> truth = {Obj(1, Box{0, 0, 10, 10}), Obj(1, Box{20, 0, 30, 10}), Obj(2, Box{40, 0, 50, 10})};
  const std::vector<Object> detections = {
      Obj(1, Box{1, 0, 11, 10}, 0.6),    // matches truth 0 (IoU 0.82) but after the 0.9 one
      Obj(1, Box{0, 0, 10, 10}, 0.9),    // takes truth 0
      Obj(2, Box{20, 0, 30, 10}, 0.8),   // wrong class over truth 1: false positive
      Obj(2, Box{44, 0, 54, 10}, 0.7)};  // IoU 6/14 < 0.5 with truth 2: false positive
  const DetectionMatch m = MatchDetections(truth, detections, 0.5, 64, 64);
  EXPECT_EQ(m.truth_of_detection, (std::vector<int>{-1, 0, -1, -1}));
  EXPECT_EQ(m.detection_of_truth, (std::vector<int>{1, -1, -1}));
  EXPECT_DOUBLE_EQ(m.iou_of_detection[1], 1.0);
}

}  // namespace
}  // namespace graspkit::annotate
