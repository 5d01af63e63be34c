// SPDX-License-Identifier: MIT
// Commands of the infer library.
#include "cli/commands.h"

namespace graspkit::cli {

void RegisterInferCommands(CLI::App& /*app*/) {}

}  // namespace graspkit::cli
