// SPDX-License-Identifier: MIT
// What every reader shares: turning class names into category ids (with or without a
// user's class list), and --lenient bookkeeping.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::formats {

// Reads a class list: one name per line, blank lines and surrounding spaces ignored.
// Fails on a duplicate name (naming its line) or an unreadable file.
Result<std::vector<std::string>> ReadClassNames(const std::filesystem::path& path);

// The label that, when listed in a class list, marks objects to leave out (labelme's
// labels.txt convention); it never becomes a category.
inline constexpr const char* kIgnoreLabel = "__ignore__";

// Maps class names to category ids of `dataset`. Without a class list, a new name
// becomes a category with the next id (1, 2, ... in first-seen order). With a list, the
// categories are the list's names with ids 1..N in list order (kIgnoreLabel excepted),
// and a name not in the list is an error.
class ClassResolver {
 public:
  ClassResolver(const std::vector<std::string>& class_names, Dataset& dataset);
  // The category id; nullopt for an object labelled kIgnoreLabel when the list names it.
  // `where()` gives the place for the unknown-class error (built only then).
  template <typename Where, typename = std::enable_if_t<std::is_invocable_v<Where>>>
  Result<std::optional<int>> Resolve(const std::string& name, const std::string& path, Where&& where) {
    if (const int* id = Lookup(name)) return *id == kIgnored ? std::optional<int>() : std::optional<int>(*id);
    return Fail("unknown class '" + name + "' (not in the class list)", path, where());
  }
  Result<std::optional<int>> Resolve(const std::string& name, const std::string& path, const std::string& where) {
    return Resolve(name, path, [&where] { return where; });
  }

 private:
  static constexpr int kIgnored = -1;
  // The id (or kIgnored) of `name`, adding it when there is no fixed list; null when unknown.
  const int* Lookup(const std::string& name);

  Dataset& dataset_;
  bool fixed_ = false;
  std::unordered_map<std::string, int> ids_;
};

// Up to `n` regular files in `dir` whose lower-case extension is `extension` (".xml"), in
// directory order: what a detector sniffs, without listing a large folder.
std::vector<std::filesystem::path> SomeFiles(const std::filesystem::path& dir, const std::string& extension, size_t n);

// --lenient: a bad record is skipped; the report counts it and keeps the first reasons.
void NoteSkipped(const Error& error, Report& report);

}  // namespace graspkit::formats
