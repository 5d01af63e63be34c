// SPDX-License-Identifier: MIT
// The image header reader (formats/image_size.h): the size of a JPEG, PNG, BMP, ... from
// its first bytes, as the readers check label sizes without decoding.
#include "formats/image_size.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)graspkit::formats::ImageSizeOf(std::string(reinterpret_cast<const char*>(data), size), "fuzz image");
  return 0;
}
