// SPDX-License-Identifier: MIT
#include "augment/synth_run.h"

#include <algorithm>

#include <fmt/format.h>

namespace graspkit::augment {

std::string PaddedIndex(int64_t index, int64_t count) {
  const int digits = std::max<int>(6, static_cast<int>(std::to_string(std::max<int64_t>(count - 1, 0)).size()));
  return fmt::format("{:0{}d}", index, digits);
}

}  // namespace graspkit::augment
