// SPDX-License-Identifier: MIT
// Pixels to rays and back for a depth camera, at the one place where the two pixel
// frames meet. OpenCV and ROS intrinsics put the centre of pixel (i, j) at (i, j);
// graspkit's continuous frame puts it at (i + 0.5, j + 0.5). Every function here takes
// and gives graspkit pixel coordinates and converts exactly once (half a pixel is about
// 0.6 mm at 0.75 m, a third of a gripper's tolerance).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "calib/camera.h"

namespace graspkit::depth {

// A pinhole camera (with OpenCV's distortion, when the file has one) and the ray of the
// centre of every pixel, as normalised coordinates (x / z, y / z) in the camera frame:
// computed for a camera without distortion, undistorted once into a table with it.
class CameraRays {
 public:
  explicit CameraRays(const calib::Camera& camera);

  const calib::Camera& camera() const { return camera_; }
  int width() const { return camera_.width; }
  // Whether Ray() comes from the undistorted table (else it is affine in col and row).
  bool distorted() const { return distorted_; }
  int height() const { return camera_.height; }

  // (x / z, y / z) of the centre of pixel (col, row): arithmetic without distortion (no
  // table to fetch from memory), the undistorted table with it.
  Eigen::Vector2d Ray(int col, int row) const {
    if (!distorted_) return {(col - camera_.cx) * inv_fx_, (row - camera_.cy) * inv_fy_};
    const size_t i = 2 * (static_cast<size_t>(row) * camera_.width + col);
    return {rays_[i], rays_[i + 1]};
  }
  // The camera-frame point (metres) seen at the centre of pixel (col, row) at depth z.
  Eigen::Vector3d Deproject(int col, int row, double z) const {
    const Eigen::Vector2d r = Ray(col, row);
    return {r.x() * z, r.y() * z, z};
  }
  // A camera-frame point in graspkit pixel coordinates (centre of the top-left pixel at
  // (0.5, 0.5)). The point must be in front of the camera.
  Eigen::Vector2d Project(const Eigen::Vector3d& p_in_camera) const;
  // The ray (x / z, y / z) through any graspkit pixel coordinate.
  Eigen::Vector2d RayAt(const Eigen::Vector2d& pixel) const;

 private:
  calib::Camera camera_;
  bool distorted_ = false;
  double inv_fx_ = 0, inv_fy_ = 0;
  std::vector<double> rays_;  // interleaved x, y per pixel; only with distortion
};

}  // namespace graspkit::depth
