// SPDX-License-Identifier: MIT
// JPEG decoding and encoding through libjpeg-turbo directly, in BGR order. Debian's
// OpenCV 4.6 hands libjpeg RGB and swaps every pixel with a scalar byte loop on both
// decode and encode (half of a 640 x 480 decode); libjpeg-turbo reads and writes BGR
// itself. The pixels and bytes are the ones cv::imdecode / cv::imencode give (same
// library, same settings: islow DCT, fancy upsampling, 4:2:0, no optimised Huffman
// tables), which tests check. Private to augment/.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <opencv2/core/mat.hpp>

namespace graspkit::augment {

// Whether `bytes` start like a JPEG file (SOI marker).
bool IsJpeg(std::string_view bytes);

// The image of a JPEG file as stored (no EXIF orientation): CV_8UC3 BGR or CV_8UC1 grey;
// nullopt when libjpeg fails or the file is CMYK/YCCK (the caller falls back to OpenCV).
std::optional<cv::Mat> DecodeJpeg(std::string_view bytes);

// The JPEG bytes of a CV_8UC3 BGR or CV_8UC1 image at `quality` (0-100); nullopt for
// other images or on failure.
std::optional<std::string> EncodeJpeg(const cv::Mat& image, int quality);

}  // namespace graspkit::augment
