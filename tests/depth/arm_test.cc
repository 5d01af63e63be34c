// SPDX-License-Identifier: MIT
#include "depth/arm.h"

#include <gtest/gtest.h>

#include "core/files.h"
#include "tests/kit/test_kit.h"

namespace graspkit::depth {
namespace {

Arm SampleArm() { return *ReadArm(testing::SourceDir() / "samples/depth/arm-4dof.yaml"); }

TEST(Arm, InverseThenForwardKinematicsReturnsTheTarget) {
  const Arm arm = SampleArm();
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.4, 0.1, 0.05), Eigen::Vector3d(0.3, -0.2, 0.12), Eigen::Vector3d(0.5, 0, 0.0)}) {
    const ArmSolution s = SolveArm(arm, p, Eigen::Vector3d(0, 0, -1));
    ASSERT_TRUE(s.reachable) << s.reason;
    EXPECT_NEAR((ArmToolPoint(arm, s.joints_deg) - p).norm(), 0, 1e-9);
    // A straight-down approach: the joint pitches sum to -90 degrees.
    EXPECT_NEAR(s.joints_deg[1] + s.joints_deg[2] + s.joints_deg[3], -90, 1e-9);
  }
}

TEST(Arm, TooFarSaysHowFar) {
  const ArmSolution s = SolveArm(SampleArm(), Eigen::Vector3d(0.9, 0, 0.05), Eigen::Vector3d(0, 0, -1));
  EXPECT_FALSE(s.reachable);
  EXPECT_NE(s.reason.find("beyond the arm's reach of 600 mm"), std::string::npos) << s.reason;
}

TEST(Arm, ApproachOutOfTheArmsPlaneIsRefused) {
  const ArmSolution s = SolveArm(SampleArm(), Eigen::Vector3d(0.4, 0, 0.05), Eigen::Vector3d(0, 0.5, -1).normalized());
  EXPECT_FALSE(s.reachable);
  EXPECT_NE(s.reason.find("out of the arm's vertical plane"), std::string::npos) << s.reason;
}

TEST(Arm, JointLimitNamesTheJoint) {
  Arm arm = SampleArm();
  arm.joints[0].max_deg = 10;  // the base cannot turn left
  const ArmSolution s = SolveArm(arm, Eigen::Vector3d(0.3, 0.3, 0.05), Eigen::Vector3d(0, 0, -1));
  EXPECT_FALSE(s.reachable);
  EXPECT_NE(s.reason.find("joint base_yaw would be at 45.0 deg"), std::string::npos) << s.reason;
}

TEST(Arm, BadFilesNameTheKeyAndLine) {
  auto bad = ParseArm("links_m: [0.3, 0.3]\njoints: []\n", "arm.yaml");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("links_m"), std::string::npos);
  EXPECT_EQ(bad.error().where, "line 1");
  auto unknown = ParseArm("links: 1\n", "arm.yaml");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("unknown key 'links'"), std::string::npos);
  auto key = ParseArm("? [links_m]\n: 1\n", "arm.yaml");
  ASSERT_FALSE(key);
  EXPECT_NE(key.error().message.find("arm: a key must be plain text"), std::string::npos) << key.error().message;
}

}  // namespace
}  // namespace graspkit::depth
