// SPDX-License-Identifier: MIT
#include "formats/read_support.h"

#include <set>
#include <sstream>

#include "core/files.h"
#include "formats/text_numbers.h"

namespace graspkit::formats {
namespace {

constexpr int kMaxSkipWarnings = 20;
const char* const kSkippedCount = "bad records skipped (--lenient)";

}  // namespace

Result<std::vector<std::string>> ReadClassNames(const fs::path& path) {
  GRASPKIT_TRY(const std::string text, ReadFile(path));
  std::vector<std::string> names;
  std::set<std::string> seen;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::string name(Trim(line));
    if (name.empty()) continue;
    if (!seen.insert(name).second)
      return Fail("class '" + name + "' is listed twice", path, "line " + std::to_string(number));
    names.push_back(name);
  }
  if (names.empty()) return Fail("class list is empty", path);
  return names;
}

ClassResolver::ClassResolver(const std::vector<std::string>& class_names, Dataset& dataset)
    : dataset_(dataset), fixed_(!class_names.empty()) {
  for (const std::string& name : class_names)
    ids_[name] = name == kIgnoreLabel ? kIgnored : dataset_.AddCategory(name);
  for (const Category& c : dataset_.categories) ids_.emplace(c.name, c.id);
}

const int* ClassResolver::Lookup(const std::string& name) {
  auto it = ids_.find(name);
  if (it != ids_.end()) return &it->second;
  if (fixed_) return nullptr;
  return &ids_.emplace(name, dataset_.AddCategory(name)).first->second;
}

std::vector<fs::path> SomeFiles(const fs::path& dir, const std::string& extension, size_t n) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end && out.size() < n; it.increment(ec))
    if (it->is_regular_file(ec) && LowerExtension(it->path()) == extension) out.push_back(it->path());
  return out;
}

void NoteSkipped(const Error& error, Report& report) {
  if (report.CountOf(kSkippedCount) < kMaxSkipWarnings) report.Warn("skipped: " + error.ToString());
  report.Count(kSkippedCount);
}

}  // namespace graspkit::formats
