// SPDX-License-Identifier: MIT
// Arrays graspkit reads from datasets: registered depth images (`graspkit grasp`,
// depth/depth_image.h: 16-bit PNG in millimetres, float TIFF in metres) and the .npy mask
// shards of `graspkit sequences` that `graspkit predict` reads back (augment/npy.h).
// Choice % 3: depth as PNG, depth as TIFF, .npy.
#include "augment/npy.h"
#include "depth/depth_image.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspkit;
  using fuzz::WriteInput;
  const auto in = fuzz::Split(data, size);
  switch (in.choice % 3) {
    case 0: (void)depth::ReadDepth(WriteInput(in.bytes, "depth.png")); break;
    case 1: (void)depth::ReadDepth(WriteInput(in.bytes, "depth.tiff"), 1.0); break;
    default: {
      const auto array = augment::ReadNpy(WriteInput(in.bytes, "masks.npy"));
      if (array) {  // touch every element the shape claims, as predict does
        unsigned sum = 0;
        for (size_t i = 0; i < array->size(); ++i) sum += array->data()[i];
        (void)sum;
      }
    }
  }
  return 0;
}
