// SPDX-License-Identifier: MIT
// The JSON of calib's files (poses, points, corners) parsed with one error model: a syntax
// error names the byte, a number beyond double names the number; nothing throws.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace graspkit::calib {

Result<nlohmann::json> ParseJsonText(const std::string& text, const std::filesystem::path& path);

}  // namespace graspkit::calib
