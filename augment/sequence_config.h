// SPDX-License-Identifier: MIT
// What a mask-sequence sample is: T input frames of binary masks of objects moving on a
// platform, at a frame interval, labelled with each object's grasp at K future steps.
// Read from sequences.yaml (docs/synthesis.md lists every key); times in camera frames
// at `fps`, distances in view pixels unless the key says cm.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core/types.hpp>

#include "augment/mask_noise.h"
#include "augment/param_yaml.h"
#include "augment/params.h"
#include "augment/platform.h"
#include "core/error.h"

namespace graspkit::augment {

struct SequenceConfig {
  uint64_t seed = 0;
  int frames = 3;             // T input frames, 1..64
  int horizon = 5;            // K future steps labelled, 0..1000
  int interval = 20;          // camera frames between input frames, 1..1000000 (20 at 40 fps = 0.5 s)
  int future_interval = 0;    // camera frames between future steps; 0 = interval
  double fps = 40;            // camera frame rate, (0, 10000]
  cv::Size size{128, 128};    // rendered view [width, height], 8..4096 each
  Range objects{1, 1};        // objects per sample, whole numbers, [1, 255]
  Range object_scale{0.2, 0.2};  // view px per source px, [0.001, 100]
  Range rotation_deg{-180, 180};  // start orientation, clockwise, [-360, 360]
  double hflip_p = 0.5;       // probability an object is mirrored, [0, 1]
  double frame_jitter_px = 0;  // std of a random shift of each input frame (vibration), [0, 100]
  double margin_px = 8;       // input-frame centroids stay this far inside the view, >= 0
  PlatformOptions platform;
  MaskNoise noise;
  int shard_size = 1000;      // samples per .npy shard, 1..1000000
  bool png = false;           // also one PNG per frame, for inspection

  int FutureInterval() const { return future_interval > 0 ? future_interval : interval; }
  // Seconds from the first input frame to input frame t and to future step k (1-based).
  double FrameTime(int t) const { return t * interval / fps; }
  double StepTime(int k) const { return FrameTime(frames - 1) + k * FutureInterval() / fps; }

  // Names the key, the value and the rule: "frames: value must be within [1, 64], got 0".
  Status Validate() const;
};

Result<SequenceConfig> ParseSequenceConfig(const std::string& yaml, const std::string& path);
Result<SequenceConfig> ReadSequenceConfig(const std::filesystem::path& path);
// The effective configuration (every key, defaults included), readable by ParseSequenceConfig.
std::string WriteSequenceConfig(const SequenceConfig& config);

// The keys of the platform and mask-noise sections, shared with the video configuration
// (augment/video_config.h); and the check that a range holds whole numbers.
ParamList ConveyorParams(const ConveyorOptions& options);
ParamList TurntableParams(const TurntableOptions& options);
ParamList NoiseParams(const MaskNoise& noise);
Status WholeRange(const Range& r, const std::string& key);

}  // namespace graspkit::augment
