// SPDX-License-Identifier: MIT
#include "calib/transform.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>

#include "core/error.h"

namespace graspkit::calib {

Rigid MakeRigid(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation_m) {
  Rigid out = Rigid::Identity();
  out.linear() = rotation;
  out.translation() = translation_m;
  return out;
}

Rigid MakeRigid(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation_m) {
  return MakeRigid(rotation.normalized().toRotationMatrix(), translation_m);
}

cv::Matx33d ToCv(const Eigen::Matrix3d& m) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
  return out;
}

Eigen::Matrix3d FromCv(const cv::Mat& m) {
  cv::Mat rotation;
  if (m.total() == 3) {
    cv::Rodrigues(m, rotation);
  } else {
    m.convertTo(rotation, CV_64F);
  }
  GRASPKIT_CHECK(rotation.rows == 3 && rotation.cols == 3, "expected a 3x3 matrix or a 3-vector");
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = rotation.at<double>(r, c);
  return out;
}

Rigid FromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  return MakeRigid(FromCv(cv::Mat(rvec)), Eigen::Vector3d(tvec[0], tvec[1], tvec[2]));
}

void ToRvecTvec(const Rigid& transform, cv::Vec3d& rvec, cv::Vec3d& tvec) {
  cv::Rodrigues(cv::Mat(ToCv(transform.rotation())), rvec);
  const Eigen::Vector3d t = transform.translation();
  tvec = cv::Vec3d(t.x(), t.y(), t.z());
}

double RotationAngleDeg(const Eigen::Matrix3d& rotation) {
  // acos of the trace loses precision near 0; the quaternion form does not.
  const Eigen::Quaterniond q(rotation);
  const double angle = 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
  return angle * 180.0 / M_PI;
}

double RotationErrorDeg(const Rigid& a, const Rigid& b) {
  return RotationAngleDeg(a.rotation().transpose() * b.rotation());
}

double TranslationErrorMm(const Rigid& a, const Rigid& b) {
  return (a.translation() - b.translation()).norm() * 1000.0;
}

Eigen::Vector3d RollPitchYaw(const Eigen::Matrix3d& r) {
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  return {roll, pitch, yaw};
}

Eigen::Quaterniond CanonicalQuaternion(const Eigen::Matrix3d& rotation) {
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  return q;
}

Rigid MeanRigid(const std::vector<Rigid>& transforms) {
  GRASPKIT_CHECK(!transforms.empty(), "mean of no transforms");
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const Rigid& x : transforms) {
    sum += x.rotation();
    t += x.translation();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return MakeRigid(svd.matrixU() * d * svd.matrixV().transpose(), t / static_cast<double>(transforms.size()));
}

Eigen::Matrix3d AxisAngle(const Eigen::Vector3d& axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

}  // namespace graspkit::calib
