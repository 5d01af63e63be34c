// SPDX-License-Identifier: MIT
// NumPy .npy files (format version 1.0) of C-order uint8 arrays, as numpy.load reads them.
#pragma once

#include <cstdint>
#include <filesystem>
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
  std::string bytes;  // the whole file: the header, then the elements from `offset`
  size_t offset = 0;
  const uint8_t* data() const { return reinterpret_cast<const uint8_t*>(bytes.data()) + offset; }
  size_t size() const { return bytes.size() - offset; }
};
// Reads a uint8 C-order .npy file; fails on any other dtype or layout.
Result<NpyArray> ReadNpy(const std::filesystem::path& path);

}  // namespace graspkit::augment
