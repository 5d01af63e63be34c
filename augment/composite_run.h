// SPDX-License-Identifier: MIT
// Many composite scenes made in parallel and written as image files, stacking graphs and
// one labelled dataset; the same seed gives the same bytes whatever the thread count.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "augment/composite.h"
#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"
#include "core/shard.h"
#include "formats/format.h"

namespace graspkit::augment {

struct CompositeRun {
  int64_t count = 0;      // scenes of the run, >= 1
  std::optional<std::vector<int64_t>> only;  // the scenes to make (a shard's), ascending; unset: all
  int threads = 0;        // 0 = every core
  bool progress = false;  // progress bar on stderr (only on a terminal)
};

// Makes scenes 0 .. run.count - 1 (or run.only) and writes scene i as `image_dir`/<i>.jpg (or .png; i
// zero-padded to at least 6 digits) and its stacking graph as `graph_dir`/<i>.json.
// Returns their labels as a dataset rooted at `image_dir`, categories taken from
// `categories` (the sources'). Scene counts, drops and derivations go to `report`.
Result<Dataset> MakeComposites(const SceneMaker& maker, const std::vector<Category>& categories, const CompositeRun& run,
                               const std::filesystem::path& image_dir, const std::filesystem::path& graph_dir,
                               Report& report);

// `graspkit composite` as one library call.
struct CompositeOptions {
  std::filesystem::path objects;      // labelled photos to cut objects from (any format)
  formats::ReadOptions read;
  std::filesystem::path backgrounds;  // folder of background images
  std::filesystem::path config;       // composite.yaml; empty = every default
  std::optional<uint64_t> seed;       // replaces the configuration's seed
  int64_t count = 0;                  // images to make, >= 1
  std::optional<formats::Format> to;  // output format; default: the objects'
  formats::WriteOptions write;        // its format is set from `to`; images are always written
  int threads = 0;                    // 0 = every core, else 1..1024
  bool progress = false;
  int64_t background_cache_mb = 512;  // decoded backgrounds kept in memory up to this, >= 0
  Shard shard;                        // the scenes to make (core/shard.h, keyed by image name); all by default

  // Names the field, the value and the rule it breaks.
  Status Validate() const;
};

// Makes options.count scenes and writes them to `destination` in the output format,
// atomically, with each image's stacking graph in DESTINATION.stacking/<stem>.json and
// the effective configuration (seed included) in DESTINATION.graspkit.json. Images
// stream through a temporary folder beside the destination.
Status Composite(const std::filesystem::path& destination, const CompositeOptions& options, Report& report);

// Where the stacking graphs of a composite run into `destination` go.
std::filesystem::path StackingPathFor(const std::filesystem::path& destination);

}  // namespace graspkit::augment
