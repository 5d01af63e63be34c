// SPDX-License-Identifier: MIT
#include "cli/cli_util.h"

#include <iostream>

namespace graspkit::cli {

void Die(const Error& error) { throw CommandFailure{1, error.ToString()}; }
void Die(const std::string& message, int code) { throw CommandFailure{code, message}; }

void AddOutputFlags(CLI::App& command, OutputFlags& flags) {
  command.add_flag("--json", flags.json, "Print the result as one JSON object");
  command.add_flag("--quiet", flags.quiet, "No progress bar");
}

void AddShardFlag(CLI::App& command, std::string& shard) {
  command.add_option("--shard", shard,
                     "Do only shard K of N of the items (K in 0..N-1), to merge later with graspkit merge; auto: from "
                     "GRASPKIT_SHARD/GRASPKIT_SHARDS or a Slurm job array; auto/N: N shards, the index from those or "
                     "Kubernetes' JOB_COMPLETION_INDEX (docs/scale.md)");
}

Shard ShardFromFlag(const std::string& shard) {
  if (shard.empty()) return Shard{};
  return OrDie(ParseShard(shard));
}

void PrintReport(const Report& report, const OutputFlags& flags) {
  if (flags.json) {
    std::cout << report.ToJson().dump(2) << "\n";
  } else {
    std::cout << report.ToText();
  }
  std::cout.flush();
}

}  // namespace graspkit::cli
