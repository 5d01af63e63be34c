// SPDX-License-Identifier: MIT
// Surface normals by principal component analysis, as PCL's NormalEstimation defines
// them: the eigenvector of the smallest eigenvalue of the neighbourhood's covariance
// (normalised by the point count), oriented towards the viewpoint, with the surface
// curvature lambda0 / (lambda0 + lambda1 + lambda2). Computed in double (PCL: float).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "depth/camera_rays.h"

namespace graspkit::depth {

struct PcaResult {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, towards the viewpoint; zero when undefined
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();  // ascending
  double curvature = 0;
  bool valid = false;  // at least 3 points and a defined smallest eigenvector
};

// The normal of `points` (optionally weighted), oriented so that it points towards
// `viewpoint` (PCL's flipNormalTowardsViewpoint).
PcaResult PcaNormal(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& viewpoint = Eigen::Vector3d::Zero(),
                    const std::vector<double>* weights = nullptr);

// The same for the `count` points `index` of `points` (unweighted).
PcaResult PcaNormal(const std::vector<Eigen::Vector3d>& points, const uint32_t* index, size_t count,
                    const Eigen::Vector3d& viewpoint = Eigen::Vector3d::Zero());

// From the 9 sums of a neighbourhood (count, sum of x, y, z, and of xx, xy, xz, yy, yz,
// zz, all relative to the same shift): the smallest eigenvector of the covariance and the
// curvature. Shared by PcaNormal and the organised path.
bool SmallestEigenvector(const Eigen::Matrix3d& covariance, Eigen::Vector3d& normal, Eigen::Vector3d& eigenvalues);

// Normals of every pixel of an organised point cloud (CV_32FC3, camera frame, metres;
// z = 0 means no point), over the (2 * radius + 1)^2 neighbourhood of valid points,
// oriented towards the camera centre. Output CV_32FC4: nx, ny, nz, curvature; NaN where
// the pixel has no point or fewer than 3 valid neighbours. Parallel over rows.
cv::Mat OrganizedNormals(const cv::Mat& points, int radius = 2);

// The organised point cloud of a depth image (CV_32F metres) seen through `rays`.
cv::Mat PointCloud(const cv::Mat& depth_m, const CameraRays& rays);

}  // namespace graspkit::depth
