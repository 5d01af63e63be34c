// SPDX-License-Identifier: MIT
#include "augment/sequence.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/angle_conventions.h"
#include "core/geometry_ops.h"
#include "tests/augment/synth_fixtures.h"

namespace graspkit::augment {
namespace {

using testing::CutoutOf;
using testing::Rect;

constexpr double kPi = std::numbers::pi;

// A long slab: its grasp angle is well defined.
std::vector<Cutout> Slabs() { return {CutoutOf(Rect(40, 60, 160, 100), "slab", {255, 255, 255}, true)}; }

SequenceConfig Quiet(PlatformKind kind) {
  SequenceConfig config;
  config.platform.kind = kind;
  config.object_scale = {0.4, 0.6};
  config.margin_px = 20;
  return config;
}

// Difference of two grasp angles modulo 180 degrees, in (-pi/2, pi/2].
double AngleStep(double from, double to) { return WrapAngle(to - from, -kPi / 2, kPi); }

TEST(Sequence, ConveyorFuturePointsLieOnALineAtConstantSpacing) {
  const std::vector<Cutout> cutouts = Slabs();
  SequenceConfig config = Quiet(PlatformKind::kConveyor);
  config.platform.conveyor = {30, 20, {2, 5}};
  config.platform.px_per_cm = 3;
  config.horizon = 6;
  config.future_interval = 10;
  const SequenceMaker maker = *SequenceMaker::Create(cutouts, config);
  std::vector<uint8_t> frames(maker.SampleBytes());
  for (uint64_t i = 0; i < 20; ++i) {
    Report report;
    const SequenceSample sample = maker.Make(i, frames.data(), report);
    ASSERT_EQ(sample.objects.size(), 1u);
    const SequenceObject& o = sample.objects[0];
    ASSERT_EQ(o.future.size(), 6u);
    // Each step moves by the belt's velocity times 10 frames / 40 fps.
    const Point step = sample.motion.velocity_px_s * 0.25;
    const double speed_cm_s = cv::norm(sample.motion.velocity_px_s) / 3;
    EXPECT_GE(speed_cm_s, 2);
    EXPECT_LE(speed_cm_s, 5);
    const Point from_last_frame = Point{o.future[0].cx, o.future[0].cy} - Point{o.frames[2].cx, o.frames[2].cy};
    EXPECT_NEAR(cv::norm(from_last_frame - step), 0, 1e-9);
    for (size_t k = 1; k < o.future.size(); ++k) {
      const Point d{o.future[k].cx - o.future[k - 1].cx, o.future[k].cy - o.future[k - 1].cy};
      EXPECT_NEAR(cv::norm(d - step), 0, 1e-9) << "sample " << i << " step " << k;
      EXPECT_NEAR(AngleStep(o.future[k - 1].angle_rad, o.future[k].angle_rad), 0, 1e-9);
    }
    // The direction stays within the jitter of 30 degrees.
    EXPECT_NEAR(std::atan2(step.y, step.x) * 180 / kPi, 30, 20 + 1e-9);
  }
}

TEST(Sequence, TurntablePointsLieOnTheCircleAndTheAngleTurnsByTheSameStep) {
  const std::vector<Cutout> cutouts = Slabs();
  SequenceConfig config = Quiet(PlatformKind::kTurntable);
  config.platform.px_per_cm = 4;
  config.platform.turntable.radius_cm = {4, 9};
  config.platform.turntable.speed_deg_s = {10, 30};
  config.platform.turntable.centre_px = Point{60, 70};
  const SequenceMaker maker = *SequenceMaker::Create(cutouts, config);
  std::vector<uint8_t> frames(maker.SampleBytes());
  int clockwise = 0;
  for (uint64_t i = 0; i < 20; ++i) {
    Report report;
    const SequenceSample sample = maker.Make(i, frames.data(), report);
    const SequenceObject& o = sample.objects.at(0);
    const Point centre{60, 70};
    EXPECT_EQ(sample.motion.centre, centre);
    // Step: omega times 20 frames / 40 fps.
    const double step = sample.motion.omega_rad_s * 0.5;
    EXPECT_GE(std::abs(step), 10 * kPi / 180 * 0.5 - 1e-12);
    EXPECT_LE(std::abs(step), 30 * kPi / 180 * 0.5 + 1e-12);
    clockwise += step > 0;
    std::vector<Grasp> all = o.frames;
    all.insert(all.end(), o.future.begin(), o.future.end());
    const double radius = cv::norm(Point{all[0].cx, all[0].cy} - centre);
    EXPECT_GE(radius, 4 * 4 - 1e-9);
    EXPECT_LE(radius, 9 * 4 + 1e-9);
    for (size_t k = 1; k < all.size(); ++k) {
      const Point a = Point{all[k - 1].cx, all[k - 1].cy} - centre, b = Point{all[k].cx, all[k].cy} - centre;
      EXPECT_NEAR(cv::norm(b), radius, 1e-9) << "sample " << i << " point " << k;
      EXPECT_NEAR(WrapAngle(std::atan2(b.y, b.x) - std::atan2(a.y, a.x), -kPi, 2 * kPi), step, 1e-9);
      EXPECT_NEAR(AngleStep(all[k - 1].angle_rad, all[k].angle_rad), WrapAngle(step, -kPi / 2, kPi), 1e-9);
    }
  }
  EXPECT_GT(clockwise, 0);
  EXPECT_LT(clockwise, 20);
}

// The label is the second-moment grasp of the object's true mask: the rendered frames
// agree with it up to their pixel rounding.
TEST(Sequence, FrameLabelsAreTheMomentsOfTheRenderedMasks) {
  const std::vector<Cutout> cutouts = Slabs();
  for (const PlatformKind kind : {PlatformKind::kConveyor, PlatformKind::kTurntable}) {
    SequenceConfig config = Quiet(kind);
    config.size = {192, 160};
    const SequenceMaker maker = *SequenceMaker::Create(cutouts, config);
    std::vector<uint8_t> frames(maker.SampleBytes());
    for (uint64_t i = 0; i < 10; ++i) {
      Report report;
      const SequenceSample sample = maker.Make(i, frames.data(), report);
      for (int t = 0; t < config.frames; ++t) {
        const cv::Mat frame(config.size, CV_8U, frames.data() + t * config.size.area());
        const auto measured = GraspFromMask(frame);
        ASSERT_TRUE(measured);
        if (cv::countNonZero(frame.row(0)) || cv::countNonZero(frame.row(frame.rows - 1)) || cv::countNonZero(frame.col(0)) ||
            cv::countNonZero(frame.col(frame.cols - 1)))
          continue;  // cut by the border: its moments differ
        const Grasp& label = sample.objects[0].frames[t];
        EXPECT_NEAR(measured->grasp.cx, label.cx, 0.35) << PlatformName(kind) << " sample " << i << " frame " << t;
        EXPECT_NEAR(measured->grasp.cy, label.cy, 0.35);
        EXPECT_NEAR(AngleStep(measured->grasp.angle_rad, label.angle_rad), 0, 1.5 * kPi / 180);
      }
    }
  }
}

TEST(Sequence, SeveralObjectsKeepTheirIdsInEveryFrame) {
  const std::vector<Cutout> cutouts = {CutoutOf(Rect(40, 60, 160, 100), "slab", {255, 255, 255}, true),
                                       CutoutOf(testing::Star({100, 80}, 50, 25), "star", {255, 255, 255})};
  SequenceConfig config = Quiet(PlatformKind::kConveyor);
  config.size = {256, 256};
  config.objects = {3, 3};
  config.object_scale = {0.25, 0.25};
  const SequenceMaker maker = *SequenceMaker::Create(cutouts, config);
  std::vector<uint8_t> frames(maker.SampleBytes());
  int checked = 0;
  for (uint64_t i = 0; i < 10; ++i) {
    Report report;
    const SequenceSample sample = maker.Make(i, frames.data(), report);
    ASSERT_EQ(sample.objects.size(), 3u);
    for (int t = 0; t < config.frames; ++t) {
      const cv::Mat frame(config.size, CV_8U, frames.data() + t * config.size.area());
      for (const SequenceObject& o : sample.objects) {
        // The pixel under each object's label centre shows that object or one above it.
        const int value = frame.at<uint8_t>(static_cast<int>(o.frames[t].cy), static_cast<int>(o.frames[t].cx));
        EXPECT_GE(value, o.id) << "sample " << i << " frame " << t << " object " << o.id;
        checked += value == o.id;
      }
    }
  }
  EXPECT_GT(checked, 60);
}

TEST(Sequence, MaskNoiseChangesMasksButNotLabels) {
  const std::vector<Cutout> cutouts = Slabs();
  SequenceConfig clean = Quiet(PlatformKind::kConveyor);
  SequenceConfig noisy = clean;
  noisy.noise.p = 1;
  noisy.noise.boundary_jitter_px = 1.5;
  noisy.noise.holes = {2, 4};
  const SequenceMaker a = *SequenceMaker::Create(cutouts, clean);
  const SequenceMaker b = *SequenceMaker::Create(cutouts, noisy);
  std::vector<uint8_t> fa(a.SampleBytes()), fb(b.SampleBytes());
  Report report;
  const SequenceSample sa = a.Make(5, fa.data(), report), sb = b.Make(5, fb.data(), report);
  EXPECT_NE(fa, fb);
  EXPECT_EQ(sa.objects[0].future, sb.objects[0].future);
}

TEST(MaskNoise, ErosionDilationAndHoles) {
  cv::Mat square = cv::Mat::zeros(40, 40, CV_8U);
  square(cv::Rect(10, 10, 20, 20)).setTo(1);
  MaskNoise noise;
  noise.p = 1;
  cv::Mat bits = square.clone();
  RandomStream rng(1);
  noise.erode_dilate_px = {-2, -2};
  DisturbMask(bits, noise, rng);
  EXPECT_EQ(cv::countNonZero(bits), 16 * 16);
  bits = square.clone();
  noise.erode_dilate_px = {1, 1};
  DisturbMask(bits, noise, rng);
  EXPECT_EQ(cv::countNonZero(bits), 22 * 22 - 4);  // a 3x3 ellipse rounds the corners
  bits = square.clone();
  noise.erode_dilate_px = {0, 0};
  noise.holes = {3, 3};
  noise.hole_radius_px = {2, 2};
  DisturbMask(bits, noise, rng);
  EXPECT_LT(cv::countNonZero(bits), 400);
  EXPECT_GT(cv::countNonZero(bits), 400 - 3 * 13);
  bits = square.clone();
  noise.p = 0;
  DisturbMask(bits, noise, rng);
  EXPECT_EQ(cv::countNonZero(bits != square), 0);
}

TEST(MomentGrasp, SlabClosesAcrossItsLongAxis) {
  cv::Mat bits = cv::Mat::zeros(50, 80, CV_8U);
  bits(cv::Rect(10, 20, 60, 10)).setTo(1);  // 60 wide, 10 high
  const auto g = GraspFromMask(bits, {100, 200});
  ASSERT_TRUE(g);
  EXPECT_DOUBLE_EQ(g->grasp.cx, 140);
  EXPECT_DOUBLE_EQ(g->grasp.cy, 225);
  EXPECT_NEAR(g->grasp.angle_rad, -kPi / 2, 1e-12);  // fingers close vertically
  EXPECT_NEAR(g->grasp.opening, 10, 1e-9);
  EXPECT_NEAR(g->elongation, 6, 1e-9);
  EXPECT_FALSE(GraspFromMask(cv::Mat::zeros(5, 5, CV_8U)));
}

TEST(SequenceMaker, RefusesNoSourceObjects) {
  const auto maker = SequenceMaker::Create({}, SequenceConfig{});
  ASSERT_FALSE(maker);
  EXPECT_EQ(maker.error().ToString(), "no source objects to set moving");
}

}  // namespace
}  // namespace graspkit::augment

namespace graspkit::augment {
namespace {

TEST(MaskGrasp, AllLabelsInOnePassEqualEachLabelAlone) {
  // Labels 1..5 as random blobs over a frame whose width is not a multiple of 8 (the tail
  // after the 8-pixel steps is read one by one).
  RandomStream rng(9, "labels");
  cv::Mat labels = cv::Mat::zeros(61, 93, CV_8U);
  for (int v = 1; v <= 5; ++v)
    for (int k = 0; k < 40; ++k)
      labels.at<uint8_t>(static_cast<int>(rng.UniformInt(0, 60)), static_cast<int>(rng.UniformInt(0, 92))) = v;
  labels.at<uint8_t>(60, 92) = 5;  // the last pixel
  const auto all = GraspsFromLabels(labels, 6);  // label 6 absent
  ASSERT_EQ(all.size(), 7u);
  EXPECT_FALSE(all[6]);
  for (int v = 1; v <= 5; ++v) {
    const auto alone = GraspFromMask(labels == v);
    ASSERT_TRUE(alone && all[v]);
    EXPECT_NEAR(all[v]->grasp.cx, alone->grasp.cx, 1e-9);
    EXPECT_NEAR(all[v]->grasp.cy, alone->grasp.cy, 1e-9);
    EXPECT_NEAR(all[v]->grasp.angle_rad, alone->grasp.angle_rad, 1e-9);
    EXPECT_NEAR(all[v]->grasp.opening, alone->grasp.opening, 1e-9);
  }
}

}  // namespace
}  // namespace graspkit::augment
