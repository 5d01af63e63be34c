// SPDX-License-Identifier: MIT
#include "augment/scratch_folder.h"

#include <unistd.h>

#include <atomic>

#include <fmt/format.h>

namespace graspkit::augment {

namespace fs = std::filesystem;

ScratchFolder::~ScratchFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path ScratchPathFor(const fs::path& destination, const std::string& command) {
  static std::atomic<int> counter{0};
  const fs::path absolute = fs::absolute(destination).lexically_normal();
  return absolute.parent_path() / fmt::format(".{}.{}-{}-{}", absolute.filename().string(), command, ::getpid(), counter++);
}

}  // namespace graspkit::augment
