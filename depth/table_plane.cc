// SPDX-License-Identifier: MIT
#include "depth/table_plane.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"
#include "depth/normals.h"

namespace graspkit::depth {

namespace {

// Every 4th pixel in each direction outside the objects: enough for a plane, 1/16 the cost.
std::vector<Eigen::Vector3d> Background(const cv::Mat& depth, const CameraRays& rays, const cv::Mat& objects) {
  std::vector<Eigen::Vector3d> points;
  for (int r = 0; r < depth.rows; r += 4) {
    const float* z = depth.ptr<float>(r);
    const uchar* o = objects.empty() ? nullptr : objects.ptr<uchar>(r);
    for (int c = 0; c < depth.cols; c += 4) {
      if (z[c] > 0 && !(o && o[c])) points.push_back(rays.Deproject(c, r, z[c]));
    }
  }
  return points;
}

}  // namespace

TablePlane PlaneFromPose(const Eigen::Isometry3d& base_from_camera, const cv::Mat& depth, const CameraRays& rays,
                         const cv::Mat& objects) {
  TablePlane plane;
  plane.from_pose = true;
  plane.up = base_from_camera.linear().transpose() * Eigen::Vector3d::UnitZ();
  // height = (base_from_camera * p).z - table_z = up . p + t.z - table_z.
  std::vector<Eigen::Vector3d> points = Background(depth, rays, objects);
  std::vector<double> z;
  z.reserve(points.size());
  for (const Eigen::Vector3d& p : points) z.push_back(plane.up.dot(p));
  double table = 0;
  if (!z.empty()) {
    std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
    table = z[z.size() / 2];
  }
  plane.offset = -table;
  return plane;
}

std::optional<TablePlane> FitTablePlane(const cv::Mat& depth, const CameraRays& rays, const cv::Mat& objects) {
  const std::vector<Eigen::Vector3d> points = Background(depth, rays, objects);
  if (points.size() < 100) return std::nullopt;
  RandomStream rng(0x7ab1e);
  constexpr double kBand = 0.005;
  Eigen::Vector3d best_n = Eigen::Vector3d::Zero();
  double best_d = 0;
  size_t best_count = 0;
  const int64_t n = static_cast<int64_t>(points.size());
  for (int iteration = 0; iteration < 300; ++iteration) {
    const Eigen::Vector3d& a = points[rng.UniformInt(0, n - 1)];
    const Eigen::Vector3d& b = points[rng.UniformInt(0, n - 1)];
    const Eigen::Vector3d& c = points[rng.UniformInt(0, n - 1)];
    Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-9) continue;
    normal.normalize();
    const double d = -normal.dot(a);
    size_t count = 0;
    for (const Eigen::Vector3d& p : points) count += std::abs(normal.dot(p) + d) < kBand;
    if (count > best_count) best_count = count, best_n = normal, best_d = d;
  }
  if (best_count < 3) return std::nullopt;
  std::vector<Eigen::Vector3d> inliers;
  for (const Eigen::Vector3d& p : points)
    if (std::abs(best_n.dot(p) + best_d) < kBand) inliers.push_back(p);
  const PcaResult pca = PcaNormal(inliers);  // oriented towards the camera centre
  if (!pca.valid) return std::nullopt;
  TablePlane plane;
  plane.up = pca.normal;
  plane.offset = -pca.normal.dot(pca.centroid);
  return plane;
}

}  // namespace graspkit::depth
