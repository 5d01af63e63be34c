// SPDX-License-Identifier: MIT
// Commands of the calib library.
#include "cli/commands.h"

namespace graspkit::cli {

void RegisterCalibCommands(CLI::App& /*app*/) {}

}  // namespace graspkit::cli
