// SPDX-License-Identifier: MIT
// What the synthesis runners (composite scenes, mask sequences) share: the names of
// numbered outputs (their progress bar and thread limit are core/progress.h).
#pragma once

#include <cstdint>
#include <string>

namespace graspkit::augment {

// Item `index` of `count`, zero-padded to at least 6 digits ("000042"), so names sort in
// index order.
std::string PaddedIndex(int64_t index, int64_t count);

}  // namespace graspkit::augment
