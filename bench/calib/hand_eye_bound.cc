// SPDX-License-Identifier: MIT
#include "bench/calib/hand_eye_bound.h"

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "calib/hand_eye.h"

namespace graspkit::bench {
namespace {

using calib::Rigid;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// The pose with rotation Exp(d[0..2]) applied on the left and d[3..5] added to its
// translation: the way simulate.cc perturbs poses.
Rigid Nudge(const Rigid& pose, const double* d) {
  const Eigen::Vector3d w(d[0], d[1], d[2]);
  const Eigen::Matrix3d r = w.norm() > 0 ? calib::AxisAngle(w, w.norm()) : Eigen::Matrix3d::Identity();
  return calib::MakeRigid(r * pose.rotation(), pose.translation() + Eigen::Vector3d(d[3], d[4], d[5]));
}

// d with Nudge(b, d) = a.
Vector6 Difference(const Rigid& a, const Rigid& b) {
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(a.rotation() * b.rotation().transpose()));
  Vector6 d;
  d.head<3>() = aa.angle() * aa.axis();
  d.tail<3>() = a.translation() - b.translation();
  return d;
}

// Covariance of the PnP pose from the corners, in Nudge's parameters: the inverse Fisher
// information of the projected board points under isotropic pixel noise.
Matrix6 PnpCovariance(const calib::Camera& camera, const std::vector<Eigen::Vector3d>& board, const Rigid& pose,
                      double pixel_sigma) {
  const double h = 1e-7;
  Eigen::MatrixXd j(2 * board.size(), 6);
  for (int k = 0; k < 6; ++k) {
    double plus[6] = {}, minus[6] = {};
    plus[k] = h, minus[k] = -h;
    std::vector<Eigen::Vector3d> a, b;
    for (const Eigen::Vector3d& q : board) a.push_back(Nudge(pose, plus) * q), b.push_back(Nudge(pose, minus) * q);
    const std::vector<Eigen::Vector2d> pa = camera.Project(a), pb = camera.Project(b);
    for (size_t i = 0; i < board.size(); ++i) j.block<2, 1>(2 * i, k) = (pa[i] - pb[i]) / (2 * h);
  }
  const Matrix6 information = j.transpose() * j / (pixel_sigma * pixel_sigma);
  return information.inverse();
}

}  // namespace

Matrix6 HandEyeBound(const calib::Simulation& sim, double rot_sigma_deg, double trans_sigma_mm, double pixel_sigma_px) {
  const double sr = rot_sigma_deg * M_PI / 180, st = trans_sigma_mm * 1e-3;
  const int n = static_cast<int>(sim.true_base_from_gripper.size());
  const calib::Setup setup = sim.problem.setup;
  Vector6 pose_sigma;
  pose_sigma << sr, sr, sr, st, st, st;
  const Matrix6 pose_covariance = pose_sigma.cwiseAbs2().asDiagonal();

  // Whitening of each camera residual: the camera pose noise plus the PnP covariance.
  std::vector<Matrix6> whiten(n);
  for (int i = 0; i < n; ++i) {
    const Matrix6 c = pose_covariance + PnpCovariance(sim.problem.camera, sim.problem.board,
                                                      sim.true_camera_from_target[i], pixel_sigma_px);
    whiten[i] = Eigen::LLT<Matrix6>(c).matrixL().solve(Matrix6::Identity());
  }

  // Parameters: X (6), B (6), robot pose i (6 each). Residuals: robot pose i, camera pose i.
  const int params = 12 + 6 * n;
  auto residuals = [&](const Eigen::VectorXd& theta) {
    Eigen::VectorXd r(12 * n);
    const Rigid x = Nudge(sim.true_x, theta.data()), b = Nudge(sim.true_b, theta.data() + 6);
    for (int i = 0; i < n; ++i) {
      const Rigid robot = Nudge(sim.true_base_from_gripper[i], theta.data() + 12 + 6 * i);
      r.segment<6>(12 * i) = Difference(sim.true_base_from_gripper[i], robot).cwiseQuotient(pose_sigma);
      const Rigid camera = x.inverse() * calib::ChainRobot(setup, robot) * b;
      r.segment<6>(12 * i + 6) = whiten[i] * Difference(sim.true_camera_from_target[i], camera);
    }
    return r;
  };
  const double h = 1e-7;
  Eigen::MatrixXd j(12 * n, params);
  for (int k = 0; k < params; ++k) {
    Eigen::VectorXd plus = Eigen::VectorXd::Zero(params), minus = plus;
    plus[k] = h, minus[k] = -h;
    j.col(k) = (residuals(plus) - residuals(minus)) / (2 * h);
  }
  const Eigen::MatrixXd information = j.transpose() * j;
  const Eigen::MatrixXd bound = information.ldlt().solve(Eigen::MatrixXd::Identity(params, params));
  return bound.topLeftCorner<6, 6>();
}

BoundError DrawBoundError(const Matrix6& covariance, RandomStream& random) {
  const Matrix6 l = Eigen::LLT<Matrix6>(covariance).matrixL();
  Vector6 z;
  for (int k = 0; k < 6; ++k) z[k] = random.Normal();
  const Vector6 e = l * z;
  return {e.head<3>().norm() * 180 / M_PI, e.tail<3>().norm() * 1e3};
}

}  // namespace graspkit::bench
