// SPDX-License-Identifier: MIT
// What a synthetic video is (graspkit videos): full frames of several objects riding a
// conveyor or a turntable for many frames, objects entering and leaving the view, with
// the true id, pose, mask and grasp of every object in every frame, and detector-like
// detections (misses, false positives, centre jitter, disturbed masks, a new order every
// frame). Read from videos.yaml (docs/motion.md lists every key); times in seconds or
// camera frames at `fps`, distances in view pixels unless the key says cm.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core/types.hpp>

#include "augment/mask_noise.h"
#include "augment/params.h"
#include "augment/platform.h"
#include "core/error.h"

namespace graspkit::augment {

// What the simulated detector gets wrong.
struct DetectorNoise {
  double miss_p = 0.05;               // probability a visible object is not detected in a frame, [0, 1]
  double false_positive_p = 0.02;     // false detections per true object per frame (Poisson mean), [0, 10]
  double centre_jitter_px = 1;        // std of a detection box's shift, [0, 100]
  double size_jitter = 0.03;          // std of its relative size change, [0, 1]
  Range true_score{0.6, 1.0};         // scores of detections of objects, [0, 1]
  Range false_score{0.1, 0.6};        // scores of false positives, [0, 1]
  bool reorder = true;                // shuffle the detections of every frame
  MaskNoise mask;                     // the detected mask: eroded, jittered, torn (augment/mask_noise.h)
};

struct VideoConfig {
  uint64_t seed = 0;
  int frames = 400;                   // frames per video, 1..1000000
  double fps = 40;                    // (0, 10000]
  cv::Size size{640, 480};            // [width, height], 16..8192
  PlatformOptions platform;
  Range initial_objects{3, 5};        // objects in view at the first frame, whole numbers, [0, 1000]
  double arrivals_per_s = 0.5;        // new objects per second (Poisson), [0, 1000]
  int max_objects = 20;               // never more on the platform at once, 1..10000
  Range dwell_s{6, 20};               // turntable: seconds an object stays before it is picked off, [0, 1e6]
  Range object_scale{1, 1};           // view px per source px, [0.001, 100]
  Range rotation_deg{-180, 180};      // start orientation, clockwise, [-360, 360]
  double hflip_p = 0.5;               // [0, 1]
  double min_gap_px = 6;              // a new object's box keeps this far from the others, [0, 1000]
  int min_visible_px = 30;            // fewer visible pixels: not in the truth of that frame, 1..1e6
  double background_grey = 90;        // the platform's surface, [0, 255]
  double background_texture = 12;     // std of its grain, [0, 128]
  bool images = true;                 // write colour frames and masks; false = labels only (fast)
  DetectorNoise detector;

  Status Validate() const;
};

Result<VideoConfig> ParseVideoConfig(const std::string& yaml, const std::string& path);
Result<VideoConfig> ReadVideoConfig(const std::filesystem::path& path);
std::string WriteVideoConfig(const VideoConfig& config);

}  // namespace graspkit::augment
