// SPDX-License-Identifier: MIT
#include "formats/text_lines.h"

namespace graspkit::formats {

Status ForEachLine(std::string_view text, const std::function<Status(std::string_view line, int number)>& visit) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  int number = 0;
  while (!text.empty()) {
    const size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    GRASPKIT_RETURN_IF_ERROR(visit(line, number));
  }
  return {};
}

void SplitTokens(std::string_view line, std::vector<std::string_view>& tokens, char separator) {
  tokens.clear();
  const auto is_separator = [separator](char c) { return separator == ' ' ? (c == ' ' || c == '\t') : c == separator; };
  size_t i = 0;
  while (i < line.size()) {
    if (separator == ' ') {
      while (i < line.size() && is_separator(line[i])) ++i;
      if (i == line.size()) break;
    }
    size_t j = i;
    while (j < line.size() && !is_separator(line[j])) ++j;
    tokens.push_back(line.substr(i, j - i));
    i = j + (separator == ' ' ? 0 : 1);
    if (separator != ' ' && j == line.size()) break;
  }
}

std::string LinePlace(int number) { return "line " + std::to_string(number); }

}  // namespace graspkit::formats
