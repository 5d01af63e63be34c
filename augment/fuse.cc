// SPDX-License-Identifier: MIT
#include "augment/fuse.h"

namespace graspkit::augment {

bool IsNeutral(const GeometricStep& step, cv::Size input_size) {
  return IsPixelExact(step.dst_from_src) &&
         ContainsAll(MapRegion(step.dst_from_src, CanvasRegion(input_size)), CanvasRegion(step.size));
}

FusedWarp::FusedWarp(cv::Size source_size) : current_size_(source_size), warp_(Warp::Make(Identity(), source_size)) {}

bool FusedWarp::TryAdd(const GeometricStep& step) {
  if (!IsNeutral(step, current_size_)) {
    if (!has_lead_) {
      // A border that is not constant reflects the canvas it sees; fused after other
      // steps it would reflect the source instead, so it only ever leads a fresh warp.
      if (step.border.mode != BorderMode::kConstant && steps_ > 0) return false;
      has_lead_ = true;
      interpolation_ = step.interpolation;
      border_ = step.border;
    } else {
      if (step.border.mode != BorderMode::kConstant) return false;
      const cv::Scalar group_fill = border_.mode == BorderMode::kConstant ? border_.fill : later_fill_.value_or(step.border.fill);
      if (step.border.fill != group_fill) return false;
      if (!IsPixelExact(step.dst_from_src) && step.interpolation != interpolation_) return false;
      if (border_.mode != BorderMode::kConstant) later_fill_ = step.border.fill;
    }
  }
  warp_.region = steps_ == 0 ? CanvasRegion(step.size)
                             : Intersect(MapRegion(step.dst_from_src, warp_.region), CanvasRegion(step.size));
  warp_.dst_from_src = step.dst_from_src * warp_.dst_from_src;
  warp_.size = step.size;
  current_size_ = step.size;
  ++steps_;
  return true;
}

cv::Mat FusedWarp::Apply(const cv::Mat& image) const {
  cv::Mat out = WarpImage(image, warp_, interpolation_, border_);
  if (later_fill_) FillOutside(out, warp_.region, *later_fill_);
  return out;
}

}  // namespace graspkit::augment
