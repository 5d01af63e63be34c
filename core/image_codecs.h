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
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>  // flags only: nothing of it is linked

namespace graspkit {

// The same results as cv::imread, imwrite, imdecode and imencode, for the image formats
// graspkit reads (JPEG, PNG, BMP, TIFF, WebP, told by their first bytes): other bytes
// (OpenEXR, JPEG 2000, DICOM, ...) never reach OpenCV's decoders, whose readers of hostile
// headers can take seconds and gigabytes (fuzz/image_header found OpenEXR's). Reading and
// decoding give an empty Mat for anything they cannot decode, where OpenCV would throw; then
// LastImageFailure() says why when it knows. Images with more pixels than
// MaxImagePixels() are refused from their header, before their pixels are allocated.
// Throws std::runtime_error naming the library when it cannot be opened (a broken
// installation, not bad input).
cv::Mat ReadImage(const std::string& path, int flags = cv::IMREAD_COLOR);
bool WriteImage(const std::string& path, cv::InputArray image, const std::vector<int>& params = {});
cv::Mat DecodeImage(cv::InputArray bytes, int flags);
bool EncodeImage(const std::string& extension, cv::InputArray image, std::vector<uchar>& bytes,
                 const std::vector<int>& params = {});

// Why this thread's last ReadImage or DecodeImage gave an empty Mat, when known ("" else):
// e.g. "not a JPEG, PNG, BMP, TIFF or WebP file", or the pixel limit.
std::string LastImageFailure();

// The most pixels an image may have: GRASPKIT_MAX_IMAGE_PIXELS, else 2^30 (OpenCV's own
// default; 1.07 G pixels, DOTA's 20,000 x 20,000 photos fit).
size_t MaxImagePixels();

// The extension (".jpg", ".png", ".bmp", ".tif", ".webp") the bytes' signature says, or "".
std::string SniffImageExtension(std::string_view bytes);

// Whether the codecs have been opened in this process (for the test that the binary starts
// without them).
bool ImageCodecsLoaded();

}  // namespace graspkit
