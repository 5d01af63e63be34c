// SPDX-License-Identifier: MIT
// Writing a command's result files all-or-nothing.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/files.h"

namespace graspkit::calib {

// Writes every (path, text) pair through AtomicOutput. Every target is checked first (an
// existing file without Overwrite::kYes fails before anything is written); entries with
// an empty path are skipped.
Status WriteTextOutputs(const std::vector<std::pair<std::filesystem::path, std::string>>& outputs,
                        Overwrite overwrite);

}  // namespace graspkit::calib
