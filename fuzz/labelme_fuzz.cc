// SPDX-License-Identifier: MIT
// The LabelMe file parser (formats/labelme.h), imageData and mask PNGs included. Choice
// bit 0: lenient. No image folder: the size is checked against the embedded image only.
#include "core/report.h"
#include "formats/labelme.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto in = graspkit::fuzz::Split(data, size);
  graspkit::Report report;
  (void)graspkit::formats::ParseLabelMe(in.bytes, "fuzz.json", "/nonexistent-graspkit-fuzz", in.choice & 1, report);
  return 0;
}
