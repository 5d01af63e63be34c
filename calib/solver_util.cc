// SPDX-License-Identifier: MIT
#include "calib/solver_util.h"

#include <cmath>

namespace graspkit::calib {

ceres::Solver::Summary Solve(ceres::Problem& problem, ceres::LinearSolverType linear_solver, int max_iterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = linear_solver;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return summary;
}

double ResidualVariance(double cost, int residuals, int free_parameters) {
  const int dof = residuals - free_parameters;
  return dof > 0 ? 2.0 * cost / dof : 0.0;
}

namespace {

ceres::Covariance::Options CovarianceOptions() {
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  options.null_space_rank = 0;
  options.min_reciprocal_condition_number = 1e-14;
  options.apply_loss_function = true;
  return options;
}

}  // namespace

Eigen::MatrixXd TangentCovariance(ceres::Problem& problem, const std::vector<const double*>& blocks, double variance) {
  ceres::Covariance covariance(CovarianceOptions());
  std::vector<std::pair<const double*, const double*>> pairs;
  for (size_t i = 0; i < blocks.size(); ++i)
    for (size_t j = i; j < blocks.size(); ++j) pairs.emplace_back(blocks[i], blocks[j]);
  if (!covariance.Compute(pairs, &problem)) return {};
  Eigen::MatrixXd out(0, 0);
  std::vector<int> sizes, offsets;
  int total = 0;
  for (const double* block : blocks) {
    offsets.push_back(total);
    sizes.push_back(problem.ParameterBlockTangentSize(block));
    total += sizes.back();
  }
  out.resize(total, total);
  for (size_t i = 0; i < blocks.size(); ++i)
    for (size_t j = i; j < blocks.size(); ++j) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(sizes[i], sizes[j]);
      covariance.GetCovarianceBlockInTangentSpace(blocks[i], blocks[j], m.data());
      out.block(offsets[i], offsets[j], sizes[i], sizes[j]) = m;
      out.block(offsets[j], offsets[i], sizes[j], sizes[i]) = m.transpose();
    }
  return out * variance;
}

std::vector<double> StandardDeviations(ceres::Problem& problem, const double* block, int size, double variance) {
  ceres::Covariance covariance(CovarianceOptions());
  const std::vector<std::pair<const double*, const double*>> pairs = {{block, block}};
  if (!covariance.Compute(pairs, &problem)) return {};
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(size, size);
  covariance.GetCovarianceBlock(block, block, m.data());
  std::vector<double> out(size);
  for (int k = 0; k < size; ++k) out[k] = std::sqrt(std::max(0.0, m(k, k) * variance));
  return out;
}

}  // namespace graspkit::calib
