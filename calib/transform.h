// SPDX-License-Identifier: MIT
// Rigid transforms as calib uses them. A transform `a_from_b` maps a point written in
// frame b into frame a (p_in_a = a_from_b * p_in_b); OpenCV calls the same thing "b2a".
// Translations are in metres, rotations in radians unless a name says _deg.
#pragma once

#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace graspkit::calib {

using Rigid = Eigen::Isometry3d;

// A rigid transform from a rotation and a translation.
Rigid MakeRigid(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation_m);
Rigid MakeRigid(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation_m);

// OpenCV's Rodrigues rotation vector and translation (solvePnP's rvec, tvec) and back.
Rigid FromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec);
void ToRvecTvec(const Rigid& transform, cv::Vec3d& rvec, cv::Vec3d& tvec);
cv::Matx33d ToCv(const Eigen::Matrix3d& m);
Eigen::Matrix3d FromCv(const cv::Mat& m);  // 3x3 rotation, or a 3x1 Rodrigues vector

// Geodesic angle of a rotation, angle(R) in [0, 180] degrees.
double RotationAngleDeg(const Eigen::Matrix3d& rotation);
// Geodesic distance angle(a^T b) in degrees and translation distance in millimetres.
double RotationErrorDeg(const Rigid& a, const Rigid& b);
double TranslationErrorMm(const Rigid& a, const Rigid& b);

// Roll, pitch, yaw in radians with R = Rz(yaw) * Ry(pitch) * Rx(roll) (ROS, URDF rpy).
Eigen::Vector3d RollPitchYaw(const Eigen::Matrix3d& rotation);

// Unit quaternion with w >= 0 (a rotation has two; graspkit always writes this one).
Eigen::Quaterniond CanonicalQuaternion(const Eigen::Matrix3d& rotation);

// Least-squares mean of rigid transforms: chordal mean of the rotations (SVD projection of
// the summed matrices), arithmetic mean of the translations. Empty input is a caller bug.
Rigid MeanRigid(const std::vector<Rigid>& transforms);

// Rotation by `angle_rad` about `axis` (normalised here).
Eigen::Matrix3d AxisAngle(const Eigen::Vector3d& axis, double angle_rad);

}  // namespace graspkit::calib
