// SPDX-License-Identifier: MIT
// The YAML configurations: augment pipelines, composite scenes, mask sequences and videos,
// rendered RGB-D scenes, grasp rules and the arm. Choice % 7 picks the reader.
#include "augment/composite_config.h"
#include "augment/config.h"
#include "augment/sequence_config.h"
#include "augment/video_config.h"
#include "depth/arm.h"
#include "depth/grasp_rule.h"
#include "depth/scene_config.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspkit;
  const auto in = fuzz::Split(data, size);
  switch (in.choice % 7) {
    case 0: (void)augment::ParseConfig(in.bytes, "pipeline.yaml"); break;
    case 1: (void)augment::ParseCompositeConfig(in.bytes, "composite.yaml"); break;
    case 2: (void)augment::ParseSequenceConfig(in.bytes, "sequences.yaml"); break;
    case 3: (void)augment::ParseVideoConfig(in.bytes, "video.yaml"); break;
    case 4: (void)depth::ParseSceneConfig(in.bytes, "scenes.yaml"); break;
    case 5: (void)depth::ParseRules(in.bytes, "rules.yaml"); break;
    default: (void)depth::ParseArm(in.bytes, "arm.yaml");
  }
  return 0;
}
