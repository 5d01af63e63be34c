// SPDX-License-Identifier: MIT
// nlohmann-json helpers for the JSON readers: parsing with line and column in the error,
// and typed access whose errors name the JSON path ("$.shapes[2].points[1][0]").
#pragma once

#include <cstdint>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace graspkit::formats {

// Parses `bytes`; a syntax error names "line L, column C" and what was wrong; NaN and
// Infinity (which Python writes) get their own message; a key given twice in one object
// is refused naming its JSON path (parsers disagree on which one counts, and a silently
// dropped "shapes" list is a wrong result).
Result<nlohmann::json> ParseJson(const std::string& bytes, const std::string& path);
// ParseJson's fast path (json_input.cc): simdjson's parse copied into nlohmann's tree, or
// nullopt for whatever simdjson rejects, and, when `duplicate_key` is given, for a key
// given twice (its JSON path then in *duplicate_key).
std::optional<nlohmann::json> ParseJsonWithSimdjson(const std::string& bytes, std::string* duplicate_key = nullptr);

// Numbers appended to JSON text exactly as nlohmann's dump() writes them (doubles: the
// shortest digits that read back to the same value, ".0" on integral values, null for NaN
// and infinities), for writers that format records without building a tree.
void AppendJsonDouble(std::string& out, double value);
void AppendJsonInteger(std::string& out, int64_t value);
// A string as dump() writes it: plain printable ASCII quoted as it is, anything else through
// nlohmann's serializer (its escapes and its UTF-8 check).
void AppendJsonString(std::string& out, std::string_view text);
// Any value as dump() writes it; strings, numbers and booleans without a serializer.
void AppendJsonValue(std::string& out, const nlohmann::json& value);

// "$.shapes" + "points" -> "$.shapes.points"; keys that are not identifiers are quoted:
// "$.flags[\"is hard\"]".
std::string JsonKey(const std::string& where, const std::string& key);

// "a string", "the number 3", "an array", ... for messages.
std::string Describe(const nlohmann::json& value);

// Whether `value` has `type` (any number type matching any number type).
bool HasType(const nlohmann::json& value, nlohmann::json::value_t type);

// Fails with "expected <type>, got <Describe(value)>" at `where`.
Status ExpectType(const nlohmann::json& value, nlohmann::json::value_t type, const std::string& path,
                  const std::string& where);
// An integer (3 or 3.0), else "expected an integer, got ...".
Result<int64_t> ExpectInteger(const nlohmann::json& value, const std::string& path, const std::string& where);
// A finite number, else "expected a number, got ..." / "not a finite number".
Result<double> ExpectFinite(const nlohmann::json& value, const std::string& path, const std::string& where);

// The same with `where()` called only to report an error, so that the hot path builds no
// JSON path strings.
template <typename Where, typename = std::enable_if_t<std::is_invocable_v<Where>>>
Status ExpectType(const nlohmann::json& value, nlohmann::json::value_t type, const std::string& path,
                  Where&& where) {
  if (HasType(value, type)) return {};
  return ExpectType(value, type, path, std::string(where()));
}
template <typename Where, typename = std::enable_if_t<std::is_invocable_v<Where>>>
Result<int64_t> ExpectInteger(const nlohmann::json& value, const std::string& path, Where&& where) {
  if (value.is_number_integer()) return value.get<int64_t>();
  return ExpectInteger(value, path, std::string(where()));
}
template <typename Where, typename = std::enable_if_t<std::is_invocable_v<Where>>>
Result<double> ExpectFinite(const nlohmann::json& value, const std::string& path, Where&& where) {
  if (value.is_number()) {
    const double d = value.get<double>();
    if (std::isfinite(d)) return d;
  }
  return ExpectFinite(value, path, std::string(where()));
}

}  // namespace graspkit::formats
