// SPDX-License-Identifier: MIT
// Test scenes for augment/: known shapes of every geometry kind, rendered into a label
// image (pixel value = object id = category id) by pixel-centre sampling, so that a
// label can be checked against the pixels a transform moved.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/dataset.h"

namespace graspkit::augment::testing {

struct Scene {
  cv::Mat labels;               // CV_8U, 0 = background, k = object with category_id k
  std::vector<Object> objects;  // ids 1..5: polygon (concave), rotated box, mask, box, circle
};

// 640 x 480, five objects of about 100 to 160 px, not touching each other or the border.
Scene MakeScene();

// The pixels whose centres lie inside `geometry` on a canvas of `size` (CV_8U 0/1).
// Boxes, rotated boxes, polygons (union of rings) and circles exactly; masks decoded.
cv::Mat Render(const Geometry& geometry, cv::Size size);

double IoU(const cv::Mat& a, const cv::Mat& b);

// Extent [x0, x1) x [y0, y1) of the nonzero pixels.
Box PixelExtent(const cv::Mat& binary);

// A pipeline YAML with min_visibility 0 and min_size 0 around `transforms` (a YAML list).
std::string KeepEverything(const std::string& transforms);

}  // namespace graspkit::augment::testing
