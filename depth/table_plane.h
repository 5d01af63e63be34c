// SPDX-License-Identifier: MIT
// The table plane in the camera frame, along whose normal heights are measured (from an
// oblique camera a far, tall object reads deeper than a near, short one, so raw depth
// orders stacks wrongly). Known from the camera's pose in the base frame (table normal =
// the base's z axis), or fitted to the depth image outside the objects by RANSAC.
#pragma once

#include <optional>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "depth/camera_rays.h"

namespace graspkit::depth {

struct TablePlane {
  Eigen::Vector3d up = Eigen::Vector3d(0, 0, -1);  // unit normal in the camera frame, towards the camera
  double offset = 0;                                // height(p) = up . p + offset, metres
  bool from_pose = false;

  double Height(const Eigen::Vector3d& p_camera) const { return up.dot(p_camera) + offset; }
};

// From the pose: the normal is base z; the offset puts the median height of the pixels
// outside `objects` (CV_8U, nonzero = an object) at 0.
TablePlane PlaneFromPose(const Eigen::Isometry3d& base_from_camera, const cv::Mat& depth_m, const CameraRays& rays,
                         const cv::Mat& objects);

// RANSAC (fixed seed, 300 hypotheses, 5 mm inlier band) over pixels outside `objects`,
// refined by PCA of the inliers. Empty when fewer than 100 pixels have depth.
std::optional<TablePlane> FitTablePlane(const cv::Mat& depth_m, const CameraRays& rays, const cv::Mat& objects);

}  // namespace graspkit::depth
