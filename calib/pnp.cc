// SPDX-License-Identifier: MIT
#include "calib/pnp.h"

#include <opencv2/calib3d.hpp>

namespace graspkit::calib {

std::optional<Rigid> EstimateBoardPose(const Camera& camera, const std::vector<Eigen::Vector3d>& board,
                                       const BoardObservation& corners) {
  if (corners.size() < 4) return std::nullopt;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> pixels, normalised;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Eigen::Vector3d& p = board[corners.ids[k]];
    object.emplace_back(p.x(), p.y(), p.z());
    pixels.emplace_back(corners.pixels[k].x(), corners.pixels[k].y());
  }
  // Undistort to normalised coordinates so one code path serves both camera models.
  if (camera.model == CameraModel::kPinhole) {
    cv::undistortPoints(pixels, normalised, camera.K(), camera.Distortion());
  } else {
    cv::fisheye::undistortPoints(pixels, normalised, camera.K(), camera.Distortion());
  }
  cv::Vec3d rvec, tvec;
  try {
    if (!cv::solvePnP(object, normalised, cv::Matx33d::eye(), cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE))
      return std::nullopt;
    if (camera.model == CameraModel::kPinhole) {
      cv::solvePnPRefineLM(object, pixels, camera.K(), camera.Distortion(), rvec, tvec);
    } else {
      cv::solvePnPRefineLM(object, normalised, cv::Matx33d::eye(), cv::noArray(), rvec, tvec);
    }
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  if (!cv::checkRange(rvec) || !cv::checkRange(tvec) || tvec[2] <= 0) return std::nullopt;
  return FromRvecTvec(rvec, tvec);
}

std::vector<double> ReprojectionErrors(const Camera& camera, const std::vector<Eigen::Vector3d>& board,
                                       const BoardObservation& corners, const Rigid& camera_from_target) {
  std::vector<Eigen::Vector3d> p_in_camera;
  for (int id : corners.ids) p_in_camera.push_back(camera_from_target * board[id]);
  const std::vector<Eigen::Vector2d> projected = camera.Project(p_in_camera);
  std::vector<double> errors;
  for (size_t k = 0; k < projected.size(); ++k)
    errors.push_back(p_in_camera[k].z() > 0 ? (projected[k] - corners.pixels[k]).norm() : kBehindCameraPx);
  return errors;
}

std::vector<Eigen::Vector4d> CornerResiduals(const Camera& camera, const std::vector<Eigen::Vector3d>& board,
                                             const BoardObservation& corners, const Rigid& camera_from_target) {
  std::vector<Eigen::Vector3d> p_in_camera;
  for (int id : corners.ids) p_in_camera.push_back(camera_from_target * board[id]);
  const std::vector<Eigen::Vector2d> projected = camera.Project(p_in_camera);
  std::vector<Eigen::Vector4d> out;
  for (size_t k = 0; k < projected.size(); ++k) {
    if (p_in_camera[k].z() <= 0) continue;
    const Eigen::Vector2d d = projected[k] - corners.pixels[k];
    out.emplace_back(corners.pixels[k].x(), corners.pixels[k].y(), d.x(), d.y());
  }
  return out;
}

}  // namespace graspkit::calib
