// SPDX-License-Identifier: MIT
// The VOC / roLabelImg annotation parser (formats/voc.h), as `graspkit convert` reads
// Annotations/*.xml. Choice bit 0: lenient; bit 1: zero-based offsets; bit 2: drop extras.
#include "formats/voc.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspkit::formats;
  const auto in = graspkit::fuzz::Split(data, size);
  (void)ParseVocXml(in.bytes, "fuzz.xml", (in.choice & 2) ? VocOffset::kZeroBased : VocOffset::kOneBased,
                    in.choice & 1, (in.choice & 4) ? VocExtras::kDrop : VocExtras::kKeep);
  return 0;
}
