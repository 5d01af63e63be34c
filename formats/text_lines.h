// SPDX-License-Identifier: MIT
// Line-and-token reading for the plain-text label formats (DOTA, YOLO, grasp lists):
// LF or CRLF line ends, a UTF-8 BOM, blank lines skipped. Private to formats/.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace graspkit::formats {

// Calls `visit(line, number)` for every non-blank line (number counts from 1, blank lines
// included), without its line end; stops at the first error.
Status ForEachLine(std::string_view text, const std::function<Status(std::string_view line, int number)>& visit);

// Splits `line` at runs of `separator` (blanks: space or tab when separator is ' ').
void SplitTokens(std::string_view line, std::vector<std::string_view>& tokens, char separator = ' ');

// "line 12" for Error::where.
std::string LinePlace(int number);

}  // namespace graspkit::formats
