// SPDX-License-Identifier: MIT
// The files OpenCV's FileStorage writes (YAML with its %YAML:1.0 header, XML under
// <opencv_storage>, JSON), read without FileStorage: its parser crashed (not threw) on a
// garbled XML file (found by the fuzz smoke run in CI). The top level as a JSON tree:
// scalars as numbers or text, an opencv-matrix as {"rows", "cols", "dt", "data": [...]}.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace graspkit::calib {

Result<nlohmann::json> ReadOpenCvStorage(const std::string& text, const std::filesystem::path& path);

}  // namespace graspkit::calib
