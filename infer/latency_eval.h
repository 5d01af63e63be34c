// SPDX-License-Identifier: MIT
// Latency figures from a per-image timing log: CSV with the columns image, stage,
// milliseconds and optionally class (one row per image and stage; an image may have
// several rows for a stage, which are summed). Per stage, and per class and stage:
// count, min, max, mean, median and p95 (percentiles by linear interpolation between
// order statistics, numpy's default). A stage "total" (the sum over an image's stages)
// is added when the log has more than one stage.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"

namespace graspkit::infer {

struct LatencyStats {
  std::string stage;
  std::string class_name;  // empty: all classes
  int count = 0;
  double min_ms = 0, max_ms = 0, mean_ms = 0, median_ms = 0, p95_ms = 0;
};

struct LatencyEvaluation {
  std::vector<LatencyStats> rows;  // stages in first-seen order, then per class
};

// One row of a timing log: an image's time in one stage.
struct TimingRow {
  std::string image, stage;
  double milliseconds = 0;
  std::string class_name;  // empty: none
};

// The figures of a log's rows (stages in first-seen order; an image's class is that of
// its first row).
LatencyEvaluation SummariseLatency(const std::vector<TimingRow>& rows);

// Fails naming file and line on a missing column, a non-number or a negative time.
Result<LatencyEvaluation> EvaluateLatency(const std::filesystem::path& log);

// Percentile p in [0, 100] of sorted values, numpy's linear method.
double Percentile(const std::vector<double>& sorted, double p);

}  // namespace graspkit::infer
