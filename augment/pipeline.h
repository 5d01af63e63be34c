// SPDX-License-Identifier: MIT
// An augmentation pipeline: a list of transforms, each applied with its probability, and
// the rules that decide which objects survive. Geometry follows the pixels: every
// geometric step is one matrix applied to the image and to every shape (warp.h).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "augment/transform.h"
#include "augment/warp.h"
#include "core/dataset.h"
#include "core/error.h"
#include "core/random.h"
#include "core/report.h"

namespace graspkit::augment {

struct PipelineConfig {
  uint64_t seed = 0;            // global seed of the per-image streams
  int copies = 1;               // augmented outputs per input image, 0..10000
  bool keep_original = false;   // also write each input image unchanged
  double min_visibility = 0.3;  // an object keeping less of its area (product over steps) is dropped, [0, 1]
  double min_size_px = 2;       // an object whose box's shorter side ends below this is dropped, >= 0
  BoxRule box_rule = BoxRule::kCorners;  // how plain boxes follow warps
  int jpeg_quality = 95;        // quality of JPEG outputs, 1..100
  std::vector<std::unique_ptr<Transform>> transforms;

  // Checks every field and every transform; the error's `where` is the key path
  // ("transforms[2].sigma") and its message the value and the rule.
  Status Validate() const;
};

// The configuration's own keys (seed, copies, ...; not transforms), described for the
// YAML reader and writer.
ParamList ConfigParams(const PipelineConfig& config);

// An augmented image and its labels.
struct Augmented {
  cv::Mat image;
  std::vector<Object> objects;
  std::vector<std::string> applied;  // what each step did, in order
};

class Pipeline {
 public:
  // Fails when config.Validate() does.
  static Result<Pipeline> Create(PipelineConfig config);

  const PipelineConfig& config() const { return config_; }

  // Draws every transform's parameters for an image of `size` holding `objects`.
  Plan Draw(cv::Size size, const std::vector<Object>& objects, RandomStream& rng, Report& report) const;
  // Runs a drawn plan. Objects whose visibility falls below min_visibility, or whose size
  // ends below min_size_px, are dropped whole (geometry, box, keypoints, grasps); cut ones
  // are marked truncated. Counts in `report` what was dropped, cut and how boxes were
  // derived. `image` is not modified.
  Augmented Run(const Plan& plan, const cv::Mat& image, const std::vector<Object>& objects, Report& report) const;
  // Draw, then Run.
  Augmented Apply(const cv::Mat& image, const std::vector<Object>& objects, RandomStream& rng, Report& report) const;

 private:
  explicit Pipeline(PipelineConfig config) : config_(std::move(config)) {}
  PipelineConfig config_;
};

}  // namespace graspkit::augment
