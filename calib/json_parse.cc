// SPDX-License-Identifier: MIT
#include "calib/json_parse.h"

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

}  // namespace graspkit::calib
