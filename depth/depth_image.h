// SPDX-License-Identifier: MIT
// Registered depth images as RealSense and Kinect drivers write them: 16-bit PNG in
// millimetres with 0 = no reading (the default), or 32-bit float TIFF in metres with 0 or
// NaN = no reading. In memory a depth image is CV_32F metres with 0 = no reading.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "core/error.h"

namespace graspkit::depth {

enum class DepthEncoding { kMillimetrePng16, kMetreFloatTiff };

// "png16-mm" / "tiff32-m".
Result<DepthEncoding> ParseDepthEncoding(const std::string& name);
const char* DepthEncodingName(DepthEncoding encoding);
const char* DepthExtension(DepthEncoding encoding);  // ".png" / ".tiff"

// Reads a depth image. 16-bit images are multiplied by `metres_per_unit` (0.001 for
// millimetres, RealSense's default depth scale); float images are metres. Readings that
// are not finite or not positive become 0.
Result<cv::Mat> ReadDepth(const std::filesystem::path& path, double metres_per_unit = 0.001);

// Encodes CV_32F metres (0 = no reading). PNG: rounded to whole millimetres, readings
// beyond 65.535 m become 0.
Result<std::vector<unsigned char>> EncodeDepth(const cv::Mat& metres, DepthEncoding encoding);

}  // namespace graspkit::depth
