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

void PrintReport(const Report& report, const OutputFlags& flags) {
  if (flags.json) {
    std::cout << report.ToJson().dump(2) << "\n";
  } else {
    std::cout << report.ToText();
  }
  std::cout.flush();
}

}  // namespace graspkit::cli
