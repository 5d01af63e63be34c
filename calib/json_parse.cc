// SPDX-License-Identifier: MIT
#include "calib/json_parse.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

namespace graspkit::calib {

Result<nlohmann::json> ParseJsonText(const std::string& text, const std::filesystem::path& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return Fail(fmt::format("invalid JSON: {}", e.what()), path, fmt::format("byte {}", e.byte));
  } catch (const nlohmann::json::exception& e) {  // 1e999: out_of_range (found by fuzz/calib_files)
    return Fail(fmt::format("invalid JSON: {}", e.what()), path);
  }
}

bool ParseWholeNumber(const std::string& s, double& out) {
  try {
    size_t used = 0;
    out = std::stod(s, &used);
    return used == s.size();
  } catch (const std::exception&) {
    return false;
  }
}

nlohmann::json YamlToJson(const YAML::Node& node) {
  if (node.IsSequence()) {
    nlohmann::json out = nlohmann::json::array();
    for (const YAML::Node& item : node) out.push_back(YamlToJson(item));
    return out;
  }
  if (node.IsMap()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& item : node) out[item.first.as<std::string>()] = YamlToJson(item.second);
    return out;
  }
  if (node.IsScalar()) {
    double v = 0;
    const std::string& s = node.Scalar();
    if (s == ".nan" || s == ".NaN" || s == "nan") return std::nan("");
    if (ParseWholeNumber(s, v)) return v;
    return s;
  }
  return nullptr;
}

}  // namespace graspkit::calib
