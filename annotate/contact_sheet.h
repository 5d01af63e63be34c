// SPDX-License-Identifier: MIT
// Contact sheets: many drawn images on one page, each scaled into a square tile with its
// caption below, for a quick look at a whole dataset.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace graspkit::annotate {

// Lays `images` (BGR, any sizes) out in a grid of ceil(sqrt(n)) columns; each is scaled
// to fit a tile_px x tile_px square (aspect kept, centred on dark grey) with
// captions[i] written under it. `captions` is empty or one per image. tile_px >= 32.
cv::Mat ContactSheet(const std::vector<cv::Mat>& images, const std::vector<std::string>& captions, int tile_px);

// `image` scaled (aspect kept) to fit a tile_px x tile_px square: what a tile holds, so
// that callers need not keep full-size images for a whole sheet.
cv::Mat FitIntoSquare(const cv::Mat& image, int tile_px);

}  // namespace graspkit::annotate
