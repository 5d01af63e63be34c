// SPDX-License-Identifier: MIT
#include "depth/camera_rays.h"

#include <stdexcept>

#include <opencv2/calib3d.hpp>

namespace graspkit::depth {

namespace {

bool HasDistortion(const calib::Camera& camera) {
  for (double d : camera.distortion) {
    if (d != 0) return true;
  }
  return false;
}

// OpenCV pixel coordinates (centre of the top-left pixel at 0, 0) to normalised rays.
std::vector<cv::Point2d> Undistort(const calib::Camera& camera, const std::vector<cv::Point2d>& pixels_cv) {
  std::vector<cv::Point2d> rays;
  if (camera.model == calib::CameraModel::kFisheye) {
    cv::fisheye::undistortPoints(pixels_cv, rays, camera.K(), camera.Distortion());
  } else {
    cv::undistortPoints(pixels_cv, rays, camera.K(), camera.Distortion(), cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
  }
  return rays;
}

}  // namespace

CameraRays::CameraRays(const calib::Camera& camera) : camera_(camera) {
  if (camera.width <= 0 || camera.height <= 0) throw std::invalid_argument("CameraRays needs the image size");
  distorted_ = HasDistortion(camera) || camera.model == calib::CameraModel::kFisheye;
  inv_fx_ = 1.0 / camera.fx, inv_fy_ = 1.0 / camera.fy;
  if (!distorted_) return;  // Ray() is arithmetic
  const size_t n = static_cast<size_t>(camera.width) * camera.height;
  rays_.resize(2 * n);
  std::vector<cv::Point2d> pixels;
  pixels.reserve(n);
  for (int row = 0; row < camera.height; ++row) {
    for (int col = 0; col < camera.width; ++col) pixels.emplace_back(col, row);
  }
  const std::vector<cv::Point2d> rays = Undistort(camera, pixels);
  for (size_t i = 0; i < n; ++i) {
    rays_[2 * i] = rays[i].x;
    rays_[2 * i + 1] = rays[i].y;
  }
}

Eigen::Vector2d CameraRays::Project(const Eigen::Vector3d& p) const {
  const std::vector<Eigen::Vector2d> pixel = camera_.Project({p});
  return pixel[0] + Eigen::Vector2d(0.5, 0.5);
}

Eigen::Vector2d CameraRays::RayAt(const Eigen::Vector2d& pixel) const {
  const cv::Point2d cv_pixel(pixel.x() - 0.5, pixel.y() - 0.5);
  if (!distorted_) return {(cv_pixel.x - camera_.cx) * inv_fx_, (cv_pixel.y - camera_.cy) * inv_fy_};
  const std::vector<cv::Point2d> ray = Undistort(camera_, {cv_pixel});
  return {ray[0].x, ray[0].y};
}

}  // namespace graspkit::depth
