// SPDX-License-Identifier: MIT
// Consecutive geometric steps merged into one warp: one resampling of the image (sharper
// than several), one clipping of the labels. A fused warp shows and labels exactly what
// the steps one after another would: its region is the part of the output that every
// step's canvas covers, and pixels outside it get the fill the cutting step would give.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "augment/transform.h"
#include "augment/warp.h"

namespace graspkit::augment {

class FusedWarp {
 public:
  explicit FusedWarp(cv::Size source_size);

  // Adds `step` when the result is the same as running it separately; false otherwise
  // (a reflecting border after other steps, a different fill or interpolation).
  bool TryAdd(const GeometricStep& step);
  bool empty() const { return steps_ == 0; }

  const Warp& warp() const { return warp_; }
  cv::Size size() const { return warp_.size; }
  cv::Mat Apply(const cv::Mat& image) const;

 private:
  cv::Size current_size_;
  Warp warp_;
  int steps_ = 0;
  bool has_lead_ = false;  // a step that resamples or shows pixels from outside
  Interpolation interpolation_ = Interpolation::kNearest;
  Border border_;                         // for pixels from outside the source image
  std::optional<cv::Scalar> later_fill_;  // for pixels outside later steps' canvases
};

// True when the step copies pixels without resampling and its output canvas lies within
// its mapped input canvas (flips, crops): it needs no border and no interpolation.
bool IsNeutral(const GeometricStep& step, cv::Size input_size);

}  // namespace graspkit::augment
