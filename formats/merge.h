// SPDX-License-Identifier: MIT
// `graspkit merge` of datasets: the outputs of a sharded run (each part's configuration
// carries its shard record, core/shard.h) put back into the one output the whole run
// makes, or any labelled datasets joined into one.
//
// Shards of one run: every part must be there once, all of the same run (RunHash) and
// shard count; the samples go back in the whole run's order (the record's output index of
// each image), so the merged output is the whole run's, byte for byte (the configuration
// beside it says it was merged). Other datasets: samples in the order of the parts.
// Either way categories are unified by name (a name keeps the id of the first part that
// has it; a clash gets the next free id), splits and attributes are kept, and ids that
// formats number (COCO image and annotation ids) are numbered as one run numbers them.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/report.h"
#include "core/shard.h"
#include "formats/format.h"

namespace graspkit::formats {

// Renames and drops of classes, applied to every part before categories are unified.
struct ClassMap {
  std::map<std::string, std::string> rename;  // old name -> new name (several may share one)
  std::map<std::string, bool> drop;           // names whose objects are removed
};

// A YAML mapping "old: new" per class, "old: null" (or ~) to drop it; classes it does
// not name are kept. Fails naming the file and line.
Result<ClassMap> ReadClassMap(const std::filesystem::path& path);

struct MergeOptions {
  ReadOptions read;           // each part's format detected when read.format is empty
  std::optional<Format> to;   // output format; default: the first part's
  WriteOptions write;         // its format is set from `to`
  ClassMap classes;
  // Two parts holding an image of the same name (outputs name files by it): fails, or with
  // read.lenient keeps the first and counts the others. Shards of one run always fail.
};

// The shard record (core/shard.h ShardRecord) a part of a sharded run carries in its
// configuration: with the names of `header`'s categories in order, so that the merge
// lists the categories as the whole run does whatever classes each shard happened to see.
nlohmann::ordered_json PartShardRecord(const Shard& shard, const nlohmann::ordered_json& config,
                                       std::span<const std::pair<size_t, std::string>> items, const Dataset& header);

// For commands that read a whole dataset and write one sample per sample (convert,
// grasps): keeps the shard's samples of `dataset` (keyed by image path), records the
// shard in `config` and says so in `report`. Nothing changes for the whole run.
void KeepShard(const Shard& shard, Dataset& dataset, nlohmann::ordered_json& config, Report& report);

// Merges `parts` into `out` atomically. Fails naming the parts on: parts of different
// runs, a shard count that differs, a shard missing or given twice, a mix of shards and
// other datasets, an image in a part that its shard record does not list.
Status MergeDatasets(std::span<const std::filesystem::path> parts, const std::filesystem::path& out,
                     const MergeOptions& options, Report& report);

}  // namespace graspkit::formats
