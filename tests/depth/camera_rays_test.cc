// SPDX-License-Identifier: MIT
#include "depth/camera_rays.h"

#include <gtest/gtest.h>

namespace graspkit::depth {
namespace {

TEST(CameraRays, PixelCentresAreOpenCvIntegersAndGraspkitHalves) {
  calib::Camera c;
  c.width = 640, c.height = 480, c.fx = 600, c.fy = 610, c.cx = 319.5, c.cy = 239.5;
  const CameraRays rays(c);
  // Pixel (100, 50)'s centre is OpenCV (100, 50), graspkit (100.5, 50.5).
  const Eigen::Vector2d r = rays.Ray(100, 50);
  EXPECT_DOUBLE_EQ(r.x(), (100 - 319.5) / 600);
  EXPECT_DOUBLE_EQ(r.y(), (50 - 239.5) / 610);
  const Eigen::Vector2d pixel = rays.Project(rays.Deproject(100, 50, 0.75));
  EXPECT_NEAR(pixel.x(), 100.5, 1e-9);
  EXPECT_NEAR(pixel.y(), 50.5, 1e-9);
  const Eigen::Vector2d back = rays.RayAt(Eigen::Vector2d(100.5, 50.5));
  EXPECT_NEAR((back - r).norm(), 0, 1e-15);
}

TEST(CameraRays, DistortedRaysProjectBackToTheirPixels) {
  calib::Camera c;
  c.width = 160, c.height = 120, c.fx = 150, c.fy = 150, c.cx = 80, c.cy = 60;
  c.distortion = {-0.2, 0.05, 0.001, -0.001, 0};
  const CameraRays rays(c);
  for (int row : {0, 30, 119})
    for (int col : {0, 80, 159}) {
      const Eigen::Vector2d pixel = rays.Project(rays.Deproject(col, row, 1.0));
      EXPECT_NEAR(pixel.x(), col + 0.5, 1e-6);
      EXPECT_NEAR(pixel.y(), row + 0.5, 1e-6);
    }
}

}  // namespace
}  // namespace graspkit::depth
