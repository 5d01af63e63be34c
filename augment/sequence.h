// SPDX-License-Identifier: MIT
// One mask-sequence sample: objects set on a platform at a drawn start pose, rendered as
// masks at T input frames, and labelled with their grasp (augment/mask_grasp.h) at those
// frames and at K future steps. The grasp moves rigidly with the object, so a label is
// exactly the second-moment grasp of the object's true mask at that time
// (docs/synthesis.md "Grasp label").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "augment/cutout.h"
#include "augment/mask_grasp.h"
#include "augment/platform.h"
#include "augment/sequence_config.h"
#include "core/error.h"
#include "core/report.h"

namespace graspkit::augment {

struct SequenceObject {
  int id = 0;              // 1, 2, ...: the object's pixel value in every frame of the sample
  std::string class_name;
  std::string source;      // the cutout's key
  std::vector<Grasp> frames;  // grasp at each input frame (true pose, no jitter or noise)
  std::vector<Grasp> future;  // grasp at each future step 1..K
};

struct SequenceSample {
  Motion motion;
  std::vector<SequenceObject> objects;
  bool left_view = false;  // some object came closer to the border than margin_px in an input frame
};

class SequenceMaker {
 public:
  // Fails on an invalid configuration or no cutouts.
  static Result<SequenceMaker> Create(const std::vector<Cutout>& cutouts, SequenceConfig config);

  const SequenceConfig& config() const { return config_; }
  // Bytes of one sample's frames: frames * height * width.
  size_t SampleBytes() const;

  // Sample `index`, drawn from its own stream (config.seed, "sequence", index). Writes the
  // T frames (row-major H x W each, pixel = id of the top object, 0 = none) to `frames`,
  // which holds SampleBytes() bytes.
  SequenceSample Make(uint64_t index, uint8_t* frames, Report& report) const;

 private:
  SequenceMaker(const std::vector<Cutout>& cutouts, SequenceConfig config) : cutouts_(&cutouts), config_(std::move(config)) {}

  const std::vector<Cutout>* cutouts_;
  SequenceConfig config_;
  std::vector<Grasp> grasps_;  // each cutout's grasp, cutout frame
};

}  // namespace graspkit::augment
