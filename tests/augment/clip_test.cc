// SPDX-License-Identifier: MIT
#include "augment/clip.h"

#include <gtest/gtest.h>

#include "augment/mask_warp.h"
#include "core/geometry_ops.h"
#include "core/rle.h"

#include <opencv2/imgproc.hpp>

namespace graspkit::augment {
namespace {

TEST(ClipRing, ConcaveRingSplitsIntoPartsThatKeepTheirOrientation) {
  // A U open at the top; the region cuts off its bottom, leaving two arms.
  std::vector<Point> u = {{0, 0}, {10, 0}, {10, 30}, {20, 30}, {20, 0}, {30, 0}, {30, 40}, {0, 40}};
  const ConvexRegion top = {{-5, -5}, {35, -5}, {35, 20}, {-5, 20}};
  for (bool reversed : {false, true}) {
    std::vector<Point> ring = u;
    if (reversed) std::reverse(ring.begin(), ring.end());
    const auto parts = ClipRing(ring, top);
    ASSERT_EQ(parts.size(), 2u);
    for (const auto& part : parts) {
      EXPECT_NEAR(std::abs(SignedArea(part)), 200, 1e-9);
      EXPECT_EQ(SignedArea(part) > 0, SignedArea(ring) > 0);
    }
  }
}

TEST(ClipRing, RingInsideIsReturnedUnchangedAndCutRingStartsNearItsStart) {
  const std::vector<Point> ring = {{2, 2}, {8, 2}, {8, 8}, {2, 8}};
  EXPECT_EQ(ClipRing(ring, CanvasRegion({10, 10})), (std::vector<std::vector<Point>>{ring}));
  const auto cut = ClipRing(ring, CanvasRegion({5, 10}));
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_EQ(cut[0].front(), Point(2, 2));
  EXPECT_NEAR(SignedArea(cut[0]), 18, 1e-9);
}

TEST(ClipRing, CutPartsLieExactlyInsideTheCanvas) {
  // Vertices a hair outside (as after a chain of transforms) and far outside.
  const std::vector<Point> ring = {{-30, 10}, {250.5, -1e-5}, {500.00001, 170.3}, {464.3, 338.0000115}, {20.2, 360}};
  const auto parts = ClipRing(ring, CanvasRegion({500, 338}));
  ASSERT_EQ(parts.size(), 1u);
  for (const Point& p : parts[0]) {
    EXPECT_GE(p.x, 0);
    EXPECT_LE(p.x, 500);
    EXPECT_GE(p.y, 0);
    EXPECT_LE(p.y, 338);
  }
}

TEST(ClipRing, InvalidRingIsClippedBySutherlandHodgman) {
  // A spike (out along x = 10 and back) makes the ring invalid for Boost.Geometry.
  const std::vector<Point> spiked = {{0, 0}, {10, 0}, {10, 10}, {10, 20}, {10, 10}, {0, 10}};
  const auto parts = ClipRing(spiked, CanvasRegion({5, 30}));
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_NEAR(SignedArea(parts[0]), 50, 1e-9);
}

TEST(ClipPolyline, PiecesFollowTheLineDirection) {
  const auto parts = ClipPolyline({{-5, 5}, {5, 5}, {5, 15}, {8, 15}, {8, 5}}, CanvasRegion({10, 10}));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0], (std::vector<Point>{{0, 5}, {5, 5}, {5, 10}}));
  EXPECT_EQ(parts[1], (std::vector<Point>{{8, 10}, {8, 5}}));
}

TEST(Intersect, TwoSquaresOverlapInTheirCommonRectangle) {
  const ConvexRegion a = CanvasRegion({10, 10});
  const ConvexRegion b = MapRegion(Translation(5, 5), a);
  EXPECT_NEAR(SignedArea(Intersect(a, b)), 25, 1e-9);
  EXPECT_TRUE(Intersect(a, MapRegion(Translation(20, 0), a)).empty());
  // A mirror keeps regions clockwise.
  EXPECT_GT(SignedArea(MapRegion(HorizontalFlip(10), a)), 0);
}

TEST(MaskRegions, DecodeAndEncodeOfAPartMatchTheWholeMask) {
  cv::Mat bits = cv::Mat::zeros(30, 40, CV_8U);
  cv::circle(bits, {20, 12}, 7, 1, cv::FILLED);
  const Mask mask = rle::Encode(bits);
  const cv::Rect roi(10, 3, 21, 19);
  const cv::Mat part = DecodeRegion(mask, roi);
  EXPECT_EQ(cv::countNonZero(part != bits(roi)), 0);
  EXPECT_EQ(EncodePlaced(part, roi.tl(), 30, 40), mask);
}

TEST(MaskRegions, WarpOfTheExtentEqualsAWarpOfTheWholeMask) {
  cv::Mat bits = cv::Mat::zeros(120, 160, CV_8U);
  cv::ellipse(bits, {70, 60}, {40, 20}, 30, 0, 360, 1, cv::FILLED);
  const Homography h = Rotation(0.5, {80, 60}) * Scaling(1.2, 0.9, {80, 60});
  const WarpedMask warped = WarpMask(rle::Encode(bits), h, bits.size(), CanvasRegion(bits.size()));
  cv::Mat whole;
  cv::warpAffine(bits, whole, cv::Mat(ToPixelIndexFrame(h)).rowRange(0, 2), bits.size(), cv::INTER_NEAREST);
  // Equal up to OpenCV's 1/1024-pixel fixed-point rounding of the sample positions.
  EXPECT_LE(cv::countNonZero(rle::Decode(warped.mask) != whole), 5);
  EXPECT_NEAR(warped.kept_px, cv::countNonZero(whole), 5);
  EXPECT_EQ(warped.kept_px, warped.mapped_px);  // nothing left the canvas
}

}  // namespace
}  // namespace graspkit::augment
