// SPDX-License-Identifier: MIT
// Camera intrinsics files.
//
// Read: OpenCV FileStorage (YAML, XML or JSON with camera_matrix and
// distortion_coefficients, as calibrateCamera samples and graspkit write), ROS
// camera_info YAML (camera_matrix/data, distortion_model, distortion_coefficients/data),
// or a plain map with fx, fy, cx, cy [, distortion: [...]] at the top or under
// `intrinsics:` (industrial_calibration's cal_data.yaml). Fisheye is recognised from
// `distortion_model: equidistant` (ROS) or `camera_model: fisheye` (graspkit).
// Write: OpenCV FileStorage YAML and ROS camera_info YAML.
#pragma once

#include <filesystem>
#include <string>

#include "calib/camera.h"
#include "core/error.h"

namespace graspkit::calib {

Result<Camera> ReadCamera(const std::filesystem::path& path);

// OpenCV FileStorage YAML: image_width, image_height, camera_model, camera_matrix,
// distortion_coefficients, and rms_reprojection_px when rms_px >= 0.
std::string OpenCvCameraYaml(const Camera& camera, double rms_px = -1);

// ROS camera_info YAML (as camera_calibration writes it). The projection matrix is the
// undistorted camera matrix with every pixel valid (alpha 0, as ROS' calibrator does).
std::string RosCameraInfoYaml(const Camera& camera, const std::string& camera_name);

}  // namespace graspkit::calib
