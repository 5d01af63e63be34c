// SPDX-License-Identifier: MIT
// PNG encoding through libpng for what OpenCV's encoder cannot do: palette images (VOC's
// SegmentationClass / SegmentationObject) and a fixed row filter at zlib's fastest level
// (OpenCV tries every filter on every row; for the images `graspkit scenes` writes by
// the thousand that was two thirds of a scene's cost). The files are ordinary PNGs.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "core/error.h"

namespace graspkit::formats {

using Palette = std::array<std::array<uint8_t, 3>, 256>;

struct PngEncoding {
  const Palette* palette = nullptr;  // CV_8UC1 indices written as a palette image
  bool fast = false;                 // the Sub filter on every row, zlib level 1
};

// CV_8UC1 (grey, or indices with a palette), CV_8UC3 (BGR, written as RGB) or CV_16UC1.
Result<std::string> EncodePng(const cv::Mat& image, const PngEncoding& encoding = {});

}  // namespace graspkit::formats
