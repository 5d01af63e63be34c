// SPDX-License-Identifier: MIT
// Commands of the formats library.
#include "cli/commands.h"

namespace graspkit::cli {

void RegisterFormatsCommands(CLI::App& /*app*/) {}

}  // namespace graspkit::cli
