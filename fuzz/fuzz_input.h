// SPDX-License-Identifier: MIT
// What every fuzz target shares: the input's first byte picks the variant under test
// (lenient or strict, which format or configuration), the rest is the file's bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace graspkit::fuzz {

struct FuzzInput {
  uint8_t choice = 0;
  std::string bytes;
};

inline FuzzInput Split(const uint8_t* data, size_t size) {
  FuzzInput in;
  if (size == 0) return in;
  in.choice = data[0];
  in.bytes.assign(reinterpret_cast<const char*>(data) + 1, size - 1);
  return in;
}

// For readers that take a path: `bytes` written to `name` in a folder of this process's
// own (under the temp folder), replaced on every call. Returns the file's path.
inline std::filesystem::path WriteInput(const std::string& bytes, const std::string& name) {
  // Removed when the process ends normally (a crash leaves it, with the input that crashed).
  static const struct Folder {
    std::filesystem::path path = std::filesystem::temp_directory_path() / ("graspkit-fuzz-" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  } dir;
  const std::filesystem::path file = dir.path / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

}  // namespace graspkit::fuzz
