// SPDX-License-Identifier: MIT
// OpenCV's image codecs (cv::imread, imwrite, imdecode, imencode), loaded on first use.
//
// graspkit does not link libopencv_imgcodecs: through GDAL, GDCM and OpenEXR it maps about
// 115 more shared libraries, and resolving their symbols cost every process 0.16 s of CPU
// before main(), also the commands that never touch a pixel (convert, info, lint, split,
// calib points, eval). The library is opened the first time pixels are read or written,
// with the same behaviour, flags and pixels as calling OpenCV directly. Call these, never
// cv::im* (which would link the library again); include this header for the IMREAD_ and
// IMWRITE_ flags too.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>  // flags only: nothing of it is linked

namespace graspkit {

// The same results as cv::imread, imwrite, imdecode and imencode (DecodeImage: an empty
// Mat for empty or undecodable bytes, where imdecode would throw). Throws
// std::runtime_error naming the library when it cannot be opened (a broken installation,
// not bad input).
cv::Mat ReadImage(const std::string& path, int flags = cv::IMREAD_COLOR);
bool WriteImage(const std::string& path, cv::InputArray image, const std::vector<int>& params = {});
cv::Mat DecodeImage(cv::InputArray bytes, int flags);
bool EncodeImage(const std::string& extension, cv::InputArray image, std::vector<uchar>& bytes,
                 const std::vector<int>& params = {});

// Whether the codecs have been opened in this process (for the test that the binary starts
// without them).
bool ImageCodecsLoaded();

}  // namespace graspkit
