// SPDX-License-Identifier: MIT
// The shared test kit: temporary folders, running the real binary, paths to samples and
// to ../shared/data (interop tests skip when it is absent).
#pragma once

#include <filesystem>
#include <map>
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

// How to run it for fault injection.
struct FaultOptions {
  double kill_after_s = -1;        // SIGKILL after this many seconds (when still running)
  long long file_size_limit = -1;  // RLIMIT_FSIZE in bytes (ulimit -f)
  std::string working_dir;         // "" = the test's own
};
struct FaultResult {
  bool killed = false;  // SIGKILL arrived before the run ended
  int exit_code = -1;   // when not killed
  double seconds = 0;   // wall time
  std::string err;
};
// Runs graspkit directly (fork and exec, no shell), so that the kill reaches it.
FaultResult RunGraspkitWithFault(const std::vector<std::string>& args, const FaultOptions& options);

// Every file below `root` (relative path -> bytes), to compare whole outputs.
std::map<std::string, std::string> TreeOf(const fs::path& root);

std::string ReadText(const fs::path& path);
void WriteText(const fs::path& path, const std::string& text);

}  // namespace graspkit::testing
