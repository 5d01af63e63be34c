// SPDX-License-Identifier: MIT
// graspkit's organised normals against PCL's own routines on the same neighbourhoods: the
// covariance of NormalEstimation (computeMeanAndCovarianceMatrix), its eigenvector
// (eigen33), its orientation (flipNormalTowardsViewpoint) and curvature (solvePlaneParameters'
// lambda0 / trace), in double. PCL's float path (as NormalEstimation runs it by default) is
// compared in bench/depth: it is the less exact of the two where they differ.
#include <cmath>

#include <gtest/gtest.h>
#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "core/random.h"
#include "depth/camera_rays.h"
#include "depth/depth_noise.h"
#include "depth/normals.h"
#include "depth/scene.h"
#include "depth/scene_render.h"

namespace graspkit::depth {
namespace {

void ExpectEqualToPcl(const cv::Mat& depth, const CameraRays& rays) {
  const cv::Mat cloud = PointCloud(depth, rays);
  const cv::Mat normals = OrganizedNormals(cloud, 2);
  pcl::PointCloud<pcl::PointXYZ> pcl_cloud;
  pcl_cloud.width = cloud.cols, pcl_cloud.height = cloud.rows;
  pcl_cloud.points.resize(static_cast<size_t>(cloud.cols) * cloud.rows);
  for (int r = 0; r < cloud.rows; ++r)
    for (int c = 0; c < cloud.cols; ++c) {
      const cv::Vec3f v = cloud.at<cv::Vec3f>(r, c);
      pcl_cloud.points[r * cloud.cols + c] = pcl::PointXYZ(v[0], v[1], v[2]);
    }
  pcl::Indices indices;
  int compared = 0;
  double worst = 0, worst_curvature = 0;
  for (int r = 0; r < cloud.rows; ++r)
    for (int c = 0; c < cloud.cols; ++c) {
      const cv::Vec4f n = normals.at<cv::Vec4f>(r, c);
      if (!(cloud.at<cv::Vec3f>(r, c)[2] > 0)) {
        ASSERT_TRUE(std::isnan(n[0]));
        continue;
      }
      indices.clear();
      for (int rr = std::max(0, r - 2); rr <= std::min(cloud.rows - 1, r + 2); ++rr)
        for (int cc = std::max(0, c - 2); cc <= std::min(cloud.cols - 1, c + 2); ++cc)
          if (cloud.at<cv::Vec3f>(rr, cc)[2] > 0) indices.push_back(rr * cloud.cols + cc);
      Eigen::Matrix3d covariance;
      Eigen::Vector4d centroid;
      if (indices.size() < 3) {
        ASSERT_TRUE(std::isnan(n[0]));
        continue;
      }
      ASSERT_GT(pcl::computeMeanAndCovarianceMatrix(pcl_cloud, indices, covariance, centroid), 0u);
      double eigenvalue = 0;
      Eigen::Vector3d normal;
      pcl::eigen33(covariance, eigenvalue, normal);
      const pcl::PointXYZ& q = pcl_cloud.points[r * cloud.cols + c];
      Eigen::Vector3d plane = normal;
      pcl::flipNormalTowardsViewpoint(q, 0.0f, 0.0f, 0.0f, plane);
      const double curvature = std::abs(eigenvalue / covariance.trace());
      const double d = std::max({std::abs(n[0] - plane[0]), std::abs(n[1] - plane[1]), std::abs(n[2] - plane[2])});
      ASSERT_LE(d, 1e-6) << "pixel " << c << ", " << r;
      worst = std::max(worst, d);
      worst_curvature = std::max(worst_curvature, std::abs(n[3] - curvature));
      ++compared;
    }
  EXPECT_LE(worst_curvature, 1e-6);
  EXPECT_GT(compared, cloud.rows * cloud.cols / 2);
  std::printf("compared %d normals with PCL's: largest component difference %.2e, curvature %.2e\n", compared, worst,
              worst_curvature);
}

TEST(PclNormals, RenderedSceneCleanAndWithSensorNoise) {
  SceneConfig config = *ParseSceneConfig("seed: 4\nobjects: [5, 6]\nstack_p: 0.8\n", "(test)");
  const CameraRays rays(config.camera);
  const Scene scene = MakeScene(config, "pcl");
  RenderedScene r = RenderScene(scene, config, rays, config.BaseFromCamera(), cv::Mat(), config.noise.baseline_m);
  ExpectEqualToPcl(r.depth, rays);
  RandomStream rng(1, "noise");
  ApplySensorNoise(r.depth, r.shadow, config.noise, config.camera.fx, rng);
  ExpectEqualToPcl(r.depth, rays);
}

}  // namespace
}  // namespace graspkit::depth
