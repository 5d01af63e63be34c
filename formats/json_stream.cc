// SPDX-License-Identifier: MIT
// Windowed parsing of a top-level JSON array (formats/json_input.h ForEachArrayElement).
//
// Why a cut can be trusted: a window is cut after a '}' followed by ',' and parsed as
// '[' + window + ']'. If that parses, the window is a complete list of values at the top
// level (a cut inside a string leaves an unterminated string, a cut inside a nested value
// leaves brackets open, and both fail). JSON's grammar is unambiguous, so the windows'
// elements are exactly the document's elements.
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/files.h"
#include "formats/json_input.h"

namespace graspkit::formats::json {

namespace {

bool IsSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

// The position of the first ',' that follows a '}' (blanks between) at or after `from`,
// or `end` when there is none before it.
size_t NextCut(std::string_view text, size_t from, size_t end) {
  for (size_t i = from; i < end; ++i) {
    const void* brace = std::memchr(text.data() + i, '}', end - i);
    if (!brace) return end;
    i = static_cast<const char*>(brace) - text.data();
    size_t j = i + 1;
    while (j < end && IsSpace(text[j])) ++j;
    if (j < end && text[j] == ',') return j;
  }
  return end;
}

// Parses the whole document: its syntax error, or the root-is-not-an-array error, or (when
// `visit_all`) the visit of every element.
Status WholeDocument(std::string_view text, const std::string& file, const char* expected, const ElementVisitor& visit,
                     bool visit_all) {
  GRASPKIT_TRY(const Document doc, Document::Parse(text, file));
  const Path root = Path::Root();
  array items;
  if (doc.root().get_array().get(items))
    return doc.Fail(root, std::string("expected ") + expected + ", got " + TypeName(doc.root()));
  if (!visit_all) return doc.Fail(root, "internal error: the windowed parse disagrees with the whole parse");
  size_t i = 0;
  for (element item : items) GRASPKIT_RETURN_IF_ERROR(visit(item, root.Index(i++)));
  return {};
}

}  // namespace

Status ForEachArrayElement(std::string_view text, const std::string& file, const char* expected,
                           const ElementVisitor& visit, size_t window_bytes) {
  size_t begin = 0;
  while (begin < text.size() && IsSpace(text[begin])) ++begin;
  size_t end = text.size();
  while (end > begin && IsSpace(text[end - 1])) --end;
  if (end - begin < 2 || text[begin] != '[' || text[end - 1] != ']')
    return WholeDocument(text, file, expected, visit, /*visit_all=*/true);
  const size_t body_end = end - 1;  // the closing ']'

  simdjson::dom::parser parser;
  std::string window;
  size_t pos = begin + 1;
  size_t index = 0;
  bool visited = false;
  for (;;) {
    size_t cut = body_end - pos > window_bytes ? NextCut(text, pos + window_bytes, body_end) : body_end;
    array items;
    for (;;) {
      window.assign(1, '[');
      window.append(text.data() + pos, cut - pos);
      window.push_back(']');
      const size_t length = window.size();
      window.resize(length + simdjson::SIMDJSON_PADDING, '\0');
      element root;
      if (!parser.parse(window.data(), length, /*realloc_if_needed=*/false).get(root) &&
          !root.get_array().get(items))
        break;
      if (cut == body_end) return WholeDocument(text, file, expected, visit, /*visit_all=*/!visited);
      cut = NextCut(text, cut + 1, body_end);  // the cut was inside a value: widen the window
    }
    if (items.size() == 0 && pos != begin + 1)  // "[..., ]": a trailing comma
      return WholeDocument(text, file, expected, visit, /*visit_all=*/!visited);
    for (element item : items) {
      visited = true;
      GRASPKIT_RETURN_IF_ERROR(visit(item, Path::Root().Index(index++)));
    }
    if (cut == body_end) return {};
    pos = cut + 1;
  }
}

Status ForEachArrayElementInFile(const std::filesystem::path& file, const char* expected,
                                 const ElementVisitor& visit, size_t window_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    if (!std::filesystem::exists(file, ec)) return Fail("file not found", file);
    return Fail("not a file", file);
  }
  // Mapped, not read: the page cache already holds the bytes, and fresh memory is slow to
  // touch on virtual machines.
  const int fd = ::open(file.c_str(), O_RDONLY);
  if (fd < 0) return Fail(std::string("cannot open file: ") + std::strerror(errno), file);
  struct stat info {};
  void* mapped = MAP_FAILED;
  if (::fstat(fd, &info) == 0 && info.st_size > 0)
    mapped = ::mmap(nullptr, static_cast<size_t>(info.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (mapped == MAP_FAILED) {
    GRASPKIT_TRY(const std::string bytes, ReadFile(file));
    return ForEachArrayElement(bytes, file.string(), expected, visit, window_bytes);
  }
  const size_t size = static_cast<size_t>(info.st_size);
  ::madvise(mapped, size, MADV_SEQUENTIAL);
  const Status status = ForEachArrayElement(std::string_view(static_cast<const char*>(mapped), size), file.string(),
                                            expected, visit, window_bytes);
  ::munmap(mapped, size);
  return status;
}

}  // namespace graspkit::formats::json
