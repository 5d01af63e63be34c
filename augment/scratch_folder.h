// SPDX-License-Identifier: MIT
// A temporary folder beside an output, where images stream to before formats::Write
// places them: memory holds labels, not pixels.
#pragma once

#include <filesystem>
#include <string>

namespace graspkit::augment {

// A folder that is removed with everything in it when the object dies (its path from
// core/files.h ScratchPathBeside).
class ScratchFolder {
 public:
  explicit ScratchFolder(std::filesystem::path path) : path_(std::move(path)) {}
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};


}  // namespace graspkit::augment
