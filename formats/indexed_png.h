// SPDX-License-Identifier: MIT
// 8-bit palette PNGs read and written as their indices (VOC's SegmentationClass and
// SegmentationObject images): OpenCV expands a palette to colours on reading and cannot
// write one, so these go through libpng directly. Private to formats/.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "core/error.h"
#include "formats/png_write.h"

namespace graspkit::formats {


// The VOC devkit's colour map (bit-interleaved index bits; index 255 is (224, 224, 192)),
// which labelme and imgviz use too.
const Palette& VocPalette();

// The indices of a palette PNG, or the values of an 8-bit greyscale PNG, as CV_8UC1.
// Other PNGs (colour, 16-bit) and broken files fail naming the file.
Result<cv::Mat> ReadIndexedPng(const std::filesystem::path& path);

// The PNG bytes of the CV_8UC1 index image `indices` with `palette`.
Result<std::string> EncodeIndexedPng(const cv::Mat& indices, const Palette& palette);

}  // namespace graspkit::formats
