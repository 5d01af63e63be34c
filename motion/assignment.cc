// SPDX-License-Identifier: MIT
#include "motion/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace graspkit::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Works on rows <= cols. Finds the shortest augmenting path from row `row` in the reduced
// costs; returns the free column it ends at and the path length in `min_value`.
struct Solver {
  int rows, cols;
  const std::vector<double>& cost;
  std::vector<double> u, v, shortest;
  std::vector<int> path, col_of_row, row_of_col, remaining;
  std::vector<char> row_seen, col_seen;

  Solver(const std::vector<double>& c, int r, int n)
      : rows(r), cols(n), cost(c), u(r, 0), v(n, 0), shortest(n), path(n, -1), col_of_row(r, -1),
        row_of_col(n, -1), remaining(n), row_seen(r), col_seen(n) {}

  int AugmentingPath(int row, double& min_value) {
    min_value = 0;
    int left = cols;
    for (int it = 0; it < cols; ++it) remaining[it] = cols - it - 1;  // scipy's search order
    std::fill(row_seen.begin(), row_seen.end(), 0);
    std::fill(col_seen.begin(), col_seen.end(), 0);
    std::fill(shortest.begin(), shortest.end(), kInf);
    int i = row, sink = -1;
    while (sink == -1) {
      int index = -1;
      double lowest = kInf;
      row_seen[i] = 1;
      const double* cost_row = cost.data() + static_cast<size_t>(i) * cols;
      for (int it = 0; it < left; ++it) {
        const int j = remaining[it];
        const double r = min_value + cost_row[j] - u[i] - v[j];
        if (r < shortest[j]) {
          path[j] = i;
          shortest[j] = r;
        }
        if (shortest[j] < lowest || (shortest[j] == lowest && row_of_col[j] == -1)) {
          lowest = shortest[j];
          index = it;
        }
      }
      min_value = lowest;
      if (index < 0 || min_value == kInf) throw std::logic_error("SolveAssignment: infeasible cost matrix");
      const int j = remaining[index];
      if (row_of_col[j] == -1) sink = j;
      else i = row_of_col[j];
      col_seen[j] = 1;
      remaining[index] = remaining[--left];
    }
    return sink;
  }

  void Run() {
    for (int row = 0; row < rows; ++row) {
      double min_value = 0;
      const int sink = AugmentingPath(row, min_value);
      u[row] += min_value;
      for (int i = 0; i < rows; ++i)
        if (row_seen[i] && i != row) u[i] += min_value - shortest[col_of_row[i]];
      for (int j = 0; j < cols; ++j)
        if (col_seen[j]) v[j] -= min_value - shortest[j];
      for (int j = sink;;) {
        const int i = path[j];
        row_of_col[j] = i;
        std::swap(col_of_row[i], j);
        if (i == row) break;
      }
    }
  }
};

}  // namespace

Assignment SolveAssignment(const std::vector<double>& cost, int rows, int cols) {
  if (rows < 0 || cols < 0 || cost.size() != static_cast<size_t>(rows) * cols)
    throw std::logic_error("SolveAssignment: cost size does not match rows x cols");
  for (double c : cost)
    if (!std::isfinite(c)) throw std::logic_error("SolveAssignment: cost matrix holds a non-finite value");
  Assignment result;
  if (rows == 0 || cols == 0) return result;
  if (cols < rows) {  // solve the transpose, as scipy does, then list pairs by row
    std::vector<double> transposed(cost.size());
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) transposed[static_cast<size_t>(j) * rows + i] = cost[static_cast<size_t>(i) * cols + j];
    Solver solver(transposed, cols, rows);
    solver.Run();
    std::vector<int> order(cols);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return solver.col_of_row[a] < solver.col_of_row[b]; });
    for (int col : order) {
      result.rows.push_back(solver.col_of_row[col]);
      result.cols.push_back(col);
    }
    return result;
  }
  Solver solver(cost, rows, cols);
  solver.Run();
  for (int i = 0; i < rows; ++i) {
    result.rows.push_back(i);
    result.cols.push_back(solver.col_of_row[i]);
  }
  return result;
}

Assignment SolveMaxAssignment(const std::vector<double>& score, int rows, int cols) {
  std::vector<double> cost(score.size());
  for (size_t k = 0; k < score.size(); ++k) cost[k] = -score[k];
  return SolveAssignment(cost, rows, cols);
}

std::vector<AssignmentPart> ConnectedParts(const std::vector<std::pair<int, int>>& edges, int rows, int cols) {
  std::vector<int> parent(rows + cols);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> used(rows + cols, 0);
  for (const auto& [i, j] : edges) {
    parent[find(i)] = find(rows + j);
    used[i] = used[rows + j] = 1;
  }
  std::vector<AssignmentPart> parts;
  std::vector<int> part_of(rows + cols, -1);
  for (int k = 0; k < rows + cols; ++k) {
    if (!used[k]) continue;
    int& index = part_of[find(k)];
    if (index < 0) {
      index = static_cast<int>(parts.size());
      parts.emplace_back();
    }
    if (k < rows) parts[index].rows.push_back(k);
    else parts[index].cols.push_back(k - rows);
  }
  return parts;
}

std::vector<AssignmentPart> ConnectedParts(const std::vector<char>& linked, int rows, int cols) {
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      if (linked[static_cast<size_t>(i) * cols + j]) edges.emplace_back(i, j);
  return ConnectedParts(edges, rows, cols);
}

std::vector<double> PartMatrix(const std::vector<double>& matrix, int cols, const AssignmentPart& part) {
  std::vector<double> sub;
  sub.reserve(part.rows.size() * part.cols.size());
  for (int i : part.rows)
    for (int j : part.cols) sub.push_back(matrix[static_cast<size_t>(i) * cols + j]);
  return sub;
}

}  // namespace graspkit::motion
