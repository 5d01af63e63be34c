// SPDX-License-Identifier: MIT
// Commands of the annotate library.
#include "cli/commands.h"

namespace graspkit::cli {

void RegisterAnnotateCommands(CLI::App& /*app*/) {}

}  // namespace graspkit::cli
