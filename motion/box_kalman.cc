// SPDX-License-Identifier: MIT
#include "motion/box_kalman.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace graspkit::motion {
namespace {

// x <- F x and P <- F P F^T for F = [[I, 0, V], [0, I, 0], [0, 0, I]]-like constant
// velocity: the first `v` entries gain the last `v` (their rates), done by blocks rather
// than as two dense N x N products (a third of graspkit track's time on ByteTrack).
template <int N>
void PredictConstantVelocity(Eigen::Matrix<double, N, 1>& x, Eigen::Matrix<double, N, N>& p, int v) {
  const int r = N - v;  // first rate
  for (int i = 0; i < v; ++i) x(i) += x(r + i);
  for (int i = 0; i < v; ++i) p.row(i) += p.row(r + i);  // F P
  for (int i = 0; i < v; ++i) p.col(i) += p.col(r + i);  // (F P) F^T
}

// The Kalman update with a measurement of the first 4 state entries and noise `r`.
template <int N>
void Correct(Eigen::Matrix<double, N, 1>& x, Eigen::Matrix<double, N, N>& p, const Eigen::Vector4d& z,
             const Eigen::Matrix4d& r) {
  const Eigen::Matrix4d s = p.template topLeftCorner<4, 4>() + r;
  const Eigen::Matrix<double, N, 4> pht = p.template leftCols<4>();
  const Eigen::Matrix<double, N, 4> gain = s.llt().solve(pht.transpose()).transpose();
  x += gain * (z - x.template head<4>());
  p -= gain * pht.transpose();
}

}  // namespace

// ---- SORT ----------------------------------------------------------------------------

namespace {
Eigen::Vector4d SortMeasurement(const Box& b) {
  const double w = b.Width(), h = b.Height();
  return {b.x0 + w / 2, b.y0 + h / 2, w * h, w / h};
}
}  // namespace

SortFilter::SortFilter(const Box& box) {
  x_.setZero();
  x_.head<4>() = SortMeasurement(box);
  p_.setIdentity();
  p_.bottomRightCorner<3, 3>() *= 1000;  // unobserved velocities: large uncertainty
  p_ *= 10;
}

void SortFilter::Predict() {
  Eigen::Matrix<double, 7, 1> q;
  q << 1, 1, 1, 1, 0.01, 0.01, 0.0001;
  if (x_(6) + x_(2) <= 0) x_(6) = 0;
  PredictConstantVelocity<7>(x_, p_, 3);
  p_.diagonal() += q;
}

void SortFilter::Update(const Box& box) {
  const Eigen::Matrix4d r = Eigen::Vector4d(1, 1, 10, 10).asDiagonal();
  Correct<7>(x_, p_, SortMeasurement(box), r);
}

Box SortFilter::State() const {
  const double w = std::sqrt(x_(2) * x_(3)), h = x_(2) / w;
  return {x_(0) - w / 2, x_(1) - h / 2, x_(0) + w / 2, x_(1) + h / 2};
}

// ---- ByteTrack -----------------------------------------------------------------------

namespace {
constexpr double kPosition = 1.0 / 20, kVelocity = 1.0 / 160;
Eigen::Vector4d ByteMeasurement(const Box& b) {
  const double w = b.Width(), h = b.Height();
  return {b.x0 + w / 2, b.y0 + h / 2, w / h, h};
}
}  // namespace

ByteFilter::ByteFilter(const Box& box) {
  x_.setZero();
  x_.head<4>() = ByteMeasurement(box);
  const double h = x_(3);
  Eigen::Matrix<double, 8, 1> sd;
  sd << 2 * kPosition * h, 2 * kPosition * h, 1e-2, 2 * kPosition * h, 10 * kVelocity * h, 10 * kVelocity * h, 1e-5,
      10 * kVelocity * h;
  p_ = sd.array().square().matrix().asDiagonal();
}

void ByteFilter::Predict(bool lost) {
  if (lost) x_(7) = 0;
  const double h = x_(3);
  Eigen::Matrix<double, 8, 1> sd;
  sd << kPosition * h, kPosition * h, 1e-2, kPosition * h, kVelocity * h, kVelocity * h, 1e-5, kVelocity * h;
  PredictConstantVelocity<8>(x_, p_, 4);
  p_.diagonal() += sd.array().square().matrix();
}

void ByteFilter::Update(const Box& box) {
  const double h = x_(3);
  const Eigen::Vector4d sd(kPosition * h, kPosition * h, 1e-1, kPosition * h);
  const Eigen::Matrix4d r = sd.array().square().matrix().asDiagonal();
  Correct<8>(x_, p_, ByteMeasurement(box), r);
}

Box ByteFilter::State() const {
  const double h = x_(3), w = x_(2) * h;
  return {x_(0) - w / 2, x_(1) - h / 2, x_(0) + w / 2, x_(1) + h / 2};
}

}  // namespace graspkit::motion
