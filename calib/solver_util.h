// SPDX-License-Identifier: MIT
// calib-private: how calib runs Ceres and reads uncertainties from it.
#pragma once

#include <memory>
#include <vector>

#include <ceres/ceres.h>
#include <Eigen/Core>

namespace graspkit::calib {

// Levenberg-Marquardt to tight tolerances, single-threaded (callers parallelise outside).
// `ordering` (optional) names the blocks a Schur solver eliminates first (group 0).
ceres::Solver::Summary Solve(ceres::Problem& problem, ceres::LinearSolverType linear_solver,
                             int max_iterations = 200,
                             std::shared_ptr<ceres::ParameterBlockOrdering> ordering = nullptr);

// Estimated variance of one residual component, 2 cost / (residuals - free parameters),
// which scales Ceres' unit-variance covariance to the data's real noise.
double ResidualVariance(double cost, int residuals, int free_parameters);

// Covariance of the given blocks in their tangent spaces (size = sum of tangent sizes),
// scaled by `variance`; empty when Ceres finds the problem rank deficient.
Eigen::MatrixXd TangentCovariance(ceres::Problem& problem, const std::vector<const double*>& blocks, double variance);

// Standard deviations of one block's ambient coordinates (0 for held-fixed entries);
// empty when the covariance cannot be computed.
std::vector<double> StandardDeviations(ceres::Problem& problem, const double* block, int size, double variance);

}  // namespace graspkit::calib
