// SPDX-License-Identifier: MIT
// Instance masks from prototypes and per-detection coefficients, as Ultralytics'
// process_mask(upsample=True) and scale_image make them: sigmoid-free logits
// sum_k c_k * proto_k at 1/4 of the input, zeroed outside the box (pixel columns r with
// x0 <= r < x1 at prototype scale, rows likewise), upsampled bilinearly (half-pixel
// centres) to the input, > 0; then the letterbox padding cut off, resized bilinearly to the
// photo and thresholded at 0.5. YOLOv5's process_mask takes the sigmoid first (inside the
// box; 0 outside), upsamples that and thresholds at 0.5: `sigmoid_first`.
#pragma once

#include <opencv2/core/mat.hpp>

#include "core/geometry.h"
#include "infer/letterbox.h"
#include "infer/nms.h"

namespace graspkit::infer {

// `prototypes` is [1, nm, mh, mw]; `coefficients` holds nm values; `box` is the
// candidate in input pixels. Returns the photo-sized mask, run-length encoded.
enum class MaskActivation { kLogits, kSigmoidFirst };
Mask AssembleMask(const cv::Mat& prototypes, const float* coefficients, const Candidate& box, int input_width,
                  int input_height, const LetterboxMap& map, MaskActivation activation = MaskActivation::kLogits);

}  // namespace graspkit::infer
