// SPDX-License-Identifier: MIT
// Many composite scenes made in parallel and written as image files, stacking graphs and
// one labelled dataset; the same seed gives the same bytes whatever the thread count.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "augment/composite.h"
#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::augment {

struct CompositeRun {
  int64_t count = 0;      // scenes to make, >= 1
  int threads = 0;        // 0 = every core
  bool progress = false;  // progress bar on stderr (only on a terminal)
};

// Makes scenes 0 .. run.count - 1 and writes scene i as `image_dir`/<i>.jpg (or .png; i
// zero-padded to at least 6 digits) and its stacking graph as `graph_dir`/<i>.json.
// Returns their labels as a dataset rooted at `image_dir`, categories taken from
// `categories` (the sources'). Scene counts, drops and derivations go to `report`.
Result<Dataset> MakeComposites(const SceneMaker& maker, const std::vector<Category>& categories, const CompositeRun& run,
                               const std::filesystem::path& image_dir, const std::filesystem::path& graph_dir,
                               Report& report);

}  // namespace graspkit::augment
