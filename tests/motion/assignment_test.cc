// SPDX-License-Identifier: MIT
#include "motion/assignment.h"

#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

namespace graspkit::motion {
namespace {

double Total(const std::vector<double>& cost, int cols, const Assignment& a) {
  double total = 0;
  for (size_t k = 0; k < a.rows.size(); ++k) total += cost[a.rows[k] * cols + a.cols[k]];
  return total;
}

// Every assignment of min(rows, cols) pairs, by trying every permutation of the columns.
double BruteForceBest(const std::vector<double>& cost, int rows, int cols) {
  const bool wide = rows <= cols;
  const int small = wide ? rows : cols, large = wide ? cols : rows;
  std::vector<int> order(large);
  std::iota(order.begin(), order.end(), 0);
  double best = 1e300;
  do {
    double total = 0;
    for (int i = 0; i < small; ++i) total += wide ? cost[i * cols + order[i]] : cost[order[i] * cols + i];
    best = std::min(best, total);
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(Assignment, MatchesBruteForceOnRandomRectangles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(0, 10);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + trial % 5, cols = 1 + (trial / 5) % 6;
    std::vector<double> cost(rows * cols);
    for (double& c : cost) c = trial % 3 == 0 ? std::floor(value(rng)) : value(rng);  // integer costs: ties
    const Assignment a = SolveAssignment(cost, rows, cols);
    ASSERT_EQ(a.rows.size(), static_cast<size_t>(std::min(rows, cols)));
    EXPECT_TRUE(std::is_sorted(a.rows.begin(), a.rows.end()));
    std::vector<int> used = a.cols;
    std::sort(used.begin(), used.end());
    EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end()) << "a column used twice";
    EXPECT_NEAR(Total(cost, cols, a), BruteForceBest(cost, rows, cols), 1e-9) << rows << "x" << cols;
  }
}

TEST(Assignment, PicksScipysPairOnTies) {
  // scipy.optimize.linear_sum_assignment(np.zeros((2, 3))) -> rows [0 1], cols [0 1];
  // on a matrix of equal costs the search order decides, and graspkit follows scipy's.
  const Assignment a = SolveAssignment(std::vector<double>(6, 0.0), 2, 3);
  EXPECT_EQ(a.cols, (std::vector<int>{0, 1}));
  const Assignment tall = SolveAssignment(std::vector<double>(6, 0.0), 3, 2);
  EXPECT_EQ(tall.rows, (std::vector<int>{0, 1}));
  EXPECT_EQ(tall.cols, (std::vector<int>{0, 1}));
}

TEST(Assignment, MaximisesScore) {
  const std::vector<double> score = {0.9, 0.8, 0.85, 0.1};
  const Assignment a = SolveMaxAssignment(score, 2, 2);  // 0.8 + 0.85 beats 0.9 + 0.1
  EXPECT_EQ(a.cols, (std::vector<int>{1, 0}));
}

TEST(Assignment, EmptyAndNonFinite) {
  EXPECT_TRUE(SolveAssignment({}, 0, 4).rows.empty());
  EXPECT_THROW(SolveAssignment({1, NAN}, 1, 2), std::logic_error);
}

}  // namespace
}  // namespace graspkit::motion
