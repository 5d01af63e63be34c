// SPDX-License-Identifier: MIT
#include "motion/predict.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace graspkit::motion {
namespace {

constexpr double kPi = std::numbers::pi;

// An object observed at t = 0, 0.5, 1 s and predicted at 1.5 .. 3.5 s.
PredictItem Item(Point (*at)(double t), double (*angle)(double t), std::string group = "a") {
  PredictItem item;
  item.id = group + "1";
  item.group = group;
  for (double t : {0.0, 0.5, 1.0}) item.observed.push_back({t, at(t), angle(t)});
  for (double t : {1.5, 2.0, 2.5, 3.0, 3.5}) item.future_t_s.push_back(t);
  return item;
}

TEST(Predict, ConstantVelocityIsExactOnABelt) {
  const PredictItem item = Item([](double t) { return Point{10 + 20 * t, 30 - 4 * t}; }, [](double) { return 0.3; });
  const auto steps = PredictPhysics({item}, {})[0];
  ASSERT_EQ(steps.size(), 5u);
  for (size_t k = 0; k < 5; ++k) {
    const double t = item.future_t_s[k];
    EXPECT_NEAR(steps[k].p.x, 10 + 20 * t, 1e-9);
    EXPECT_NEAR(steps[k].p.y, 30 - 4 * t, 1e-9);
    EXPECT_NEAR(steps[k].angle_rad, 0.3, 1e-12);
  }
}

TEST(Predict, AnglesAreHalfTurnPeriodic) {
  // Observed at 89, -89 and 90 degrees: the same grasp axis; the mean is about 90, not 30.
  PredictItem item = Item([](double t) { return Point{t, 0}; }, [](double) { return 0.0; });
  item.observed[0].angle_rad = 89 * kPi / 180;
  item.observed[1].angle_rad = -89 * kPi / 180;
  item.observed[2].angle_rad = -90 * kPi / 180;
  const auto steps = PredictPhysics({item}, {})[0];
  EXPECT_NEAR(std::abs(steps[0].angle_rad), kPi / 2, 1 * kPi / 180);
}

TEST(Predict, ConstantAccelerationFollowsAParabola) {
  const PredictItem item = Item([](double t) { return Point{5 + 2 * t + 3 * t * t, 7 - t * t}; }, [](double t) { return 0.1 * t; });
  PredictOptions o;
  o.method = PredictMethod::kConstantAcceleration;
  const auto steps = PredictPhysics({item}, o)[0];
  for (size_t k = 0; k < 5; ++k) {
    const double t = item.future_t_s[k];
    EXPECT_NEAR(steps[k].p.x, 5 + 2 * t + 3 * t * t, 1e-8);
    EXPECT_NEAR(steps[k].p.y, 7 - t * t, 1e-8);
    EXPECT_NEAR(steps[k].angle_rad, 0.1 * t, 1e-9);  // the angle's rate
  }
}

TEST(Predict, KalmanMatchesConstantVelocityWithoutNoise) {
  const PredictItem item = Item([](double t) { return Point{10 + 20 * t, 30}; }, [](double) { return 0.0; });
  PredictOptions o;
  o.method = PredictMethod::kKalman;
  o.observation_noise_px = 1e-3;  // exact observations: the filter's velocity is the true one
  const auto steps = PredictPhysics({item}, o)[0];
  EXPECT_NEAR(steps[4].p.x, 10 + 20 * 3.5, 0.05);
}

Point OnTable(double radius, double phase, double t) {
  const double a = phase + 0.6 * t;  // 0.6 rad/s clockwise on screen
  return {64 + radius * std::cos(a), 64 + radius * std::sin(a)};
}

TEST(Predict, CircleIsExactOnATurntableAndTurnsTheGrasp) {
  std::vector<PredictItem> items = {
      Item([](double t) { return OnTable(30, 0.2, t); }, [](double t) { return 0.5 + 0.6 * t; }, "s"),
      Item([](double t) { return OnTable(15, 2.0, t); }, [](double t) { return -0.2 + 0.6 * t; }, "s")};
  PredictOptions o;
  o.method = PredictMethod::kCircle;
  const auto steps = PredictPhysics(items, o);
  for (size_t k = 0; k < 5; ++k) {
    const double t = items[0].future_t_s[k];
    EXPECT_NEAR(steps[0][k].p.x, OnTable(30, 0.2, t).x, 1e-6);
    EXPECT_NEAR(steps[1][k].p.y, OnTable(15, 2.0, t).y, 1e-6);
    const double want = std::remainder(0.5 + 0.6 * t, kPi);
    EXPECT_NEAR(std::remainder(steps[0][k].angle_rad - want, kPi), 0, 1e-9);
  }
  // Constant velocity misses the arc.
  o.method = PredictMethod::kConstantVelocity;
  EXPECT_GT(cv::norm(PredictPhysics(items, o)[0][4].p - OnTable(30, 0.2, 3.5)), 10);
}

TEST(Predict, CircleOnAStraightLineFallsBackToConstantVelocity) {
  const PredictItem item = Item([](double t) { return Point{10 + 20 * t, 30}; }, [](double) { return 0.0; });
  PredictOptions o;
  o.method = PredictMethod::kCircle;
  EXPECT_NEAR(PredictPhysics({item}, o)[0][4].p.x, 80, 1e-6);
}

TEST(Predict, BeltDirectionRemovesSidewaysDrift) {
  PredictItem item = Item([](double t) { return Point{10 + 20 * t, 30}; }, [](double) { return 0.0; });
  item.observed[2].p.y += 2;  // a noisy last observation
  PredictOptions o;
  o.belt_direction_rad = 0;
  const auto steps = PredictPhysics({item}, o)[0];
  EXPECT_NEAR(steps[4].p.y, 30 + 2.0 / 3, 1e-9);  // the mean height, not a slope
}

TEST(Predict, ParsesMethods) {
  EXPECT_EQ(*ParsePredictMethod("circle"), PredictMethod::kCircle);
  EXPECT_EQ(ParsePredictMethod("lstm").error().message, "unknown prediction method 'lstm' (known: cv, ca, kalman, circle, model)");
  PredictOptions o;
  o.observation_noise_px = 0;
  EXPECT_EQ(o.Validate().error().message, "observation_noise_px: value must be > 0, got 0");
}

}  // namespace
}  // namespace graspkit::motion
