// SPDX-License-Identifier: MIT
// How a pasted object's pixels meet the scene at its edge. The labels never change with
// the blend: they are the pasted mask in every mode.
#pragma once

#include <opencv2/core/mat.hpp>

#include "augment/composite_config.h"

namespace graspkit::augment {

struct EdgeOptions {
  EdgeMode mode = EdgeMode::kHard;
  double feather_px = 3;
  double blur_sigma_px = 1.5;
};

// Pixels around the mask a blend reads or writes (the pasted patch must cover them).
int BlendMargin(const EdgeOptions& edge);

// Writes `pixels` into `dst` (same size and type, BGR 8-bit) where `bits` (CV_8U, 1 on the
// object) is set:
// - hard: copied as they are;
// - feather: alpha ramps from 1/feather_px at the mask's border to 1 at feather_px
//   inside, so no pixel outside the mask changes;
// - blur: alpha is the mask blurred with a Gaussian of blur_sigma_px, so pixels within
//   about 2 sigma outside the mask mix with the object's own surroundings;
// - poisson: OpenCV's seamlessClone (normal clone) over the mask grown by 4 px (what
//   seamlessClone erodes, plus the object's edge), so the object keeps its extent and
//   its contrast against its own photo; a flat object on a flat scene fades, as
//   gradient-domain blending does. Pixels up to 4 px outside the mask mix, and the rest
//   of the mask's bounding rectangle may shift by a few grey levels (OpenCV solves over
//   the whole rectangle).
void BlendInto(cv::Mat& dst, const cv::Mat& pixels, const cv::Mat& bits, const EdgeOptions& edge);

}  // namespace graspkit::augment
