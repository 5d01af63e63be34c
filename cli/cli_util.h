// SPDX-License-Identifier: MIT
// What every command shares: how it fails, how it prints a Report.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "core/report.h"
#include "core/shard.h"

namespace graspkit::cli {

// Thrown by a command to end the program with `code` after printing `message` (when not
// empty) as "graspkit: error: message". main() has the one catch.
struct CommandFailure {
  int code = 1;
  std::string message;
};

// Ends the command with exit code 1 and the error's text.
[[noreturn]] void Die(const Error& error);
[[noreturn]] void Die(const std::string& message, int code = 1);

// Unwraps a Result or ends the command with its error.
template <typename T>
T OrDie(Result<T> result) {
  if (!result) Die(result.error());
  return std::move(*result);
}
inline void OrDie(Status status) {
  if (!status) Die(status.error());
}

// Output flags most commands take.
struct OutputFlags {
  bool json = false;
  bool quiet = false;
};
void AddOutputFlags(CLI::App& command, OutputFlags& flags);

// --shard, for commands whose work is a list of items (core/shard.h; docs/scale.md).
void AddShardFlag(CLI::App& command, std::string& shard);
// The shard --shard names; the whole run when it was not given.
Shard ShardFromFlag(const std::string& shard);

// Prints the report to stdout: ToText(), or ToJson() with --json.
void PrintReport(const Report& report, const OutputFlags& flags);

}  // namespace graspkit::cli
