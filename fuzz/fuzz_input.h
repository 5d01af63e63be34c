// SPDX-License-Identifier: MIT
// What every fuzz target shares: the input's first byte picks the variant under test
// (lenient or strict, which format or configuration), the rest is the file's bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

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

}  // namespace graspkit::fuzz
