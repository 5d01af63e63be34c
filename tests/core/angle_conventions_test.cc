// SPDX-License-Identifier: MIT
// Each convention is checked on one rectangle worked out by hand: 40 px long, 10 px wide,
// centre (100, 50), its long side turned 30 degrees clockwise on screen from +x, i.e.
// canonical {100, 50, 40, 10, pi/6}. Its short side points at 120 (= -60) degrees.
#include "core/angle_conventions.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"

namespace graspkit {
namespace {

constexpr double kPi = std::numbers::pi;
const RotatedBox kTruth{100, 50, 40, 10, kPi / 6};

void ExpectBox(const RotatedBox& b, const RotatedBox& want, double tol = 1e-9) {
  EXPECT_NEAR(b.cx, want.cx, tol);
  EXPECT_NEAR(b.cy, want.cy, tol);
  EXPECT_NEAR(b.w, want.w, tol);
  EXPECT_NEAR(b.h, want.h, tol);
  EXPECT_NEAR(b.angle_rad, want.angle_rad, tol);
}

// Same covered rectangle: every corner of one is a corner of the other.
void ExpectSameRectangle(const RotatedBox& a, const RotatedBox& b, double tol = 1e-9) {
  const auto ca = Corners(a), cb = Corners(b);
  for (const Point& p : ca) {
    double best = 1e300;
    for (const Point& q : cb) best = std::min(best, cv::norm(p - q));
    EXPECT_LT(best, tol) << "corner (" << p.x << ", " << p.y << ") missing";
  }
}

TEST(Canonical, SwapsTallBoxesAndWrapsTheAngle) {
  ExpectBox(Canonical({0, 0, 2, 4, 0}), {0, 0, 4, 2, -kPi / 2});
  ExpectBox(Canonical({0, 0, 4, 2, kPi}), {0, 0, 4, 2, 0});
  ExpectBox(Canonical({0, 0, 4, 2, kPi / 2}), {0, 0, 4, 2, -kPi / 2});
  ExpectBox(Canonical({0, 0, 4, 2, -kPi / 2}), {0, 0, 4, 2, -kPi / 2});
  ExpectBox(Canonical({100, 50, 10, 40, -kPi / 3}), kTruth);
  const RotatedBox tall{3, 4, 2, 9, 2.5};
  ExpectSameRectangle(Canonical(tall), tall);
}

TEST(RoLabelImg, DemoBoxWithWidthShorterThanHeight) {
  // cgvict/roLabelImg demo2.xml, first robndbox: w 77.571, h 185.3599, angle 3.070897.
  const RotatedBox c = FromRoLabelImg(256.6015, 155.1881, 77.571, 185.3599, 3.070897);
  // By hand: swap, add pi/2 -> 4.6416933, minus pi -> 1.5001006.
  ExpectBox(c, {256.6015, 155.1881, 185.3599, 77.571, 3.070897 + kPi / 2 - kPi});
  ExpectSameRectangle(c, RotatedBox{256.6015, 155.1881, 77.571, 185.3599, 3.070897}, 1e-9);
  const RotatedBox back = ToRoLabelImg(c);
  EXPECT_GE(back.angle_rad, 0);
  EXPECT_LT(back.angle_rad, kPi);
  ExpectBox(back, {256.6015, 155.1881, 185.3599, 77.571, 3.070897 + kPi / 2 - kPi});
}

TEST(RoLabelImg, AngleRangeIsZeroToPi) {
  ExpectBox(ToRoLabelImg(kTruth), kTruth);
  // Long side at -60 degrees: roLabelImg writes it as 120 degrees.
  ExpectBox(ToRoLabelImg({100, 50, 40, 10, -kPi / 3}), {100, 50, 40, 10, 2 * kPi / 3});
  ExpectBox(FromRoLabelImg(100, 50, 40, 10, 2 * kPi / 3), {100, 50, 40, 10, -kPi / 3});
}

TEST(OpenCv, OldAndNewMinAreaRectRangesGiveTheSameBox) {
  // OpenCV < 4.5.1 ([-90, 0)): width = the side at -60 degrees, i.e. the short one.
  ExpectBox(FromOpenCv(cv::RotatedRect({100, 50}, {10, 40}, -60)), kTruth, 1e-5);
  // OpenCV 4.5.1 to 4.12 ((0, 90]): the long side at 30 degrees.
  ExpectBox(FromOpenCv(cv::RotatedRect({100, 50}, {40, 10}, 30)), kTruth, 1e-5);
  // A square: 90 in 4.5.1, -90 in 4.2 (opencv #19749); the same rectangle.
  ExpectBox(FromOpenCv(cv::RotatedRect({5, 5}, {4, 4}, 90)),
            FromOpenCv(cv::RotatedRect({5, 5}, {4, 4}, -90)), 1e-6);
}

TEST(OpenCv, ToOpenCvIsLongSideInMinus90To90) {
  const cv::RotatedRect r = ToOpenCv(kTruth);
  EXPECT_FLOAT_EQ(r.angle, 30);
  EXPECT_FLOAT_EQ(r.size.width, 40);
  EXPECT_FLOAT_EQ(r.size.height, 10);
  EXPECT_FLOAT_EQ(ToOpenCv({0, 0, 4, 2, -kPi / 2}).angle, -90);
  EXPECT_FLOAT_EQ(ToOpenCv({0, 0, 4, 2, kPi / 2 - 1e-12}).angle, -90);  // float rounds to 90
}

TEST(OpenCv, CornersAgreeWithRotatedRectPoints) {
  for (double angle : {0.0, 0.4, -1.1, 1.5}) {
    const RotatedBox box{100, 50, 40, 10, angle};
    cv::Point2f pts[4];
    ToOpenCv(box).points(pts);
    RotatedBox from_points = MinAreaRect(std::vector<Point>(pts, pts + 4));
    ExpectBox(from_points, Canonical(box), 1e-4);
  }
}

TEST(OpenCv, InstalledMinAreaRectNormalisesToTheExactBox) {
  for (double angle : {0.0, 0.3, -0.7, 1.2, kPi / 2}) {
    const RotatedBox truth = Canonical({100, 50, 40, 10, angle});
    const auto c = Corners(truth);
    std::vector<cv::Point2f> f(c.begin(), c.end());
    const RotatedBox from_cv = FromOpenCv(cv::minAreaRect(f));
    ExpectSameRectangle(from_cv, truth, 1e-3);
    EXPECT_NEAR(from_cv.w, 40, 1e-3);
    EXPECT_NEAR(std::remainder(from_cv.angle_rad - truth.angle_rad, kPi), 0, 1e-5);
  }
}

TEST(Mmrotate, Le90IsCanonical) {
  ExpectBox(ToMmrotate(kTruth, MmrotateVersion::kLe90), kTruth);
  ExpectBox(ToMmrotate({100, 50, 10, 40, -kPi / 3}, MmrotateVersion::kLe90), kTruth);
}

TEST(Mmrotate, Le135ShiftsTheRangeToMinus45To135) {
  ExpectBox(ToMmrotate(kTruth, MmrotateVersion::kLe135), kTruth);
  // Long side at -60 degrees lies outside [-45, 135): becomes 120 degrees.
  ExpectBox(ToMmrotate({100, 50, 40, 10, -kPi / 3}, MmrotateVersion::kLe135),
            {100, 50, 40, 10, 2 * kPi / 3});
  ExpectBox(ToMmrotate({0, 0, 4, 2, -kPi / 4}, MmrotateVersion::kLe135), {0, 0, 4, 2, -kPi / 4});
  ExpectBox(FromMmrotate({100, 50, 40, 10, 2 * kPi / 3}, MmrotateVersion::kLe135),
            {100, 50, 40, 10, -kPi / 3});
}

TEST(Mmrotate, OcIsZeroExclusiveToNinetyWithSwaps) {
  ExpectBox(ToMmrotate(kTruth, MmrotateVersion::kOc), kTruth);
  // Long side at -60: +90 with a swap gives the short side at 30 degrees.
  ExpectBox(ToMmrotate({100, 50, 40, 10, -kPi / 3}, MmrotateVersion::kOc),
            {100, 50, 10, 40, kPi / 6});
  // An upright box is 90 degrees in oc (as OpenCV >= 4.5.1 reports it).
  ExpectBox(ToMmrotate({0, 0, 40, 10, 0}, MmrotateVersion::kOc), {0, 0, 10, 40, kPi / 2});
  ExpectBox(FromMmrotate({100, 50, 10, 40, kPi / 6}, MmrotateVersion::kOc),
            {100, 50, 40, 10, -kPi / 3});
  ExpectBox(FromMmrotate({0, 0, 10, 40, kPi / 2}, MmrotateVersion::kOc), {0, 0, 40, 10, 0});
}

TEST(Ultralytics, ZeroToNinetySwappingLikeRegularizeRboxes) {
  ExpectBox(ToUltralytics(kTruth), kTruth);
  // t = -60 deg: t mod pi = 120 >= 90 -> swap; t mod 90 = 30.
  ExpectBox(ToUltralytics({100, 50, 40, 10, -kPi / 3}), {100, 50, 10, 40, kPi / 6});
  ExpectBox(ToUltralytics({0, 0, 40, 10, 0}), {0, 0, 40, 10, 0});
  ExpectBox(ToUltralytics({0, 0, 40, 10, -kPi / 2}), {0, 0, 10, 40, 0});
  ExpectBox(FromUltralytics({100, 50, 10, 40, kPi / 6}), {100, 50, 40, 10, -kPi / 3});
}

TEST(Detectron2, DegreesCounterClockwise) {
  const RotatedBox d = ToDetectron2(kTruth);
  ExpectBox(d, {100, 50, 40, 10, -30});
  ExpectBox(FromDetectron2(100, 50, 40, 10, -30), kTruth);
  // Short side first at 60 degrees CCW (= -60 CW): the same rectangle.
  ExpectBox(FromDetectron2(100, 50, 10, 40, 60), kTruth);
  ExpectBox(FromDetectron2(100, 50, 40, 10, 150), kTruth);  // 180-degree equivalent
}

TEST(Datumaro, DegreesClockwiseAnyRange) {
  ExpectBox(FromDatumaro(100, 50, 40, 10, 30), kTruth);
  ExpectBox(FromDatumaro(100, 50, 40, 10, -150), kTruth);
  ExpectBox(FromDatumaro(100, 50, 10, 40, 120), kTruth);
  ExpectBox(ToDatumaro(kTruth), {100, 50, 40, 10, 30});
}

TEST(FromCornersKeepingStart, KeepsTheStartVertexAndHead) {
  const auto c = Corners(kTruth);
  ExpectBox(FromCornersKeepingStart(c), kTruth);
  // Starting at p2 reverses the head: same sides, angle 30 - 180 = -150 degrees.
  ExpectBox(FromCornersKeepingStart({c[2], c[3], c[0], c[1]}), {100, 50, 40, 10, -5 * kPi / 6});
  // Starting at p1 puts the short side first.
  ExpectBox(FromCornersKeepingStart({c[1], c[2], c[3], c[0]}), {100, 50, 10, 40, 2 * kPi / 3});
}

TEST(Cornell, FirstEdgeIsTheGraspAxis) {
  // p0 -> p1 = (30, -30): opening 30 sqrt 2, pointing up-right (CW angle -45 degrees);
  // p1 -> p2 = (10, 10): jaw 10 sqrt 2. Centre = mean = (120, 90).
  const std::array<Point, 4> c{{{100, 100}, {130, 70}, {140, 80}, {110, 110}}};
  const Grasp g = GraspFromCornell(c);
  EXPECT_NEAR(g.cx, 120, 1e-12);
  EXPECT_NEAR(g.cy, 90, 1e-12);
  EXPECT_NEAR(g.opening, 30 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(g.jaw, 10 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(g.angle_rad, -kPi / 4, 1e-12);
  // GG-CNN: atan2(-(y1 - y0), x1 - x0) = atan2(30, 30) = +45 degrees, anticlockwise.
  EXPECT_NEAR(ToGgcnnAngle(g), kPi / 4, 1e-12);
  const auto back = CornellCorners(g);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(back[i].x, c[i].x, 1e-9);
    EXPECT_NEAR(back[i].y, c[i].y, 1e-9);
  }
}

TEST(Cornell, ReversedAxisIsTheSameGrasp) {
  // A grasp is symmetric under 180 degrees: p0 -> p1 pointing down-left is the same.
  const std::array<Point, 4> c{{{140, 80}, {110, 110}, {100, 100}, {130, 70}}};
  EXPECT_NEAR(GraspFromCornell(c).angle_rad, -kPi / 4, 1e-12);
}

TEST(Jacquard, ThetaIsDegreesClockwiseAsStored) {
  // "512;400;30;60;20": the fingers close along (cos 30, sin 30), down-right on screen.
  const Grasp g = GraspFromJacquard(512, 400, 30, 60, 20);
  EXPECT_NEAR(g.angle_rad, kPi / 6, 1e-12);
  EXPECT_EQ(g.opening, 60);
  EXPECT_EQ(g.jaw, 20);
  const auto c = Corners(g);
  EXPECT_NEAR((c[1] - c[0]).x, 60 * std::cos(kPi / 6), 1e-9);
  EXPECT_NEAR((c[1] - c[0]).y, 30, 1e-9);
  // GG-CNN loads Jacquard as -theta (anticlockwise): -30 degrees.
  EXPECT_NEAR(ToGgcnnAngle(g), -kPi / 6, 1e-12);
  const auto j = ToJacquard(g);
  EXPECT_NEAR(j[2], 30, 1e-12);
  EXPECT_EQ(j[3], 60);
  // 120 degrees is the same grasp as -60.
  EXPECT_NEAR(GraspFromJacquard(0, 0, 120, 60, 20).angle_rad, -kPi / 3, 1e-12);
}

TEST(Ggcnn, AngleIsTheNegatedWrappedAngle) {
  EXPECT_NEAR(FromGgcnnAngle(kPi / 4), -kPi / 4, 1e-15);
  EXPECT_NEAR(ToGgcnnAngle(Grasp{0, 0, 1, 1, -kPi / 2}), -kPi / 2, 1e-15);  // +90 wraps
  EXPECT_NEAR(FromGgcnnAngle(ToGgcnnAngle(Grasp{0, 0, 1, 1, 0.7})), 0.7, 1e-15);
}

TEST(CanonicalGrasp, WrapsWithoutSwappingOpeningAndJaw) {
  const Grasp g = CanonicalGrasp(Grasp{1, 2, 5, 30, 2.0});
  EXPECT_EQ(g.opening, 5);
  EXPECT_EQ(g.jaw, 30);
  EXPECT_NEAR(g.angle_rad, 2.0 - kPi, 1e-15);
}

TEST(GraspAngleEncoding, SinCosOfTwiceTheAngle) {
  const auto e = EncodeGraspAngle(kPi / 3);
  EXPECT_NEAR(e[0], std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(e[1], -0.5, 1e-15);
  EXPECT_NEAR(DecodeGraspAngle(e[0], e[1]), kPi / 3, 1e-15);
  // theta and theta + pi encode alike and decode to the wrapped one.
  const auto f = EncodeGraspAngle(kPi / 3 + kPi);
  EXPECT_NEAR(DecodeGraspAngle(f[0], f[1]), kPi / 3, 1e-12);
  // The range end: +-90 degrees both decode to -90.
  EXPECT_NEAR(DecodeGraspAngle(0, -1), -kPi / 2, 1e-15);
  EXPECT_NEAR(DecodeGraspAngle(-0.0, -1), -kPi / 2, 1e-15);
  // Unnormalised network outputs decode by direction.
  EXPECT_NEAR(DecodeGraspAngle(2 * e[0], 2 * e[1]), kPi / 3, 1e-15);
}

}  // namespace
}  // namespace graspkit
