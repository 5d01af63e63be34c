// SPDX-License-Identifier: MIT
// Deterministic dataset splits: which sample goes to which split, with exact counts,
// optional class stratification and groups (frames of one video) kept on one side.
// Writing the split files in each format's layout is annotate/split.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::annotate {

struct SplitOptions {
  // Fraction of the samples in each split, each > 0, adding up to 1 (within 1e-6).
  std::vector<double> ratios = {0.8, 0.2};
  // One name per split; empty = train,test for two splits, train,val,test for three,
  // split1..splitN otherwise. Names are unique, non-empty, letters/digits/-/_ only.
  std::vector<std::string> names;
  // Keep every class's instance count in each split close to ratio * its total (images
  // without objects count as one more class, so background images spread too).
  bool stratify = false;
  // ECMAScript regex searched in each image's file name; samples with the same key (the
  // first capture group, or the whole match when the regex has no group) stay together.
  // Empty = every sample on its own. A name the regex does not match is its own group.
  std::string group_by;
  uint64_t seed = 0;  // same seed, same dataset -> same split, whatever the input order

  Status Validate() const;
  // `names`, or the defaults above when empty.
  std::vector<std::string> EffectiveNames() const;
};

struct SplitPlan {
  std::vector<std::string> names;
  std::vector<int> split_of_sample;         // index into names, per dataset sample
  std::vector<int64_t> target_samples;      // exact counts from the ratios (largest remainder)
  std::vector<int64_t> samples;             // what each split got
  std::vector<std::string> class_names;     // row labels of instances (dataset order)
  std::vector<std::vector<int64_t>> instances;  // [class][split] object counts
  int64_t groups = 0;                       // units the samples were split as
  int64_t unmatched_names = 0;              // names --group-by did not match
};

// Exact per-split counts for `total` items: floor(ratio * total), the remainder handed
// out by largest fractional part (ties to the earlier split).
std::vector<int64_t> ExactCounts(const std::vector<double>& ratios, int64_t total);

// Plans the split of `dataset`. Fails only on invalid options. The plan depends on the
// samples' image paths, objects and the seed, not on their order in the dataset.
Result<SplitPlan> PlanSplit(const Dataset& dataset, const SplitOptions& options);

// Per-split sample counts and, with stratification or always when there are classes,
// per-class instance counts: as figures (under "splits") and as a text table.
void DescribePlan(const SplitPlan& plan, Report& report);

}  // namespace graspkit::annotate
