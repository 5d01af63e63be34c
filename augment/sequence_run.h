// SPDX-License-Identifier: MIT
// Many mask-sequence samples made in parallel and written as packed shards: per shard a
// .npy array [samples, T, H, W] of uint8 masks and a JSON labels file in the schema of
// the evaluator's `prediction` metric (docs/synthesis.md "Sequence labels"). Memory is
// bounded by two shards, whatever the count; the same seed gives the same bytes whatever
// the thread count.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "augment/sequence.h"
#include "core/error.h"
#include "core/files.h"
#include "core/report.h"
#include "core/shard.h"
#include "formats/format.h"

namespace graspkit::augment {

struct SequenceRun {
  int64_t count = 0;      // samples of the run, >= 1
  std::optional<std::vector<int64_t>> only;  // the packed shards to write (a --shard's), ascending; unset: all
  int threads = 0;        // 0 = every core
  bool progress = false;  // progress bar on stderr (only on a terminal)
  Overwrite overwrite = Overwrite::kNo;
};

// Writes the folder `out` atomically: shard_<n>.npy and shard_<n>.json for each shard
// of config.shard_size samples (the last may be smaller; run.only: those shards), and
// png/<sample>_f<t>.png when config.png.
Status WriteSequences(const SequenceMaker& maker, const SequenceRun& run, const std::filesystem::path& out, Report& report);

// The labels of one shard. `first` is the global index of its first sample, `count` the
// run's sample count (for names), `masks` the shard's .npy file name.
nlohmann::ordered_json ShardLabels(const SequenceConfig& config, const std::vector<SequenceSample>& samples, int64_t first,
                                   int64_t count, const std::string& masks);

// `graspkit sequences` as one library call. Command-line values replace the
// configuration's.
struct SequenceOptions {
  std::filesystem::path objects;  // labelled objects (polygons or masks), any format
  formats::ReadOptions read;
  std::filesystem::path config;   // sequences.yaml; empty = every default
  std::optional<PlatformKind> platform;
  std::optional<int> frames, horizon, interval, shard_size;
  std::optional<cv::Size> size;
  std::optional<uint64_t> seed;
  std::optional<bool> png;
  SequenceRun run;
  // The packed shards (shard_<n>) this process writes, keyed by their names (core/shard.h):
  // the processes of a job array split whole files, which `graspkit merge` gathers.
  Shard shard;
};

// Reads the objects' masks and writes run.count samples to `destination` (WriteSequences)
// with the effective configuration (seed included) in DESTINATION.graspkit.json.
Status Sequences(const std::filesystem::path& destination, const SequenceOptions& options, Report& report);

}  // namespace graspkit::augment
