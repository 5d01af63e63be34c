// SPDX-License-Identifier: MIT
#include "tests/annotate/fixture_images.h"

#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace graspkit::annotate::test {

std::string EncodedImage(const std::string& ext, int width, int height, int channels, int shade) {
  cv::Mat image(height, width, CV_8UC(channels));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c)
        image.ptr<uint8_t>(y)[x * channels + c] = static_cast<uint8_t>((x * 7 + y * 3 + c * 50 + shade) & 0xFF);
  std::vector<uint8_t> bytes;
  if (!cv::imencode(ext, image, bytes)) throw std::runtime_error("imencode failed for " + ext);
  return std::string(bytes.begin(), bytes.end());
}

static std::string Segment(int marker, const std::string& payload) {
  const size_t length = payload.size() + 2;
  std::string s = {'\xFF', static_cast<char>(marker), static_cast<char>(length >> 8), static_cast<char>(length & 0xFF)};
  return s + payload;
}

std::string WithExifOrientation(const std::string& jpeg, int orientation, bool big_endian) {
  auto u16 = [&](int v) {
    return big_endian ? std::string{static_cast<char>(v >> 8), static_cast<char>(v & 0xFF)}
                      : std::string{static_cast<char>(v & 0xFF), static_cast<char>(v >> 8)};
  };
  auto u32 = [&](int v) { return big_endian ? u16(0) + u16(v) : u16(v) + u16(0); };
  std::string tiff = big_endian ? "MM" : "II";
  tiff += u16(42) + u32(8) + u16(1);                      // header, IFD0 at 8, one entry
  tiff += u16(0x0112) + u16(3) + u32(1) + u16(orientation) + u16(0);  // orientation SHORT
  tiff += u32(0);                                         // no next IFD
  return jpeg.substr(0, 2) + Segment(0xE1, std::string("Exif\0\0", 6) + tiff) + jpeg.substr(2);
}

std::string WithAppSegment(const std::string& jpeg, int marker, size_t payload) {
  return jpeg.substr(0, 2) + Segment(marker, std::string(payload, 'p')) + jpeg.substr(2);
}

}  // namespace graspkit::annotate::test
