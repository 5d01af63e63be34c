// SPDX-License-Identifier: MIT
// Shards: one run's list of items split over N processes (a Slurm job array, a Kubernetes
// Indexed Job), each making the outputs of its share, so that `graspkit merge` puts back
// exactly what one process would have made.
//
// The split: every item is ranked by the hash of its key (an image path, a sample index
// as decimal text), ties by position, and item of rank r goes to shard r mod N. So shards
// differ in size by at most one, heavy and light items mix, and which shard holds an item
// depends only on the set of keys: not on the thread count, the order of the list, or
// what the other shards do. Every shard reads the whole list of keys (labels, not pixels).
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace graspkit {

struct Shard {
  int index = 0;  // 0 .. count - 1
  int count = 1;  // 1 .. 100,000; 1 = the whole run

  bool whole() const { return count == 1; }
  Status Validate() const;
  std::string ToString() const;  // "K/N"

  // The positions in `keys` of the items this shard holds, ascending.
  std::vector<size_t> Select(std::span<const std::string> keys) const;
};

// The environment a shard can be read from (std::getenv in the program, a map in tests).
using EnvironmentFn = std::function<const char*(const char* name)>;
const char* ProcessEnvironment(const char* name);

// Parses --shard: "K/N"; "auto" reads GRASPKIT_SHARD and GRASPKIT_SHARDS, else Slurm's
// SLURM_ARRAY_TASK_ID (minus SLURM_ARRAY_TASK_MIN, divided by SLURM_ARRAY_TASK_STEP) and
// SLURM_ARRAY_TASK_COUNT; "auto/N" takes the count N and the index from GRASPKIT_SHARD,
// SLURM (as above) or Kubernetes' JOB_COMPLETION_INDEX. Fails naming the variable and its
// value when what is found is not a shard.
Result<Shard> ParseShard(const std::string& text, const EnvironmentFn& environment = ProcessEnvironment);

// The hash that tells the runs of parts apart: of `config` without the keys that differ
// between the shards of one run ("shard", "counts", "threads", "write"."overwrite"), as 16
// hex digits.
std::string RunHash(const nlohmann::ordered_json& config);

// The "shard" record a sharded output carries in its configuration file (formats/io.h):
// {"index", "count", "run" (RunHash of the configuration), "items": [[output index, key],
// ...]} where the output index is the item's place in the whole run's output.
nlohmann::ordered_json ShardRecord(const Shard& shard, const nlohmann::ordered_json& config,
                                   std::span<const std::pair<size_t, std::string>> items);

}  // namespace graspkit
