// SPDX-License-Identifier: MIT
// The JSON of calib's files (poses, points, corners) parsed with one error model: a syntax
// error names the byte, a number beyond double names the number; nothing throws.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "core/error.h"

namespace graspkit::calib {

Result<nlohmann::json> ParseJsonText(const std::string& text, const std::filesystem::path& path);

// Whether all of `s` is one number (std::stod's syntax), stored in `out`.
bool ParseWholeNumber(const std::string& s, double& out);

// A YAML tree as JSON, so that both share one reader: scalars that are numbers become
// numbers (.nan and nan too), others text. Throws YAML::Exception on a key that is not a
// scalar, as yaml-cpp does; callers catch it with the parse.
nlohmann::json YamlToJson(const YAML::Node& node);

}  // namespace graspkit::calib
