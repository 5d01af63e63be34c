// SPDX-License-Identifier: MIT
// Numbers in label text (XML element text, txt columns): strict parsing with messages
// that name the place, and the shortest formatting that reads back to the same double.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"

namespace graspkit::formats {

std::string_view Trim(std::string_view text);

// The whole (trimmed) text as a number; "nan" and "inf" parse (callers reject them).
std::optional<double> ParseDouble(std::string_view text);
std::optional<int64_t> ParseInt(std::string_view text);

// A finite number, or an error at (path, where): "expected a number, got 'abc'",
// "not a finite number: 'nan'".
Result<double> ParseFinite(std::string_view text, const std::string& path, const std::string& where);
// An integer (written with or without ".0"), or an error "expected an integer, got '3.5'".
Result<int64_t> ParseInteger(std::string_view text, const std::string& path, const std::string& where);

// Shortest decimal text that reads back as `value`: 192 for 192.0, 107.36900369003689.
std::string FormatNumber(double value);
// FormatNumber(value) appended to `out` after `separator` (when not 0), without a string
// of its own: label writers format hundreds of thousands of numbers.
void AppendNumber(std::string& out, double value, char separator = 0);

}  // namespace graspkit::formats
