// SPDX-License-Identifier: MIT
#include "calib/intrinsics.h"

#include <gtest/gtest.h>

#include "calib/simulate.h"

namespace graspkit::calib {
namespace {

// Board views of a known camera (corners from the simulator, 0.2 px noise).
Views SimulatedViews(const Camera& camera, int count) {
  SimulationOptions o;
  o.camera = camera;
  o.poses = count;
  o.pixel_noise_px = 0.2;
  o.rot_noise_deg = 0;
  o.trans_noise_mm = 0;
  const Simulation sim = *Simulate(o);
  Views views;
  views.image_size = cv::Size(camera.width, camera.height);
  for (const HandEyeView& v : sim.problem.views) views.views.push_back({v.name, {}, v.corners});
  return views;
}

class CameraModels : public ::testing::TestWithParam<CameraModel> {};

TEST_P(CameraModels, RecoversAKnownCamera) {
  Camera truth = SimulationOptions::DefaultCamera();
  truth.model = GetParam();
  truth.fx = 1010;
  truth.fy = 1005;
  truth.cx = 650;
  truth.cy = 500;
  truth.distortion = GetParam() == CameraModel::kPinhole ? std::vector<double>{-0.2, 0.08, 0.001, -0.0005, 0.0}
                                                         : std::vector<double>{0.05, -0.02, 0.01, -0.005};
  const Views views = SimulatedViews(truth, 15);
  IntrinsicsOptions options;
  options.model = GetParam();
  const Result<IntrinsicsResult> r = CalibrateIntrinsics(views, *ParseBoardSpec("chessboard:9x6:0.03"), options);
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_NEAR(r->camera.fx, truth.fx, 2.0);
  EXPECT_NEAR(r->camera.fy, truth.fy, 2.0);
  EXPECT_NEAR(r->camera.cx, truth.cx, 2.0);
  EXPECT_NEAR(r->camera.cy, truth.cy, 2.0);
  EXPECT_NEAR(r->camera.distortion[0], truth.distortion[0], 0.01);
  EXPECT_NEAR(r->rms_px, 0.2 * std::sqrt(2.0), 0.05);  // per-axis 0.2 px noise
  EXPECT_LE(r->rms_px, r->opencv_rms_px + 1e-6);  // OpenCV sees the pixels rounded to float
  ASSERT_EQ(r->std_dev.size(), 4u + truth.distortion.size());
  // The reported uncertainty is of the size of the actual error.
  EXPECT_LT(std::abs(r->camera.fx - truth.fx), 5 * r->std_dev[0]);
  EXPECT_EQ(r->images.size(), 15u);
}

INSTANTIATE_TEST_SUITE_P(Models, CameraModels, ::testing::Values(CameraModel::kPinhole, CameraModel::kFisheye));

TEST(Intrinsics, FixedParametersStayFixed) {
  const Views views = SimulatedViews(SimulationOptions::DefaultCamera(), 8);
  IntrinsicsOptions options;
  options.zero_tangent = true;
  options.fix_k3 = true;
  options.fix_aspect_ratio = true;
  const Result<IntrinsicsResult> r = CalibrateIntrinsics(views, *ParseBoardSpec("chessboard:9x6:0.03"), options);
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_EQ(r->camera.distortion[2], 0.0);
  EXPECT_EQ(r->camera.distortion[3], 0.0);
  EXPECT_EQ(r->camera.distortion[4], 0.0);
  EXPECT_DOUBLE_EQ(r->camera.fx, r->camera.fy);
  EXPECT_EQ(r->std_dev[8], 0.0);
}

TEST(Intrinsics, TooFewViewsWithTheBoardIsAnError) {
  Views views = SimulatedViews(SimulationOptions::DefaultCamera(), 4);
  views.views[0].corners = {};
  views.views[1].corners = {};
  IntrinsicsOptions options;
  options.images = "photos";
  const Result<IntrinsicsResult> r = CalibrateIntrinsics(views, *ParseBoardSpec("chessboard:9x6:0.03"), options);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().ToString(), "photos: board chessboard:9x6:0.03 found in 2 of 4 images; intrinsics need at least 3");
}

TEST(IntrinsicsOptions, ValidateNamesFieldValueAndRule) {
  IntrinsicsOptions o;
  o.outlier_factor = 1;
  EXPECT_EQ(o.Validate().error().ToString(), "outlier_factor is 1; it must be greater than 1");
  o = {};
  o.model = CameraModel::kFisheye;
  o.fix_k3 = true;
  EXPECT_EQ(o.Validate().error().ToString(),
            "zero_tangent and fix_k3 apply to the pinhole model only (fisheye has k1..k4)");
}

}  // namespace
}  // namespace graspkit::calib
