// SPDX-License-Identifier: MIT
#include "formats/json_input.h"

#include <algorithm>

#include <cmath>
#include <memory>
#include <system_error>

#include "formats/json_support.h"

namespace graspkit::formats::json {

namespace {

// simdjson says what is wrong but not where; on a syntax error we run nlohmann's SAX parser
// (no tree built) over the same bytes to find the line and column.
struct LocatingSax : nlohmann::json_sax<nlohmann::json> {
  size_t position = 0;
  std::string message;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& ex) override {
    position = pos;
    message = ex.what();
    return false;
  }
};

Error SyntaxError(std::string_view text, const std::string& file, simdjson::error_code code) {
  LocatingSax sax;
  nlohmann::json::sax_parse(text.begin(), text.end(), &sax);
  if (sax.message.empty()) return Error{std::string("invalid JSON: ") + simdjson::error_message(code), file, ""};
  // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 14: syntax error ..."
  std::string detail = sax.message;
  const size_t column = detail.find("column ");
  const size_t colon = column == std::string::npos ? std::string::npos : detail.find(": ", column);
  if (colon != std::string::npos) detail = detail.substr(colon + 2);
  const size_t end = std::min(sax.position == 0 ? 0 : sax.position - 1, text.size());
  size_t line = 1, line_start = 0;
  for (size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return Error{"invalid JSON: " + detail, file,
               "line " + std::to_string(line) + ", column " + std::to_string(end - line_start + 1)};
}

}  // namespace

std::string Path::ToString() const {
  if (!parent_) return "$";
  std::string out = parent_->ToString();
  if (index_ >= 0) return out + "[" + std::to_string(index_) + "]";
  return out + "." + std::string(key_);
}

const char* TypeName(const element& value) {
  switch (value.type()) {
    case simdjson::dom::element_type::OBJECT: return "an object";
    case simdjson::dom::element_type::ARRAY: return "an array";
    case simdjson::dom::element_type::STRING: return "a string";
    case simdjson::dom::element_type::INT64:
    case simdjson::dom::element_type::UINT64:
    case simdjson::dom::element_type::DOUBLE: return "a number";
    case simdjson::dom::element_type::BOOL: return "a boolean";
    case simdjson::dom::element_type::NULL_VALUE: return "null";
  }
  return "an unknown value";
}

Result<Document> Document::Load(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    if (!std::filesystem::exists(file, ec)) return graspkit::Fail("file not found", file);
    return graspkit::Fail("not a file", file);
  }
  simdjson::padded_string text;
  if (simdjson::padded_string::load(file.string()).get(text)) return graspkit::Fail("cannot read file", file);
  return ParsePadded(std::move(text), file.string());
}

Result<Document> Document::Parse(std::string_view text, const std::string& file) {
  return ParsePadded(simdjson::padded_string(text), file);
}

Result<Document> Document::ParsePadded(simdjson::padded_string text, const std::string& file) {
  Document doc(file);
  doc.parser_ = std::make_unique<simdjson::dom::parser>();
  const simdjson::error_code code = doc.parser_->parse(text).get(doc.root_);
  if (code) return tl::unexpected(SyntaxError(std::string_view(text.data(), text.size()), file, code));
  return doc;  // the DOM copies strings into the parser: the text is not needed any more
}

tl::unexpected<Error> ValueReader::Fail(const Path& path, std::string message) const {
  return graspkit::Fail(std::move(message), file_, path.ToString());
}

tl::unexpected<Error> ValueReader::WrongType(const element& value, const Path& path, const char* expected) const {
  return Fail(path, std::string("expected ") + expected + ", got " + TypeName(value));
}

Result<object> ValueReader::Object(const element& value, const Path& path) const {
  object out;
  if (value.get_object().get(out)) return WrongType(value, path, "an object");
  return out;
}

Result<array> ValueReader::Array(const element& value, const Path& path) const {
  array out;
  if (value.get_array().get(out)) return WrongType(value, path, "an array");
  return out;
}

Result<double> ValueReader::Number(const element& value, const Path& path) const {
  double out;
  if (value.get_double().get(out)) return WrongType(value, path, "a number");
  return out;
}

Result<int64_t> ValueReader::Integer(const element& value, const Path& path) const {
  int64_t out;
  if (!value.get_int64().get(out)) return out;
  if (value.is_number()) return Fail(path, "expected an integer, got " + simdjson::to_string(value));
  return WrongType(value, path, "an integer");
}

Result<std::string_view> ValueReader::String(const element& value, const Path& path) const {
  std::string_view out;
  if (value.get_string().get(out)) return WrongType(value, path, "a string");
  return out;
}

Result<bool> ValueReader::Flag(const element& value, const Path& path) const {
  bool b;
  if (!value.get_bool().get(b)) return b;
  int64_t i;
  if (!value.get_int64().get(i) && (i == 0 || i == 1)) return i == 1;
  if (value.is_number()) return Fail(path, "expected 0 or 1, got " + simdjson::to_string(value));
  return WrongType(value, path, "0 or 1");
}

nlohmann::json ToNlohmann(const element& value) {
  switch (value.type()) {
    case simdjson::dom::element_type::OBJECT: {
      nlohmann::json out = nlohmann::json::object();
      for (auto field : object(value)) out[std::string(field.key)] = ToNlohmann(field.value);
      return out;
    }
    case simdjson::dom::element_type::ARRAY: {
      const array items(value);
      nlohmann::json out = nlohmann::json::array();
      auto& copy = out.get_ref<nlohmann::json::array_t&>();
      copy.reserve(items.size());  // O(1) on simdjson's tape; LabelMe points are most of a file
      for (element item : items) copy.push_back(ToNlohmann(item));
      return out;
    }
    case simdjson::dom::element_type::STRING: return std::string(std::string_view(value));
    case simdjson::dom::element_type::INT64: {
      // As nlohmann types what it parses: a non-negative integer is unsigned.
      const int64_t i = int64_t(value);
      return i >= 0 ? nlohmann::json(static_cast<uint64_t>(i)) : nlohmann::json(i);
    }
    case simdjson::dom::element_type::UINT64: return uint64_t(value);
    case simdjson::dom::element_type::DOUBLE: return double(value);
    case simdjson::dom::element_type::BOOL: return bool(value);
    case simdjson::dom::element_type::NULL_VALUE: return nullptr;
  }
  return nullptr;
}

}  // namespace graspkit::formats::json

namespace graspkit::formats {

namespace {

// Whether a key is given twice in one object at or below `value`; then `where` is its
// path below `value` (".shapes[1].label"), built on the way back up so that files without
// one cost no strings.
bool FindDuplicateKey(const simdjson::dom::element& value, std::string& where) {
  if (value.is_object()) {
    std::vector<std::string_view> keys;
    for (auto field : simdjson::dom::object(value)) {
      const bool twice = std::find(keys.begin(), keys.end(), field.key) != keys.end();
      if (twice || FindDuplicateKey(field.value, where)) {
        where = "." + std::string(field.key) + where;
        return true;
      }
      keys.push_back(field.key);
    }
  } else if (value.is_array()) {
    size_t index = 0;
    for (simdjson::dom::element item : simdjson::dom::array(value)) {
      if (FindDuplicateKey(item, where)) {
        where = "[" + std::to_string(index) + "]" + where;
        return true;
      }
      ++index;
    }
  }
  return false;
}

}  // namespace

std::optional<nlohmann::json> ParseJsonWithSimdjson(const std::string& bytes, std::string* duplicate_key) {
  // One parser per thread: its buffers are reused from file to file.
  thread_local simdjson::dom::parser parser;
  simdjson::dom::element root;
  if (parser.parse(bytes.data(), bytes.size(), true).get(root)) return std::nullopt;
  if (duplicate_key) {
    std::string where;
    if (FindDuplicateKey(root, where)) {
      *duplicate_key = "$" + where;
      return std::nullopt;
    }
  }
  return json::ToNlohmann(root);
}

}  // namespace graspkit::formats
