// SPDX-License-Identifier: MIT
// The commands that write data, as the fault and determinism tests run them on the bundled
// samples: each a function of its output path, so that a test can point it anywhere.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace graspkit::testing {

struct WritingCommand {
  std::string name;
  // The arguments that write `out` (no --overwrite, no --threads).
  std::vector<std::string> (*args)(const std::string& out);
  bool has_threads = true;  // takes --threads
  bool has_seed = false;    // takes --seed
  bool file_output = false; // writes one file, not a folder
  int exit_code = 0;        // of a complete run (lint: 1, for a finding --fix cannot repair)
};
inline void PrintTo(const WritingCommand& command, std::ostream* os) { *os << command.name; }

// convert, augment, composite, sequences, split --out, lint --fix, grasps, calib simulate,
// calib hand-eye --out, eval --plots and report dataset, with enough work that a kill can land in the
// middle.
const std::vector<WritingCommand>& WritingCommands();

}  // namespace graspkit::testing
