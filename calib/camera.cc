// SPDX-License-Identifier: MIT
#include "calib/camera.h"

#include "core/error.h"

namespace graspkit::calib {

const char* CameraModelName(CameraModel model) {
  return model == CameraModel::kPinhole ? "pinhole" : "fisheye";
}

int DistortionCount(CameraModel model) { return model == CameraModel::kPinhole ? 5 : 4; }

cv::Matx33d Camera::K() const { return cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1); }

cv::Mat Camera::Distortion() const {
  cv::Mat d(1, static_cast<int>(distortion.size()), CV_64F);
  for (size_t k = 0; k < distortion.size(); ++k) d.at<double>(0, static_cast<int>(k)) = distortion[k];
  return d;
}

std::vector<double> CameraParameters(const Camera& camera) {
  GRASPKIT_CHECK(static_cast<int>(camera.distortion.size()) == DistortionCount(camera.model),
                 "distortion count does not match the camera model");
  std::vector<double> out = {camera.fx, camera.fy, camera.cx, camera.cy};
  out.insert(out.end(), camera.distortion.begin(), camera.distortion.end());
  return out;
}

void SetCameraParameters(const std::vector<double>& parameters, Camera& camera) {
  camera.fx = parameters[0];
  camera.fy = parameters[1];
  camera.cx = parameters[2];
  camera.cy = parameters[3];
  camera.distortion.assign(parameters.begin() + 4, parameters.end());
}

std::vector<Eigen::Vector2d> Camera::Project(const std::vector<Eigen::Vector3d>& p_in_camera) const {
  const std::vector<double> parameters = CameraParameters(*this);
  std::vector<Eigen::Vector2d> out(p_in_camera.size());
  for (size_t k = 0; k < p_in_camera.size(); ++k) {
    if (model == CameraModel::kPinhole) {
      ProjectPinhole(parameters.data(), p_in_camera[k].data(), out[k].data());
    } else {
      ProjectFisheye(parameters.data(), p_in_camera[k].data(), out[k].data());
    }
  }
  return out;
}

}  // namespace graspkit::calib
