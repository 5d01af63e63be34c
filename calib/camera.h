// SPDX-License-Identifier: MIT
// A calibrated camera: pinhole with OpenCV's (k1, k2, p1, p2, k3) distortion ("plumb_bob"
// in ROS), or OpenCV's fisheye model (k1..k4, "equidistant" in ROS). Pixel coordinates
// follow OpenCV and ROS: the centre of the top-left pixel is (0, 0), so a point at
// OpenCV x is at graspkit pixel-frame x + 0.5.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace graspkit::calib {

enum class CameraModel { kPinhole, kFisheye };

// "pinhole" / "fisheye".
const char* CameraModelName(CameraModel model);

struct Camera {
  CameraModel model = CameraModel::kPinhole;
  int width = 0, height = 0;  // image size in pixels; 0 when unknown
  double fx = 0, fy = 0, cx = 0, cy = 0;
  // Pinhole: k1 k2 p1 p2 k3 (always 5). Fisheye: k1 k2 k3 k4 (always 4).
  std::vector<double> distortion = std::vector<double>(5, 0.0);

  cv::Matx33d K() const;
  cv::Mat Distortion() const;  // 1 x n, CV_64F
  // Projects points in the camera frame (metres, z forward) to pixels.
  std::vector<Eigen::Vector2d> Project(const std::vector<Eigen::Vector3d>& p_in_camera) const;
};

// The number of distortion coefficients the model has (5 or 4).
int DistortionCount(CameraModel model);

// Projection of one camera-frame point with the parameters laid out as in
// CameraParameters(): [fx, fy, cx, cy, d0, d1, ...]. Templated for Ceres' automatic
// differentiation; the same formulas as cv::projectPoints / cv::fisheye::projectPoints.
template <typename T>
void ProjectPinhole(const T* intrinsics, const T* p, T* pixel) {
  const T x = p[0] / p[2], y = p[1] / p[2];
  const T* d = intrinsics + 4;
  const T r2 = x * x + y * y;
  const T radial = T(1) + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  const T xd = x * radial + T(2) * d[2] * x * y + d[3] * (r2 + T(2) * x * x);
  const T yd = y * radial + d[2] * (r2 + T(2) * y * y) + T(2) * d[3] * x * y;
  pixel[0] = intrinsics[0] * xd + intrinsics[2];
  pixel[1] = intrinsics[1] * yd + intrinsics[3];
}

template <typename T>
void ProjectFisheye(const T* intrinsics, const T* p, T* pixel) {
  using std::atan;
  using std::sqrt;
  const T x = p[0] / p[2], y = p[1] / p[2];
  const T* d = intrinsics + 4;
  const T r2 = x * x + y * y;
  T scale = T(1);
  if (r2 > T(1e-16)) {
    const T r = sqrt(r2);
    const T theta = atan(r);
    const T t2 = theta * theta;
    const T theta_d = theta * (T(1) + t2 * (d[0] + t2 * (d[1] + t2 * (d[2] + t2 * d[3]))));
    scale = theta_d / r;
  }
  pixel[0] = intrinsics[0] * x * scale + intrinsics[2];
  pixel[1] = intrinsics[1] * y * scale + intrinsics[3];
}

// [fx, fy, cx, cy, distortion...] and back.
std::vector<double> CameraParameters(const Camera& camera);
void SetCameraParameters(const std::vector<double>& parameters, Camera& camera);

}  // namespace graspkit::calib
