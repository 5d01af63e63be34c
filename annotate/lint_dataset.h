// SPDX-License-Identifier: MIT
// Lint checks that look at more than one object: classes against a class list and their
// instance counts, duplicate objects, images without objects, one image in two splits,
// LabelMe group_ids joining different labels.
#pragma once

#include <string>
#include <vector>

#include "annotate/lint_finding.h"
#include "annotate/lint_source.h"

namespace graspkit::annotate {

struct DatasetCheckOptions {
  std::vector<std::string> class_names;  // empty = no class list
  int min_instances = 5;                 // classes with fewer objects are reported; 0 = off
  double duplicate_iou = 0.95;           // same class and IoU >= this = duplicate object
};

// Appends the dataset-wide findings for `source`. `image_sizes` holds, per sample, the
// width and height its shapes are measured in (0 when unknown).
void CheckDataset(const LintSource& source, const DatasetCheckOptions& options,
                  const std::vector<std::pair<int, int>>& image_sizes, std::vector<Finding>& out);

// Levenshtein distance, and the known name nearest to `name` (ties: first listed);
// empty when none is within max(2, |name| / 3) edits.
int EditDistance(const std::string& a, const std::string& b);
std::string NearestName(const std::string& name, const std::vector<std::string>& known);

// Indices of later objects in `objects` that duplicate an earlier one (same category,
// IoU >= iou); `earlier[i]` is the index of the object each duplicates.
std::vector<size_t> DuplicateObjects(const std::vector<Object>& objects, double iou, int width, int height,
                                     std::vector<size_t>* earlier = nullptr);

}  // namespace graspkit::annotate
