// SPDX-License-Identifier: MIT
#include "calib/transform.h"

#include <gtest/gtest.h>

namespace graspkit::calib {
namespace {

TEST(Transform, RollPitchYawIsZyx) {
  const double roll = 0.3, pitch = -0.4, yaw = 1.2;
  const Eigen::Matrix3d r = AxisAngle(Eigen::Vector3d::UnitZ(), yaw) * AxisAngle(Eigen::Vector3d::UnitY(), pitch) *
                            AxisAngle(Eigen::Vector3d::UnitX(), roll);
  const Eigen::Vector3d rpy = RollPitchYaw(r);
  EXPECT_NEAR(rpy.x(), roll, 1e-12);
  EXPECT_NEAR(rpy.y(), pitch, 1e-12);
  EXPECT_NEAR(rpy.z(), yaw, 1e-12);
}

TEST(Transform, RotationAngleIsGeodesicAndPreciseNearZero) {
  EXPECT_NEAR(RotationAngleDeg(AxisAngle({1, 2, 3}, 1e-7)), 1e-7 * 180 / M_PI, 1e-15);
  EXPECT_NEAR(RotationAngleDeg(AxisAngle({0, 1, 0}, M_PI * 0.75)), 135.0, 1e-9);
  const Rigid a = MakeRigid(AxisAngle({0, 0, 1}, 0.1), Eigen::Vector3d(0.1, 0, 0));
  const Rigid b = MakeRigid(AxisAngle({0, 0, 1}, 0.3), Eigen::Vector3d(0.1, 0.002, 0));
  EXPECT_NEAR(RotationErrorDeg(a, b), 0.2 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(TranslationErrorMm(a, b), 2.0, 1e-9);
}

TEST(Transform, CanonicalQuaternionHasNonNegativeW) {
  const Eigen::Quaterniond q = CanonicalQuaternion(AxisAngle({1, 0, 0}, 3.0));
  EXPECT_GE(q.w(), 0.0);
  EXPECT_NEAR(q.norm(), 1.0, 1e-12);
}

TEST(Transform, MeanOfPerturbedTransformsIsTheCentre) {
  const Rigid centre = MakeRigid(AxisAngle({1, 1, 0}, 0.5), Eigen::Vector3d(1, 2, 3));
  std::vector<Rigid> samples;
  for (const Eigen::Vector3d axis : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()}) {
    samples.push_back(centre * MakeRigid(AxisAngle(axis, 0.01), 0.001 * axis));
    samples.push_back(centre * MakeRigid(AxisAngle(axis, -0.01), -0.001 * axis));
  }
  const Rigid mean = MeanRigid(samples);
  EXPECT_LT(RotationErrorDeg(mean, centre), 1e-4);
  EXPECT_LT(TranslationErrorMm(mean, centre), 1e-9);
}

TEST(Transform, RvecTvecRoundTrip) {
  const Rigid x = MakeRigid(AxisAngle({0.2, -1, 0.5}, 2.0), Eigen::Vector3d(0.1, -0.2, 0.3));
  cv::Vec3d r, t;
  ToRvecTvec(x, r, t);
  const Rigid back = FromRvecTvec(r, t);
  EXPECT_LT(RotationErrorDeg(x, back), 1e-9);
  EXPECT_LT(TranslationErrorMm(x, back), 1e-9);
}

}  // namespace
}  // namespace graspkit::calib
