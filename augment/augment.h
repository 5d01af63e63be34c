// SPDX-License-Identifier: MIT
// `graspkit augment` as one library call: read a dataset in any format, run a pipeline
// over every image (streamed, in parallel, deterministic), write images and labels in
// any format.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>

#include "augment/stream.h"
#include "core/report.h"
#include "core/shard.h"
#include "formats/format.h"

namespace graspkit::augment {

struct AugmentOptions {
  std::filesystem::path config;      // pipeline YAML (config.h)
  formats::ReadOptions read;         // read.lenient also skips images that fail to augment
  std::optional<formats::Format> to;  // output format; default: the source's
  formats::WriteOptions write;       // its format is set from `to`; images are always written
  std::optional<uint64_t> seed;      // replaces the configuration's seed
  std::optional<int> copies;         // replaces the configuration's copies
  int threads = 0;                   // 0 = all cores
  int preview = 0;                   // before/after pictures of the first N images, to DST.preview/
  Shard shard;                       // the inputs to augment (core/shard.h); whole by default
  std::function<void(size_t done, size_t total)> progress;  // images finished, in order

  // Names the field, the value and the rule it breaks.
  Status Validate() const;
};

// Augments `source` (the shard's share of its images) into `destination` atomically (nothing appears unless everything was
// written), with the effective configuration (seed included) in
// DESTINATION.graspkit.json and previews in DESTINATION.preview/. A shard's output holds
// the outputs of its inputs, named as the whole run names them, and its configuration
// records the shard (ShardRecord) for `graspkit merge`. Images stream through
// a temporary folder beside the destination, so memory holds labels, not pixels.
Status Augment(const std::filesystem::path& source, const std::filesystem::path& destination,
               const AugmentOptions& options, Report& report);

// Where the previews of an augment run into `destination` go.
std::filesystem::path PreviewPathFor(const std::filesystem::path& destination);

}  // namespace graspkit::augment
