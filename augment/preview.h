// SPDX-License-Identifier: MIT
// Before/after pictures of an augmentation with the labels drawn, for a visual check
// that the geometry followed the pixels.
#pragma once

#include <opencv2/core/mat.hpp>

#include "core/dataset.h"

namespace graspkit::augment {

// The input (left) and the augmented image (right) side by side, each with its objects'
// outlines drawn in a colour per category: boxes, rotated boxes, polygons, mask
// contours, circles, polylines, points, and grasps (finger rectangle plus closing line).
// Truncated objects are drawn with thinner lines. Grey images are drawn in colour.
cv::Mat DrawPreview(const cv::Mat& before, const Sample& input, const cv::Mat& after, const Sample& output);

}  // namespace graspkit::augment
