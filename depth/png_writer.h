// SPDX-License-Identifier: MIT
// PNG encoding for the images `graspkit scenes` writes by the thousand (colour, 16-bit
// depth, instance ids): libpng with one fixed filter and zlib's fastest level. OpenCV's
// encoder tries every filter on every row, which made PNG encoding two thirds of a
// scene's cost; the files are ordinary PNGs any reader opens.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "core/error.h"

namespace graspkit::depth {

// CV_8UC1 (grey), CV_8UC3 (BGR, written as RGB) or CV_16UC1.
Result<std::string> EncodePngFast(const cv::Mat& image);

}  // namespace graspkit::depth
