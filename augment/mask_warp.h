// SPDX-License-Identifier: MIT
// Warping run-length masks (core/geometry.h Mask) with nearest-neighbour sampling, on the
// masks' own extent only: a 5-object image never decodes five full-size masks.
#pragma once

#include <opencv2/core/mat.hpp>

#include "augment/clip.h"
#include "augment/projective.h"
#include "core/geometry.h"

namespace graspkit::augment {

// The pixels of `mask` inside `roi` (clamped to the mask), as a CV_8U image of 0 and 1.
cv::Mat DecodeRegion(const Mask& mask, cv::Rect roi);
// A height x width mask that is `bits` (nonzero = inside) at `offset` and empty elsewhere;
// `bits` must lie inside the mask.
Mask EncodePlaced(const cv::Mat& bits, cv::Point offset, int height, int width);

struct WarpedMask {
  Mask mask;               // on the output canvas, clipped to the region
  double kept_px = 0;      // pixels of `mask`
  double mapped_px = 0;    // pixels the warped mask has before clipping
};

// Warps `mask` by `dst_from_src` onto a canvas of `size`, keeping only pixels whose
// centres lie in `region`. A destination pixel is set when its centre maps into a set
// source pixel (nearest neighbour), as WarpImage samples the image (up to OpenCV's
// 1/1024-pixel fixed-point rounding of sample positions: a pixel at an exact tie).
WarpedMask WarpMask(const Mask& mask, const Homography& dst_from_src, cv::Size size, const ConvexRegion& region);

}  // namespace graspkit::augment
