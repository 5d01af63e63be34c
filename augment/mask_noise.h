// SPDX-License-Identifier: MIT
// Segmentation errors imitated on a binary mask: the mask grown or shrunk, its boundary
// pushed in and out by a smooth random field, holes punched in (the reflective objects
// whose masks broke up). Labels are never affected: they come from the true pose.
#pragma once

#include <opencv2/core/mat.hpp>

#include "augment/params.h"
#include "core/random.h"

namespace graspkit::augment {

struct MaskNoise {
  double p = 0;                          // probability that a frame's mask is disturbed, [0, 1]
  Range erode_dilate_px{0, 0};           // whole pixels: < 0 erodes, > 0 dilates, [-20, 20]
  double boundary_jitter_px = 0;         // std of the boundary's random shift, [0, 20]
  double boundary_jitter_scale_px = 8;   // distance over which that shift varies, [1, 256]
  Range holes{0, 0};                     // holes punched in, whole numbers, [0, 100]
  Range hole_radius_px{1, 3};            // [0.5, 100]
};

// Disturbs `bits` (CV_8U, 0 or 1) in place: erosion or dilation, then boundary jitter, then
// holes, each drawn from `rng`. Does nothing unless the p draw passes.
void DisturbMask(cv::Mat& bits, const MaskNoise& noise, RandomStream& rng);

}  // namespace graspkit::augment
