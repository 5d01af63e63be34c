// SPDX-License-Identifier: MIT
// Minimum-cost one-to-one assignment on a rectangular cost matrix (the linear sum
// assignment problem): the shortest-augmenting-path method of Jonker and Volgenant as
// Crouse describes it, which is what scipy.optimize.linear_sum_assignment runs. The
// search order follows scipy's, so on ties it picks the same pairs: the tracking metrics
// (motion/mot_metrics.h) reproduce TrackEval, which calls scipy, pair for pair.
#pragma once

#include <utility>
#include <vector>

namespace graspkit::motion {

struct Assignment {
  // One pair per row when rows <= cols, else one per column; sorted by row.
  std::vector<int> rows, cols;
};

// `cost` is row-major, rows x cols, finite (a broken precondition throws). Every row (or
// every column, whichever are fewer) is assigned; the caller drops pairs it does not want.
Assignment SolveAssignment(const std::vector<double>& cost, int rows, int cols);

// The same on -score: the assignment with the largest total score.
Assignment SolveMaxAssignment(const std::vector<double>& score, int rows, int cols);

// The connected parts of the bipartite graph with an edge (i, j) where linked[i * cols + j]
// is nonzero; rows and columns without an edge belong to no part. A tracker solves each
// part on its own: 20 objects a frame are 20 assignments of one pair, not one of 20 x 20.
struct AssignmentPart {
  std::vector<int> rows, cols;  // ascending
};
std::vector<AssignmentPart> ConnectedParts(const std::vector<char>& linked, int rows, int cols);
// The same from the edges (row, column) themselves, for graphs too large to hold dense.
std::vector<AssignmentPart> ConnectedParts(const std::vector<std::pair<int, int>>& edges, int rows, int cols);

// The sub-matrix of `matrix` (rows x cols, row-major) on a part's rows and columns.
std::vector<double> PartMatrix(const std::vector<double>& matrix, int cols, const AssignmentPart& part);

}  // namespace graspkit::motion
