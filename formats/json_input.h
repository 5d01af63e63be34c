// SPDX-License-Identifier: MIT
// Fast JSON reading for the large formats (COCO ground truth and results): simdjson's DOM
// parser, with errors that name the file and the JSON path ("$.annotations[12].bbox[2]")
// or, for syntax errors, the line and column. Private to formats/.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include <simdjson.h>

#include "core/error.h"

namespace graspkit::formats::json {

using simdjson::dom::array;
using simdjson::dom::element;
using simdjson::dom::object;

// Where a value sits in a document. A chain of frames that live on the caller's stack:
// nothing is allocated unless ToString() is called (on errors only).
class Path {
 public:
  static Path Root() { return Path(nullptr, {}, -1); }
  Path Key(std::string_view key) const { return Path(this, key, -1); }
  Path Index(size_t index) const { return Path(this, {}, static_cast<int64_t>(index)); }
  std::string ToString() const;  // "$", "$.images[3].id"

 private:
  Path(const Path* parent, std::string_view key, int64_t index) : parent_(parent), key_(key), index_(index) {}
  const Path* parent_;
  std::string_view key_;
  int64_t index_;
};

// "an object", "an array", "a string", "a number", "a boolean", "null".
const char* TypeName(const element& value);

// Typed accessors for the values of one file that fail with the file and JSON path.
class ValueReader {
 public:
  explicit ValueReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  Result<object> Object(const element& value, const Path& path) const;
  Result<array> Array(const element& value, const Path& path) const;
  Result<double> Number(const element& value, const Path& path) const;
  Result<int64_t> Integer(const element& value, const Path& path) const;
  Result<std::string_view> String(const element& value, const Path& path) const;
  // true/false, or the integers 0 and 1 (COCO's iscrowd is an integer).
  Result<bool> Flag(const element& value, const Path& path) const;

  // An error at `path` in this document.
  tl::unexpected<Error> Fail(const Path& path, std::string message) const;
  tl::unexpected<Error> WrongType(const element& value, const Path& path, const char* expected) const;

 private:
  std::string file_;
};

// A whole parsed document.
class Document : public ValueReader {
 public:
  // Loads and parses `file`. Syntax errors name the line and column.
  static Result<Document> Load(const std::filesystem::path& file);
  // Parses `text` (tests, in-memory input); `file` only names errors.
  static Result<Document> Parse(std::string_view text, const std::string& file);

  const element& root() const { return root_; }

 private:
  explicit Document(std::string file) : ValueReader(std::move(file)) {}
  static Result<Document> ParsePadded(simdjson::padded_string text, const std::string& file);
  // The parser owns the parsed tape; kept on the heap so a Document can move.
  std::unique_ptr<simdjson::dom::parser> parser_;
  element root_;
};

// Visits the elements of a document whose root is an array without parsing it whole: the
// text is cut between elements into windows of about `window_bytes`, and each window is
// parsed alone with one reused parser, so memory stays bounded by the window, not the file
// (a results file of half a million detections would otherwise need a tape several times
// its size, and fresh memory is slow to touch). 64 KB measured fastest: the tape stays in
// cache. A cut that is not between top-level elements makes a window invalid; the
// window is then widened, so the result is always the whole document's parse. A document
// that is not valid JSON gets the whole-document error (line and column).
using ElementVisitor = std::function<Status(const element& value, const Path& path)>;
// `expected` describes the root for the error when it is not an array ("a list of
// detections"). Stops at the first error `visit` returns.
Status ForEachArrayElement(std::string_view text, const std::string& file, const char* expected,
                           const ElementVisitor& visit, size_t window_bytes = 1 << 16);
// The same over a file, which is mapped into memory rather than read.
Status ForEachArrayElementInFile(const std::filesystem::path& file, const char* expected,
                                 const ElementVisitor& visit, size_t window_bytes = 1 << 16);

// A copy of `value` as nlohmann json, typed as nlohmann's own parser types it (integers
// >= 0 unsigned): for attributes carried but not understood, and ParseJson's fast path.
nlohmann::json ToNlohmann(const element& value);

}  // namespace graspkit::formats::json
