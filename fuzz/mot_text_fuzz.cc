// SPDX-License-Identifier: MIT
// MOTChallenge track text (motion/track_table.h), as `graspkit track` and `eval --metric
// mot` read gt.txt and results. Choice bit 0: results (ids may repeat) instead of truth.
#include "fuzz/fuzz_input.h"
#include "motion/track_table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using graspkit::motion::MotRole;
  const auto in = graspkit::fuzz::Split(data, size);
  (void)graspkit::motion::ParseMot(in.bytes, "gt.txt", (in.choice & 1) ? MotRole::kResults : MotRole::kTruth);
  return 0;
}
