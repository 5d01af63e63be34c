// SPDX-License-Identifier: MIT
// File helpers: whole-file reads with clear errors, and atomic outputs.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace graspkit {

namespace fs = std::filesystem;

// Reads a whole file into memory (binary). Error names the path.
Result<std::string> ReadFile(const fs::path& path);
// Writes `bytes` to `path` (binary), creating parent folders.
Status WriteFile(const fs::path& path, const std::string& bytes);
// The same for bytes held in parts, written one after the other (a large output built in
// blocks need never be joined into one string).
Status WriteFileParts(const fs::path& path, const std::vector<std::string>& parts);

// Regular files directly in `dir` (or below it when `recursive`) whose extension, lower
// case and with the dot, is one of `extensions` (all files when empty); sorted by path.
enum class Recurse { kNo, kYes };
Result<std::vector<fs::path>> ListFiles(const fs::path& dir, const std::vector<std::string>& extensions,
                                        Recurse recurse = Recurse::kNo);

// The names of the regular files directly in `dir` as ListFiles would list them, without
// building a path for each.
Result<std::vector<std::string>> ListNames(const fs::path& dir, const std::vector<std::string>& extensions);

// Calls `visit(folder, name)` for every regular file below `dir`, depth first in no set
// order; `folder` is the file's folder with a trailing '/'. Links to files are followed,
// links to folders are not (as std::filesystem::recursive_directory_iterator does);
// unreadable subfolders are skipped. Stops early when `visit` returns false. Names only:
// no path object per entry.
Status WalkFiles(const fs::path& dir, const std::function<bool(const std::string& folder, std::string_view name)>& visit);

// Lower-case extension with the dot (".jpg"), "" when none.
std::string LowerExtension(const fs::path& path);

// The last part of a path written on any system: after the last '/' or '\\' (LabelMe and
// COCO files made on Windows carry "C:\\data\\a.jpg"), without its extension.
std::string PortableStem(const std::string& path);

// Why `name` cannot be one file name inside an output folder ("" when it can): empty,
// "." or "..", a '/' or '\\', a NUL or another control character. Names read from labels
// (image names, class names) become file names only through this check, so that no
// output lands outside its destination.
std::string UnsafeFileNameReason(const std::string& name);

// ASCII lower case, for finding names that collide on case-insensitive file systems.
std::string FoldCase(std::string name);

enum class Overwrite { kNo, kYes };

// A fresh path beside `target` for work that is not the output itself (a scratch folder
// images stream to): ".<name>.partial-<pid>-<tag><n>@<host>", so that what a killed run
// left there is removed as AtomicOutput's staging is. Creates the target's folder, and
// fails (before any work) when it cannot be made or written.
Result<fs::path> ScratchPathBeside(const fs::path& target, const std::string& tag);

// An output (a file or a whole folder) built beside its target
// (".<name>.partial-<pid>-<n>@<host>") and renamed into place by Commit() in one system
// call (renameat2: RENAME_NOREPLACE for a new target, RENAME_EXCHANGE to replace one), so
// that a run killed at any moment leaves the old target or the new one, never a mix, and
// of two runs racing for a new target one wins and the other fails. Until then the target
// is untouched; destroying an uncommitted output removes what was written; staging left by
// killed runs on this machine is removed by the next Create() beside the same target. An
// existing target is refused unless Overwrite::kYes; an unwritable folder is refused by
// Create(), before any work.
class AtomicOutput {
 public:
  // Fails when `target` exists and overwrite is kNo, or the staging path cannot be made.
  static Result<AtomicOutput> Create(const fs::path& target, Overwrite overwrite);
  AtomicOutput(AtomicOutput&&) noexcept;
  AtomicOutput& operator=(AtomicOutput&&) noexcept;
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput();

  // Where to write: a not-yet-existing path in the target's folder. For a folder output,
  // create it (or call MakeDirectory()) and write below it.
  const fs::path& staging() const { return staging_; }
  const fs::path& target() const { return target_; }
  Status MakeDirectory() const;
  // Replaces the target with the staging path.
  Status Commit();

 private:
  AtomicOutput(fs::path target, fs::path staging, Overwrite overwrite);
  fs::path target_;
  fs::path staging_;
  Overwrite overwrite_ = Overwrite::kNo;
  bool committed_ = false;
};

}  // namespace graspkit
