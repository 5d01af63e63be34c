// SPDX-License-Identifier: MIT
// The YAML configurations of depth: rendered RGB-D scenes (`graspkit scenes`), grasp rules
// and the arm (`graspkit grasp`). Choice % 3 picks the reader.
#include "depth/arm.h"
#include "depth/grasp_rule.h"
#include "depth/scene_config.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspkit;
  const auto in = fuzz::Split(data, size);
  switch (in.choice % 3) {
    case 0: (void)depth::ParseSceneConfig(in.bytes, "scenes.yaml"); break;
    case 1: (void)depth::ParseRules(in.bytes, "rules.yaml"); break;
    default: (void)depth::ParseArm(in.bytes, "arm.yaml");
  }
  return 0;
}
