// SPDX-License-Identifier: MIT
// The shared test kit: temporary folders, running the real binary, paths to samples and
// to ../shared/data (interop tests skip when it is absent).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace graspkit::testing {

namespace fs = std::filesystem;

// A fresh empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

// The repository root (where samples/ is).
fs::path SourceDir();
// ../shared/data beside the repository, or empty when it does not exist.
fs::path SharedDataDir();

// Skips the current test with a message when ../shared/data is absent; returns the folder.
#define GRASPKIT_REQUIRE_SHARED_DATA(var)                                          \
  const ::std::filesystem::path var = ::graspkit::testing::SharedDataDir();        \
  if (var.empty()) GTEST_SKIP() << "../shared/data is absent: interop test skipped"

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs the built graspkit binary with `args` (no shell quoting issues: each arg is quoted).
CommandResult RunGraspkit(const std::vector<std::string>& args);

std::string ReadText(const fs::path& path);
void WriteText(const fs::path& path, const std::string& text);

}  // namespace graspkit::testing
