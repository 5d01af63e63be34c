// SPDX-License-Identifier: MIT
#include "formats/json_support.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "formats/text_numbers.h"

namespace graspkit::formats {
namespace {

using nlohmann::json;

const char* TypeWithArticle(json::value_t type) {
  switch (type) {
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    case json::value_t::null: return "null";
    default: return "a value";
  }
}

bool SameType(json::value_t a, json::value_t b) {
  auto is_number = [](json::value_t t) {
    return t == json::value_t::number_integer || t == json::value_t::number_unsigned ||
           t == json::value_t::number_float;
  };
  return a == b || (is_number(a) && is_number(b));
}

// "line L, column C" of byte offset `end` in `bytes`.
std::string LineAndColumn(const std::string& bytes, size_t end) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < end && i < bytes.size(); ++i) {
    if (bytes[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

Result<json> ParseJson(const std::string& bytes, const std::string& path) {
  // simdjson reads the text 3-5x faster than nlohmann's lexer; its tree is then copied
  // into nlohmann's. What simdjson rejects (syntax, NaN, 1e999, integers past 64 bits) is
  // parsed again by nlohmann, so that results and messages stay exactly nlohmann's.
  std::string duplicate;
  if (std::optional<json> parsed = ParseJsonWithSimdjson(bytes, &duplicate)) return std::move(*parsed);
  if (!duplicate.empty()) return Fail("a key given twice in one object", path, duplicate);
  try {
    return json::parse(bytes);
  } catch (const json::parse_error& e) {
    const size_t end = std::min<size_t>(e.byte == 0 ? 0 : e.byte - 1, bytes.size());
    const std::string where = LineAndColumn(bytes, end);
    // Python's json writes NaN and Infinity, which JSON does not have.
    const size_t from = end > 12 ? end - 12 : 0;
    const std::string around = bytes.substr(from, 24);
    if (around.find("NaN") != std::string::npos || around.find("Infinity") != std::string::npos)
      return Fail("not a finite number: NaN and Infinity are not JSON", path, where);
    const std::string what = e.what();
    std::string reason = what;
    if (size_t at = what.find("column "); at != std::string::npos)
      if (size_t colon = what.find(": ", at); colon != std::string::npos) reason = what.substr(colon + 2);
    return Fail("malformed JSON: " + reason, path, where);
  } catch (const json::out_of_range& e) {
    // "number overflow parsing '1e999'": find the number to name its place.
    const std::string what = e.what();
    const size_t open = what.find('\'');
    const std::string number = open == std::string::npos ? "" : what.substr(open + 1, what.rfind('\'') - open - 1);
    const size_t at = number.empty() ? std::string::npos : bytes.find(number);
    return Fail("not a finite number: " + number + " is out of range", path,
                at == std::string::npos ? "" : LineAndColumn(bytes, at));
  }
}

void AppendJsonDouble(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[64];  // nlohmann's serializer uses the same routine and buffer size
  const char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, static_cast<size_t>(end - buffer));
}

void AppendJsonInteger(std::string& out, int64_t value) {
  char buffer[24];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, static_cast<size_t>(end - buffer));
}

void AppendJsonString(std::string& out, std::string_view text) {
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7F || c == '"' || c == '\\') {
      out += json(std::string(text)).dump();
      return;
    }
  }
  out += '"';
  out.append(text);
  out += '"';
}

void AppendJsonValue(std::string& out, const json& value) {
  switch (value.type()) {
    case json::value_t::string: AppendJsonString(out, value.get_ref<const std::string&>()); return;
    case json::value_t::number_integer: AppendJsonInteger(out, value.get<int64_t>()); return;
    case json::value_t::number_float: AppendJsonDouble(out, value.get<double>()); return;
    case json::value_t::boolean: out += value.get<bool>() ? "true" : "false"; return;
    default: out += value.dump();  // objects, arrays, null, unsigned
  }
}

std::string JsonKey(const std::string& where, const std::string& key) {
  bool identifier = !key.empty() && !std::isdigit(static_cast<unsigned char>(key[0]));
  for (char c : key) identifier = identifier && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  return identifier ? where + "." + key : where + "[" + json(key).dump() + "]";
}

std::string Describe(const json& value) {
  switch (value.type()) {
    case json::value_t::string: {
      std::string text = value.dump();
      if (text.size() > 40) text = text.substr(0, 37) + "...\"";
      return "the string " + text;
    }
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
    case json::value_t::boolean: return std::string(TypeWithArticle(value.type())) + " (" + value.dump() + ")";
    default: return TypeWithArticle(value.type());
  }
}

bool HasType(const json& value, json::value_t type) { return SameType(value.type(), type); }

Status ExpectType(const json& value, json::value_t type, const std::string& path, const std::string& where) {
  if (SameType(value.type(), type)) return {};
  return Fail(std::string("expected ") + TypeWithArticle(type) + ", got " + Describe(value), path, where);
}

Result<int64_t> ExpectInteger(const json& value, const std::string& path, const std::string& where) {
  if (value.is_number_integer()) return value.get<int64_t>();
  if (value.is_number_unsigned() && value.get<uint64_t>() <= static_cast<uint64_t>(INT64_MAX))
    return static_cast<int64_t>(value.get<uint64_t>());
  if (value.is_number_float()) {
    const double d = value.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9e15) return static_cast<int64_t>(d);
  }
  return Fail("expected an integer, got " + Describe(value), path, where);
}

Result<double> ExpectFinite(const json& value, const std::string& path, const std::string& where) {
  if (!value.is_number()) return Fail("expected a number, got " + Describe(value), path, where);
  const double d = value.get<double>();
  if (!std::isfinite(d)) return Fail("not a finite number: " + value.dump(), path, where);
  return d;
}

}  // namespace graspkit::formats
