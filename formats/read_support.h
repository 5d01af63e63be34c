// SPDX-License-Identifier: MIT
// What every reader shares: turning class names into category ids (with or without a
// user's class list), and --lenient bookkeeping.
#pragma once

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/dataset.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::formats {

// Reads `count` files a chunk at a time: parse(i) on worker threads, then settle(i,
// parsed) in file order (categories are assigned and bad files skipped in order, so the
// result does not depend on the threads), without the parses of a whole folder alive at
// once. Stops at the first error settle returns.
template <typename Parse, typename Settle>
Status ParseInChunks(size_t count, Parse&& parse, Settle&& settle) {
  constexpr size_t kChunk = 256;
  using Parsed = std::invoke_result_t<Parse&, size_t>;
  for (size_t begin = 0; begin < count; begin += kChunk) {
    const size_t end = std::min(count, begin + kChunk);
    std::vector<std::optional<Parsed>> parsed(end - begin);
    tbb::parallel_for(begin, end, [&](size_t i) { parsed[i - begin].emplace(parse(i)); });
    for (size_t i = begin; i < end; ++i) GRASPKIT_RETURN_IF_ERROR(settle(i, std::move(*parsed[i - begin])));
  }
  return {};
}

// --lenient: a bad record is skipped; the report counts it and keeps the first reasons.
void NoteSkipped(const Error& error, Report& report);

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

// Gives each object of `sample` its category from `class_names` (one per object). An
// unknown class fails with the place `where(k)` of object k (lenient: the object is left
// out and noted); objects labelled kIgnoreLabel in a class list are left out and counted
// in `ignored`.
template <typename Where>
Status AssignCategories(Sample& sample, const std::vector<std::string>& class_names, ClassResolver& classes,
                        const std::string& path, Where&& where, bool lenient, Report& report, int64_t& ignored) {
  size_t kept = 0;
  for (size_t k = 0; k < sample.objects.size(); ++k) {
    Result<std::optional<int>> id = classes.Resolve(class_names[k], path, [&] { return where(k); });
    if (!id) {
      if (!lenient) return tl::unexpected(id.error());
      NoteSkipped(id.error(), report);
      continue;
    }
    if (!*id) {
      ++ignored;
      continue;
    }
    sample.objects[k].category_id = **id;
    if (kept != k) sample.objects[kept] = std::move(sample.objects[k]);
    ++kept;
  }
  sample.objects.resize(kept);
  return {};
}

// Up to `n` regular files in `dir` whose lower-case extension is `extension` (".xml"), in
// directory order: what a detector sniffs, without listing a large folder.
std::vector<std::filesystem::path> SomeFiles(const std::filesystem::path& dir, const std::string& extension, size_t n);


// The classes a streaming reader's scan settled (formats/sample_source.h), for the files
// it reads again when their samples are taken, from several threads at once.
class ScannedClasses {
 public:
  explicit ScannedClasses(const std::vector<std::string>& class_names) : resolver_(class_names, categories_) {}
  ScannedClasses(const ScannedClasses&) = delete;
  ScannedClasses& operator=(const ScannedClasses&) = delete;

  // The scan's resolver (one thread), and the categories it settled.
  ClassResolver& resolver() { return resolver_; }
  const Dataset& categories() const { return categories_; }

  // A file read again: settle(resolver, report) under a lock (the resolver may add names;
  // after the scan none are new), its report dropped (the scan took the counts). A file
  // that is skipped now fails, naming `path`.
  template <typename Settle>
  Result<Sample> SettleAgain(const std::filesystem::path& path, Settle&& settle) {
    Report again;
    const std::lock_guard<std::mutex> lock(mutex_);
    GRASPKIT_TRY(std::optional<Sample> sample, settle(resolver_, again));
    if (!sample) return Fail("the file can no longer be read", path);
    return std::move(*sample);
  }

 private:
  Dataset categories_;  // before resolver_, which refers to it
  ClassResolver resolver_;
  std::mutex mutex_;
};

// A label file parsed on its own (`parsed`: a sample, the class name of each object and
// the bad records lenient left out; `file_report`: what its parse counted) as Read()
// keeps it: its sample with categories, or nullopt when it failed and lenient skips it
// (noted). where(k) names object k in errors.
template <typename Parsed, typename Where>
Result<std::optional<Sample>> SettleParsedFile(Result<Parsed>& parsed, const Report& file_report,
                                               const std::string& path, ClassResolver& classes, bool lenient,
                                               Report& report, int64_t& ignored, Where&& where) {
  if (!parsed) {
    if (!lenient) return tl::unexpected(parsed.error());
    NoteSkipped(parsed.error(), report);
    return std::nullopt;
  }
  report.Merge(file_report);
  for (const Error& e : parsed->skipped) NoteSkipped(e, report);
  GRASPKIT_RETURN_IF_ERROR(
      AssignCategories(parsed->sample, parsed->class_names, classes, path, where, lenient, report, ignored));
  return std::move(parsed->sample);
}

}  // namespace graspkit::formats
