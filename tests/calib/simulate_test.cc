// SPDX-License-Identifier: MIT
#include "calib/simulate.h"

#include <gtest/gtest.h>

namespace graspkit::calib {
namespace {

TEST(Simulate, SameSeedSameData) {
  SimulationOptions o;
  o.poses = 5;
  const Simulation a = *Simulate(o), b = *Simulate(o);
  for (size_t i = 0; i < a.problem.views.size(); ++i) {
    EXPECT_EQ(a.problem.views[i].base_from_gripper.matrix(), b.problem.views[i].base_from_gripper.matrix());
    EXPECT_EQ(a.problem.views[i].corners.pixels, b.problem.views[i].corners.pixels);
  }
  o.seed = 2;
  const Simulation c = *Simulate(o);
  EXPECT_NE(a.problem.views[0].corners.pixels, c.problem.views[0].corners.pixels);
}

TEST(Simulate, EveryCornerIsInsideTheImageAndTheChainHolds) {
  SimulationOptions o;
  o.poses = 12;
  o.setup = Setup::kEyeToHand;
  o.rot_noise_deg = o.trans_noise_mm = o.pixel_noise_px = 0;
  const Simulation sim = *Simulate(o);
  for (size_t i = 0; i < sim.problem.views.size(); ++i) {
    const HandEyeView& v = sim.problem.views[i];
    ASSERT_EQ(v.corners.size(), 54u);
    for (const Eigen::Vector2d& p : v.corners.pixels) {
      EXPECT_GT(p.x(), 0);
      EXPECT_GT(p.y(), 0);
      EXPECT_LT(p.x(), o.camera.width);
      EXPECT_LT(p.y(), o.camera.height);
    }
    const Rigid chain = sim.true_x.inverse() * ChainRobot(o.setup, v.base_from_gripper) * sim.true_b;
    EXPECT_LT(TranslationErrorMm(chain, sim.true_camera_from_target[i]), 1e-9);
  }
}

TEST(Simulate, OutlierCountIsTheRoundedFraction) {
  SimulationOptions o;
  o.poses = 20;
  o.outliers = 0.1;
  const Simulation sim = *Simulate(o);
  EXPECT_EQ(std::count(sim.outlier.begin(), sim.outlier.end(), true), 2);
}

TEST(SimulationOptions, ValidateNamesFieldValueAndRule) {
  SimulationOptions o;
  o.poses = 2;
  EXPECT_EQ(o.Validate().error().ToString(), "poses is 2; it must be at least 3");
  o = {};
  o.outliers = 0.7;
  EXPECT_EQ(o.Validate().error().ToString(), "outliers is 0.7; it must be in [0, 0.5]");
  o = {};
  o.pixel_noise_px = -1;
  EXPECT_EQ(o.Validate().error().ToString(), "pixel_noise_px is -1; it must be at least 0");
}

}  // namespace
}  // namespace graspkit::calib
