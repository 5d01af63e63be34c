// SPDX-License-Identifier: MIT
#include "depth/normals.h"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "core/random.h"
#include "depth/camera_rays.h"

namespace graspkit::depth {
namespace {

calib::Camera TestCamera(int w = 64, int h = 48) {
  calib::Camera c;
  c.width = w, c.height = h, c.fx = c.fy = 60, c.cx = (w - 1) / 2.0, c.cy = (h - 1) / 2.0;
  return c;
}

TEST(PcaNormal, PlaneNormalTowardsTheViewpointWithZeroCurvature) {
  std::vector<Eigen::Vector3d> points;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) points.emplace_back(0.01 * i, 0.01 * j, 1.0 + 0.1 * 0.01 * i);
  const PcaResult r = PcaNormal(points);
  ASSERT_TRUE(r.valid);
  const Eigen::Vector3d expected = Eigen::Vector3d(0.1, 0, -1).normalized();  // towards (0, 0, 0)
  EXPECT_NEAR((r.normal - expected).norm(), 0, 1e-12);
  EXPECT_NEAR(r.curvature, 0, 1e-12);
  EXPECT_NEAR(r.centroid.z(), 1.0, 1e-12);
}

TEST(PcaNormal, CurvatureIsTheSmallestEigenvaluesShare) {
  // Points on a unit cube's corners: isotropic covariance, curvature 1/3.
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 8; ++k) points.emplace_back(k & 1, (k >> 1) & 1, 2 + ((k >> 2) & 1));
  const PcaResult r = PcaNormal(points);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.curvature, 1.0 / 3, 1e-12);
}

TEST(PcaNormal, FewerThanThreePointsHaveNoNormal) {
  EXPECT_FALSE(PcaNormal({Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1)}).valid);
}

TEST(SmallestEigenvector, MatchesEigensSolverOnRandomMatrices) {
  RandomStream rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3d a;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a(i, j) = rng.Normal();
    const Eigen::Matrix3d c = a * a.transpose();
    Eigen::Vector3d n, lambda;
    ASSERT_TRUE(SmallestEigenvector(c, n, lambda));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(c);
    EXPECT_NEAR(lambda[0], solver.eigenvalues()[0], 1e-9 * solver.eigenvalues()[2]);
    EXPECT_NEAR(std::abs(n.dot(solver.eigenvectors().col(0))), 1.0, 1e-8);
  }
}

// A depth image of the plane n . p = d seen through the test camera.
cv::Mat PlaneDepth(const CameraRays& rays, const Eigen::Vector3d& n, double d) {
  cv::Mat depth(rays.height(), rays.width(), CV_32F);
  for (int r = 0; r < depth.rows; ++r)
    for (int c = 0; c < depth.cols; ++c) {
      const Eigen::Vector2d ray = rays.Ray(c, r);
      depth.at<float>(r, c) = static_cast<float>(d / n.dot(Eigen::Vector3d(ray.x(), ray.y(), 1)));
    }
  return depth;
}

TEST(OrganizedNormals, APlaneHasItsNormalEverywhere) {
  const CameraRays rays(TestCamera());
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.1, 1).normalized();
  const cv::Mat cloud = PointCloud(PlaneDepth(rays, n, 0.8), rays);
  const cv::Mat normals = OrganizedNormals(cloud, 2);
  for (int r = 0; r < normals.rows; ++r)
    for (int c = 0; c < normals.cols; ++c) {
      const cv::Vec4f v = normals.at<cv::Vec4f>(r, c);
      // Float points: the plane is exact to about 1e-7 m.
      ASSERT_NEAR(std::abs(v[0] * n.x() + v[1] * n.y() + v[2] * n.z()), 1.0, 1e-6) << r << "," << c;
      ASSERT_LT(v[2], 0) << "oriented towards the camera";
      ASSERT_LT(v[3], 1e-6);
    }
}

TEST(OrganizedNormals, EqualsPcaOfTheSameNeighbourhoodWithHoles) {
  const CameraRays rays(TestCamera());
  RandomStream rng(9);
  cv::Mat depth(rays.height(), rays.width(), CV_32F);
  for (int r = 0; r < depth.rows; ++r)
    for (int c = 0; c < depth.cols; ++c)
      depth.at<float>(r, c) = rng.Bernoulli(0.1) ? 0.0f : static_cast<float>(0.7 + 0.002 * rng.Normal() + 0.001 * c);
  const cv::Mat cloud = PointCloud(depth, rays);
  const cv::Mat normals = OrganizedNormals(cloud, 2);
  int compared = 0;
  for (int r = 0; r < depth.rows; ++r)
    for (int c = 0; c < depth.cols; ++c) {
      const cv::Vec4f v = normals.at<cv::Vec4f>(r, c);
      if (depth.at<float>(r, c) == 0) {
        EXPECT_TRUE(std::isnan(v[0]));
        continue;
      }
      std::vector<Eigen::Vector3d> neighbourhood;
      for (int rr = std::max(0, r - 2); rr <= std::min(depth.rows - 1, r + 2); ++rr)
        for (int cc = std::max(0, c - 2); cc <= std::min(depth.cols - 1, c + 2); ++cc) {
          const cv::Vec3f p = cloud.at<cv::Vec3f>(rr, cc);
          if (p[2] > 0) neighbourhood.emplace_back(p[0], p[1], p[2]);
        }
      const PcaResult pca = PcaNormal(neighbourhood, Eigen::Vector3d::Zero());
      ASSERT_TRUE(pca.valid);
      // PcaNormal flips towards the viewpoint from the centroid, the organised path from
      // the pixel's point (as PCL does): compare up to sign.
      const double dot = pca.normal.x() * v[0] + pca.normal.y() * v[1] + pca.normal.z() * v[2];
      ASSERT_NEAR(std::abs(dot), 1.0, 1e-6) << r << "," << c;  // the map stores floats
      ASSERT_NEAR(pca.curvature, v[3], 1e-6);
      ++compared;
    }
  EXPECT_GT(compared, 2500);
}

}  // namespace
}  // namespace graspkit::depth
