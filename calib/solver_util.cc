// SPDX-License-Identifier: MIT
#include "calib/solver_util.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace graspkit::calib {

ceres::Solver::Summary Solve(ceres::Problem& problem, ceres::LinearSolverType linear_solver, int max_iterations,
                             std::shared_ptr<ceres::ParameterBlockOrdering> ordering) {
  ceres::Solver::Options options;
  options.linear_solver_ordering = std::move(ordering);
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
  // (J^T J)^-1 over every free block, from Ceres' tangent-space Jacobian: far cheaper than
  // ceres::Covariance's dense SVD for problems with per-view blocks.
  std::vector<double*> all;
  problem.GetParameterBlocks(&all);
  std::vector<double*> free;
  std::vector<int> offsets;
  int size = 0;
  for (double* block : all) {
    if (problem.IsParameterBlockConstant(block)) continue;
    free.push_back(block);
    offsets.push_back(size);
    size += problem.ParameterBlockTangentSize(block);
  }
  ceres::Problem::EvaluateOptions options;
  options.parameter_blocks = free;
  options.apply_loss_function = true;
  double cost = 0;
  ceres::CRSMatrix jacobian;
  if (!problem.Evaluate(options, &cost, nullptr, nullptr, &jacobian)) return {};
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(size, size);
  for (int r = 0; r < jacobian.num_rows; ++r) {
    for (int a = jacobian.rows[r]; a < jacobian.rows[r + 1]; ++a)
      for (int b = jacobian.rows[r]; b < jacobian.rows[r + 1]; ++b)
        normal(jacobian.cols[a], jacobian.cols[b]) += jacobian.values[a] * jacobian.values[b];
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(normal);
  const Eigen::VectorXd& values = eigen.eigenvalues();
  if (values.size() == 0 || !(values(0) > 1e-14 * values(values.size() - 1))) return {};
  const Eigen::MatrixXd inverse = eigen.eigenvectors() * values.cwiseInverse().asDiagonal() * eigen.eigenvectors().transpose();
  std::vector<int> indices;
  for (const double* block : blocks) {
    const auto it = std::find(free.begin(), free.end(), block);
    if (it == free.end()) return {};
    const int offset = offsets[it - free.begin()];
    for (int k = 0; k < problem.ParameterBlockTangentSize(block); ++k) indices.push_back(offset + k);
  }
  Eigen::MatrixXd out(indices.size(), indices.size());
  for (size_t i = 0; i < indices.size(); ++i)
    for (size_t j = 0; j < indices.size(); ++j) out(i, j) = inverse(indices[i], indices[j]);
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
