// SPDX-License-Identifier: MIT
// The YAML configurations of augment: pipelines, composite scenes, mask sequences and
// videos (those of depth: depth_yaml_fuzz.cc). Choice % 4 picks the reader.
#include "augment/composite_config.h"
#include "augment/config.h"
#include "augment/sequence_config.h"
#include "augment/video_config.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspkit;
  const auto in = fuzz::Split(data, size);
  switch (in.choice % 4) {
    case 0: (void)augment::ParseConfig(in.bytes, "pipeline.yaml"); break;
    case 1: (void)augment::ParseCompositeConfig(in.bytes, "composite.yaml"); break;
    case 2: (void)augment::ParseSequenceConfig(in.bytes, "sequences.yaml"); break;
    default: (void)augment::ParseVideoConfig(in.bytes, "video.yaml");
  }
  return 0;
}
