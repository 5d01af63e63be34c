// SPDX-License-Identifier: MIT
// The pieces of the inference engine with rules of their own: Ultralytics' letterbox
// (Python's half-to-even rounding), the mapping back to the photo, torchvision's NMS
// (strictly greater IoU suppresses, classes apart), Ultralytics' rotated Fast NMS
// (a suppressed box still suppresses) and its probabilistic IoU.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "infer/letterbox.h"
#include "infer/nms.h"

namespace graspkit::infer {
namespace {

InputSpec Square(int size) {
  InputSpec spec;
  spec.width = spec.height = size;
  return spec;
}

TEST(Letterbox, CentresThePhotoOnGrey) {
  const LetterboxMap map = PlanLetterbox(640, 480, Square(320));
  EXPECT_DOUBLE_EQ(map.gain_x, 0.5);
  EXPECT_EQ(map.resized_width, 320);
  EXPECT_EQ(map.resized_height, 240);
  EXPECT_EQ(map.pad_left, 0);
  EXPECT_EQ(map.pad_top, 40);
}

TEST(Letterbox, RoundsHalfToEvenAsPython) {
  // 477 * 0.5 = 238.5: Python's round gives 238 (std::round would give 239), so the
  // padding is (320 - 238) / 2 = 41 above.
  const LetterboxMap map = PlanLetterbox(640, 477, Square(320));
  EXPECT_EQ(map.resized_height, 238);
  EXPECT_EQ(map.pad_top, 41);
}

TEST(Letterbox, OddPaddingPutsTheExtraPixelAfter) {
  // 320 - 239 = 81: round(40.5 - 0.1) = 40 above, round(40.5 + 0.1) = 41 below.
  const LetterboxMap map = PlanLetterbox(640, 478, Square(320));
  EXPECT_EQ(map.resized_height, 239);
  EXPECT_EQ(map.pad_top, 40);
}

TEST(Letterbox, BlobIsRgbOver255WithGreyPadding) {
  cv::Mat photo(2, 4, CV_8UC3, cv::Scalar(10, 20, 30));  // BGR
  cv::Mat blob, scratch;
  MakeBlob(photo, Square(4), blob, scratch);
  ASSERT_EQ(blob.dims, 4);
  const float* b = blob.ptr<float>();
  // Channel 0 is red: 30 / 255; the top row is padding (114).
  EXPECT_FLOAT_EQ(b[0 * 16 + 0], 114.f / 255.f);
  EXPECT_FLOAT_EQ(b[0 * 16 + 4], 30.f / 255.f);
  EXPECT_FLOAT_EQ(b[2 * 16 + 4], 10.f / 255.f);
}

TEST(Letterbox, BoxesBackToThePhotoAreClipped) {
  const LetterboxMap map = PlanLetterbox(640, 480, Square(320));
  const Box b = map.BoxToPhoto(-4, 30, 100, 300);
  EXPECT_DOUBLE_EQ(b.x0, 0);    // (-4 - 0) / 0.5 clipped to 0
  EXPECT_DOUBLE_EQ(b.y0, 0);    // (30 - 40) / 0.5 clipped
  EXPECT_DOUBLE_EQ(b.x1, 200);
  EXPECT_DOUBLE_EQ(b.y1, 480);  // (300 - 40) / 0.5 = 520 clipped
}

Candidate BoxCandidate(float x0, float y0, float x1, float y1, float score, int category = 0) {
  Candidate c;
  c.x0 = x0, c.y0 = y0, c.x1 = x1, c.y1 = y1, c.score = score, c.category = category;
  return c;
}

TEST(ClassNms, SuppressesOnlyAboveTheThresholdAndOnlyWithinAClass) {
  const std::vector<Candidate> c = {
      BoxCandidate(0, 0, 10, 10, 0.9f),
      BoxCandidate(0, 0, 10, 5, 0.8f),      // IoU 0.5 with the first: not > 0.5, kept
      BoxCandidate(1, 0, 10, 10, 0.7f),     // IoU 0.9: suppressed
      BoxCandidate(1, 0, 10, 10, 0.6f, 1),  // the same box in another class: kept
  };
  EXPECT_EQ(ClassNms(c, 0.5f, /*agnostic=*/false, 300), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(ClassNms(c, 0.5f, /*agnostic=*/true, 300), (std::vector<int>{0, 1}));
  EXPECT_EQ(ClassNms(c, 0.5f, /*agnostic=*/false, 2), (std::vector<int>{0, 1}));
}

Candidate Rotated(float cx, float cy, float w, float h, float angle, float score) {
  Candidate c;
  c.x0 = cx, c.y0 = cy, c.x1 = w, c.y1 = h, c.angle_rad = angle, c.score = score;
  return c;
}

TEST(RotatedFastNms, ASuppressedBoxStillSuppresses) {
  // a overlaps b, b overlaps c, a and c are apart: greedy NMS would keep a and c; Fast NMS
  // drops c because b, itself dropped, overlaps it.
  const std::vector<Candidate> c = {Rotated(0, 0, 10, 10, 0, 0.9f), Rotated(3, 0, 10, 10, 0, 0.8f),
                                    Rotated(6, 0, 10, 10, 0, 0.7f)};
  ASSERT_GE(ProbIou(c[0], c[1]), 0.5f);
  ASSERT_GE(ProbIou(c[1], c[2]), 0.5f);
  ASSERT_LT(ProbIou(c[0], c[2]), 0.5f);
  EXPECT_EQ(RotatedFastNms(c, 0.5f, /*agnostic=*/false, 300), (std::vector<int>{0}));
}

TEST(ProbIou, IdenticalBoxesAndTurnedSquares) {
  const Candidate a = Rotated(5, 5, 8, 4, 0.3f, 1);
  // Ultralytics' eps terms keep the self-overlap just under 1: torch's batch_probiou gives
  // 0.99953 on its diagonal in float32 (the eps inside the logarithm and the square root).
  EXPECT_NEAR(ProbIou(a, a), 0.99953, 2e-5);
  // A square's Gaussian is round: turning it changes nothing.
  EXPECT_NEAR(ProbIou(Rotated(0, 0, 6, 6, 0, 1), Rotated(1, 0, 6, 6, 0.7f, 1)),
              ProbIou(Rotated(0, 0, 6, 6, 0, 1), Rotated(1, 0, 6, 6, 0, 1)), 1e-6);
}

}  // namespace
}  // namespace graspkit::infer
