// SPDX-License-Identifier: MIT
// A structured-light / stereo depth sensor's errors, applied to a clean rendered depth
// image (docs/depth.md "Depth noise"): in this order, shadows (no reading where the
// projector cannot see), depth edges (no reading, or a flying pixel mixing the two sides),
// axial Gaussian noise growing with the square of the distance, disparity quantisation,
// random dropouts. The encoding's rounding (whole millimetres in PNG) comes after.
#pragma once

#include <opencv2/core.hpp>

#include "core/random.h"
#include "depth/scene_config.h"

namespace graspkit::depth {

// sigma(z) in metres.
double AxialSigma(const SensorNoise& noise, double z_m);

// `depth` CV_32F metres, changed in place; `shadow` CV_8U (255 = shadowed) or empty;
// `fx` the focal length in pixels (for disparity).
void ApplySensorNoise(cv::Mat& depth, const cv::Mat& shadow, const SensorNoise& noise, double fx, RandomStream& rng);

}  // namespace graspkit::depth
