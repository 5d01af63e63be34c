// SPDX-License-Identifier: MIT
// Commands of the augment library.
#include "cli/commands.h"

namespace graspkit::cli {

void RegisterAugmentCommands(CLI::App& /*app*/) {}

}  // namespace graspkit::cli
