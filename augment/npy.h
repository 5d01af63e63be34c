// SPDX-License-Identifier: MIT
// NumPy .npy files (format version 1.0) of C-order uint8 arrays, as numpy.load reads them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"

namespace graspkit::augment {

// The .npy header (magic, version, padded dict) for a uint8 array of `shape`; its length
// is a multiple of 64.
std::string NpyHeader(const std::vector<int64_t>& shape);

// Writes `data` (the product of `shape` bytes) as `path`.
Status WriteNpy(const std::filesystem::path& path, const std::vector<int64_t>& shape, const uint8_t* data);

struct NpyArray {
  std::vector<int64_t> shape;
  std::shared_ptr<const uint8_t> file;  // the whole file, mapped read-only (or held in memory)
  size_t file_size = 0, offset = 0;     // the elements start at `offset`
  const uint8_t* data() const { return file.get() + offset; }
  size_t size() const { return file_size - offset; }
};
// Reads a uint8 C-order .npy file, mapped into memory rather than copied (a shard of
// mask sequences is 50 MB: reading it was a third of graspkit predict's time); fails on
// any other dtype or layout.
Result<NpyArray> ReadNpy(const std::filesystem::path& path);

}  // namespace graspkit::augment
