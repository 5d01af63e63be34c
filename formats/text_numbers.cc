// SPDX-License-Identifier: MIT
#include "formats/text_numbers.h"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace graspkit::formats {

std::string_view Trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

std::optional<double> ParseDouble(std::string_view text) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<int64_t> ParseInt(std::string_view text) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  int64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

Result<double> ParseFinite(std::string_view text, const std::string& path, const std::string& where) {
  const std::optional<double> value = ParseDouble(text);
  if (!value) return Fail("expected a number, got '" + std::string(Trim(text)) + "'", path, where);
  if (!std::isfinite(*value)) return Fail("not a finite number: '" + std::string(Trim(text)) + "'", path, where);
  return *value;
}

Result<int64_t> ParseInteger(std::string_view text, const std::string& path, const std::string& where) {
  if (const std::optional<int64_t> value = ParseInt(text)) return *value;
  const std::optional<double> value = ParseDouble(text);
  if (value && std::isfinite(*value) && *value == std::floor(*value) && std::fabs(*value) < 9e15)
    return static_cast<int64_t>(*value);
  return Fail("expected an integer, got '" + std::string(Trim(text)) + "'", path, where);
}

std::string FormatNumber(double value) {
  if (value == 0) return "0";  // no "-0"
  return fmt::format("{}", value);
}

void AppendNumber(std::string& out, double value, char separator) {
  if (separator) out += separator;
  if (value == 0) {  // no "-0"
    out += '0';
    return;
  }
  char text[32];  // the shortest text of a double takes at most 24 characters
  const auto written = fmt::format_to_n(text, sizeof(text), "{}", value);
  out.append(text, written.out);
}

}  // namespace graspkit::formats
