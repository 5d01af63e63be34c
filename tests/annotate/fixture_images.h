// SPDX-License-Identifier: MIT
// Small encoded images for the annotate tests: plain, EXIF-rotated, with padding segments.
#pragma once

#include <string>

namespace graspkit::annotate::test {

// An image of the given size and channel count encoded by OpenCV (".jpg", ".png", ".bmp"),
// filled with a gradient so that encoders do not collapse it. `shade` varies the content.
std::string EncodedImage(const std::string& ext, int width, int height, int channels, int shade = 0);

// A JPEG with an EXIF APP1 segment holding only the orientation tag, inserted after SOI.
std::string WithExifOrientation(const std::string& jpeg, int orientation, bool big_endian);

// A JPEG with an extra APPn segment of `payload` bytes inserted after SOI.
std::string WithAppSegment(const std::string& jpeg, int marker, size_t payload);

}  // namespace graspkit::annotate::test
