// SPDX-License-Identifier: MIT
#include "calib/hand_eye_closed_form.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include <Eigen/SVD>

#include <opencv2/calib3d.hpp>

namespace graspkit::calib {
namespace {

void Split(const std::vector<Rigid>& transforms, std::vector<cv::Mat>& rotations, std::vector<cv::Mat>& translations) {
  for (const Rigid& t : transforms) {
    rotations.push_back(cv::Mat(ToCv(t.rotation())).clone());
    const Eigen::Vector3d v = t.translation();
    translations.push_back((cv::Mat_<double>(3, 1) << v.x(), v.y(), v.z()));
  }
}

std::optional<Rigid> Join(const cv::Mat& r, const cv::Mat& t) {
  if (r.empty() || t.empty() || !cv::checkRange(r) || !cv::checkRange(t)) return std::nullopt;
  const Eigen::Matrix3d rotation = FromCv(r);
  // Some methods return matrices that are far from orthonormal when they fail.
  if ((rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-3 || rotation.determinant() < 0)
    return std::nullopt;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return MakeRigid(svd.matrixU() * svd.matrixV().transpose(),
                   Eigen::Vector3d(t.at<double>(0), t.at<double>(1), t.at<double>(2)));
}

// A rotation-and-translation distance for picking the medoid: metres + radians x 0.1 m.
double Distance(const Rigid& a, const Rigid& b) {
  return (a.translation() - b.translation()).norm() + 0.1 * RotationErrorDeg(a, b) * M_PI / 180.0;
}

}  // namespace

const char* ClosedFormName(ClosedForm method) {
  switch (method) {
    case ClosedForm::kTsai: return "TSAI";
    case ClosedForm::kPark: return "PARK";
    case ClosedForm::kHoraud: return "HORAUD";
    case ClosedForm::kAndreff: return "ANDREFF";
    case ClosedForm::kDaniilidis: return "DANIILIDIS";
    case ClosedForm::kShah: return "SHAH";
    case ClosedForm::kLi: return "LI";
  }
  return "?";
}

Rigid RobustTargetPose(const Rigid& x, const std::vector<Rigid>& chain_robot,
                       const std::vector<Rigid>& camera_from_target) {
  std::vector<Rigid> estimates;
  for (size_t i = 0; i < chain_robot.size(); ++i)
    estimates.push_back(chain_robot[i].inverse() * x * camera_from_target[i]);
  size_t medoid = 0;
  double best = 1e300;
  for (size_t i = 0; i < estimates.size(); ++i) {
    double sum = 0;
    for (const Rigid& other : estimates) sum += Distance(estimates[i], other);
    if (sum < best) {
      best = sum;
      medoid = i;
    }
  }
  std::vector<size_t> order(estimates.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return Distance(estimates[a], estimates[medoid]) < Distance(estimates[b], estimates[medoid]);
  });
  std::vector<Rigid> closest;
  for (size_t k = 0; k < std::max<size_t>(1, (order.size() + 1) / 2); ++k) closest.push_back(estimates[order[k]]);
  return MeanRigid(closest);
}

ClosedFormResult SolveClosedForm(ClosedForm method, const std::vector<Rigid>& chain_robot,
                                 const std::vector<Rigid>& camera_from_target) {
  ClosedFormResult result{method};
  std::vector<cv::Mat> r_robot, t_robot, r_camera, t_camera;
  Split(camera_from_target, r_camera, t_camera);
  cv::Mat r, t;
  try {
    if (method == ClosedForm::kShah || method == ClosedForm::kLi) {
      Split(chain_robot, r_robot, t_robot);
      cv::Mat r_world, t_world;
      cv::calibrateRobotWorldHandEye(r_camera, t_camera, r_robot, t_robot, r_world, t_world, r, t,
                                     method == ClosedForm::kShah ? cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH
                                                                 : cv::CALIB_ROBOT_WORLD_HAND_EYE_LI);
      const std::optional<Rigid> x_inverse = Join(r, t), b_inverse = Join(r_world, t_world);
      if (!x_inverse || !b_inverse) return result;
      result.x = x_inverse->inverse();
      result.b = b_inverse->inverse();
    } else {
      std::vector<Rigid> inverted;
      for (const Rigid& p : chain_robot) inverted.push_back(p.inverse());
      Split(inverted, r_robot, t_robot);
      const cv::HandEyeCalibrationMethod methods[] = {cv::CALIB_HAND_EYE_TSAI, cv::CALIB_HAND_EYE_PARK,
                                                      cv::CALIB_HAND_EYE_HORAUD, cv::CALIB_HAND_EYE_ANDREFF,
                                                      cv::CALIB_HAND_EYE_DANIILIDIS};
      cv::calibrateHandEye(r_robot, t_robot, r_camera, t_camera, r, t, methods[static_cast<int>(method)]);
      const std::optional<Rigid> x = Join(r, t);
      if (!x) return result;
      result.x = *x;
      result.b = RobustTargetPose(result.x, chain_robot, camera_from_target);
    }
  } catch (const cv::Exception&) {
    return result;
  }
  result.valid = true;
  return result;
}

}  // namespace graspkit::calib
