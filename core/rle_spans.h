// SPDX-License-Identifier: MIT
// Internal to core: walks a run-length mask's 1-runs as vertical spans, one per column a
// run touches, without decoding the mask.
#pragma once

#include <cstdint>

#include "core/geometry.h"

namespace graspkit::rle_internal {

// Calls fn(column, row_begin, row_end) for each column piece [row_begin, row_end) of every
// 1-run, in column-major order. Empty runs are skipped.
template <typename Fn>
void ForEachColumnSpan(const Mask& mask, Fn&& fn) {
  const uint64_t h = static_cast<uint64_t>(mask.height);
  if (h == 0) return;
  uint64_t pos = 0;
  for (size_t k = 0; k < mask.counts.size(); ++k) {
    const uint64_t n = mask.counts[k];
    if (k % 2 == 1 && n > 0) {
      uint64_t begin = pos;
      const uint64_t end = pos + n;
      while (begin < end) {
        const uint64_t column = begin / h;
        const uint64_t column_end = (column + 1) * h;
        const uint64_t piece_end = end < column_end ? end : column_end;
        fn(static_cast<int>(column), static_cast<int>(begin - column * h),
           static_cast<int>(piece_end - column * h));
        begin = piece_end;
      }
    }
    pos += n;
  }
}

}  // namespace graspkit::rle_internal
