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
  for (const std::string& name : class_names) {
    if (name == kIgnoreLabel) {
      ignore_listed_ = true;
      continue;
    }
    dataset_.AddCategory(name);
  }
}

Result<std::optional<int>> ClassResolver::Resolve(const std::string& name, const std::string& path,
                                                  const std::string& where) {
  if (ignore_listed_ && name == kIgnoreLabel) return std::optional<int>();
  if (!fixed_) return std::optional<int>(dataset_.AddCategory(name));
  if (const Category* c = dataset_.FindCategory(name)) return std::optional<int>(c->id);
  return Fail("unknown class '" + name + "' (not in the class list)", path, where);
}

void NoteSkipped(const Error& error, Report& report) {
  if (report.CountOf(kSkippedCount) < kMaxSkipWarnings) report.Warn("skipped: " + error.ToString());
  report.Count(kSkippedCount);
}

}  // namespace graspkit::formats
