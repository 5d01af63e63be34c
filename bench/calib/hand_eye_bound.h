// SPDX-License-Identifier: MIT
// The Cramer-Rao lower bound of the hand-eye transform under calib::Simulate's noise
// model: no unbiased estimator's error covariance can be smaller. The benchmark uses it to
// tell how far any method could still improve on the closed forms in a cell.
//
// Model (simulate.cc): each reported robot pose and each camera pose is the true one with
// a rotation Exp(w) applied on the left (w ~ N(0, rot_sigma) per axis) and a translation
// added (N(0, trans_sigma) per axis); the corners are projected from the noisy camera pose
// with pixel noise. Unknowns: X, B and every true robot pose (the true camera poses follow
// from them). The corners' information about each camera pose is the PnP Fisher
// information, so the camera pose is observed with the pose noise plus the PnP covariance.
#pragma once

#include <Eigen/Core>

#include "calib/simulate.h"
#include "core/random.h"

namespace graspkit::bench {

// Covariance of X's error [rotation vector rad (left, parent axes); translation m] at the
// bound, for the true poses of `sim`. Outlier poses are not modelled (use outlier-free data).
Eigen::Matrix<double, 6, 6> HandEyeBound(const calib::Simulation& sim, double rot_sigma_deg, double trans_sigma_mm,
                                         double pixel_sigma_px);

// The errors an efficient estimator would make: draws from N(0, covariance) as a geodesic
// rotation error in degrees and a translation error in mm.
struct BoundError {
  double rot_deg, trans_mm;
};
BoundError DrawBoundError(const Eigen::Matrix<double, 6, 6>& covariance, RandomStream& random);

}  // namespace graspkit::bench
