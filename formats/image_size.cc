// SPDX-License-Identifier: MIT
#include "formats/image_size.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <optional>

#include "core/files.h"
#include "core/image_codecs.h"

namespace graspkit::formats {
namespace {

using Bytes = std::string;

uint32_t Big16(const Bytes& b, size_t i) {
  return (static_cast<uint8_t>(b[i]) << 8) | static_cast<uint8_t>(b[i + 1]);
}
uint32_t Big32(const Bytes& b, size_t i) { return (Big16(b, i) << 16) | Big16(b, i + 2); }
uint32_t Little16(const Bytes& b, size_t i) {
  return static_cast<uint8_t>(b[i]) | (static_cast<uint8_t>(b[i + 1]) << 8);
}
uint32_t Little32(const Bytes& b, size_t i) { return Little16(b, i) | (Little16(b, i + 2) << 16); }

std::optional<ImageSize> PngSize(const Bytes& b) {
  if (b.size() < 26 || b.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || b.compare(12, 4, "IHDR") != 0)
    return std::nullopt;
  static constexpr std::array<int, 7> kChannels = {1, 0, 3, 3, 2, 0, 4};  // by colour type
  const uint8_t colour = static_cast<uint8_t>(b[25]);
  return ImageSize{static_cast<int>(Big32(b, 16)), static_cast<int>(Big32(b, 20)),
                   colour < kChannels.size() ? kChannels[colour] : 0};
}

std::optional<ImageSize> BmpSize(const Bytes& b) {
  if (b.size() < 30 || b[0] != 'B' || b[1] != 'M') return std::nullopt;
  const int32_t width = static_cast<int32_t>(Little32(b, 18));
  const int32_t height = static_cast<int32_t>(Little32(b, 22));
  const uint32_t bits = Little16(b, 28);
  return ImageSize{std::abs(width), std::abs(height), bits == 32 ? 4 : 3};
}

// EXIF orientation (1..8) from an APP1 segment's payload; 1 when absent.
int ExifOrientation(const Bytes& b, size_t start, size_t length) {
  if (length < 14 || b.compare(start, 6, std::string("Exif\0\0", 6)) != 0) return 1;
  const size_t tiff = start + 6;
  const size_t end = start + length;
  const bool little = b[tiff] == 'I';
  auto u16 = [&](size_t i) { return little ? Little16(b, i) : Big16(b, i); };
  auto u32 = [&](size_t i) { return little ? Little32(b, i) : Big32(b, i); };
  const size_t ifd = tiff + u32(tiff + 4);
  if (ifd + 2 > end) return 1;
  const uint32_t entries = u16(ifd);
  for (uint32_t k = 0; k < entries; ++k) {
    const size_t entry = ifd + 2 + 12 * k;
    if (entry + 12 > end) break;
    if (u16(entry) == 0x0112) return static_cast<int>(u16(entry + 8));
  }
  return 1;
}

std::optional<ImageSize> JpegSize(const Bytes& b) {
  if (b.size() < 4 || static_cast<uint8_t>(b[0]) != 0xFF || static_cast<uint8_t>(b[1]) != 0xD8) return std::nullopt;
  int orientation = 1;
  size_t i = 2;
  while (i + 4 <= b.size()) {
    if (static_cast<uint8_t>(b[i]) != 0xFF) return std::nullopt;
    const uint8_t marker = static_cast<uint8_t>(b[i + 1]);
    if (marker == 0xFF) {
      ++i;  // fill byte
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD9)) {
      i += 2;  // markers without a length
      continue;
    }
    const size_t length = Big16(b, i + 2);
    if (marker == 0xE1 && length >= 2 && i + 2 + length <= b.size()) orientation = ExifOrientation(b, i + 4, length - 2);
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame && i + 10 <= b.size()) {
      ImageSize size{static_cast<int>(Big16(b, i + 7)), static_cast<int>(Big16(b, i + 5)),
                     static_cast<uint8_t>(b[i + 9])};
      if (orientation >= 5 && orientation <= 8) std::swap(size.width, size.height);  // turned by 90 degrees
      return size;
    }
    i += 2 + length;
  }
  return std::nullopt;
}

std::optional<ImageSize> HeaderSize(const Bytes& b) {
  if (auto s = PngSize(b)) return s;
  if (auto s = JpegSize(b)) return s;
  return BmpSize(b);
}

Result<ImageSize> Decoded(const Bytes& bytes, const std::string& what) {
  const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
  const cv::Mat image = DecodeImage(buffer, cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    const std::string why = LastImageFailure();
    return Fail(why.empty() ? "not an image OpenCV can read" : "cannot read the image: " + why, what);
  }
  return ImageSize{image.cols, image.rows, image.channels()};
}

}  // namespace

Result<ImageSize> ImageSizeOf(const std::string& bytes, const std::string& what) {
  if (auto size = HeaderSize(bytes)) return *size;
  return Decoded(bytes, what);
}

Result<ImageSize> ReadImageSize(const fs::path& path) {
  // Headers sit in the first bytes, after at most a 64 KiB EXIF block in a JPEG: read a
  // little, then more, before decoding the whole file.
  std::ifstream in(path, std::ios::binary);
  if (!in) return Fail("image not found", path);
  std::string prefix;
  for (size_t want : {size_t{4096}, size_t{160 * 1024}}) {
    const size_t had = prefix.size();
    prefix.resize(want);
    in.read(prefix.data() + had, static_cast<std::streamsize>(want - had));
    prefix.resize(had + static_cast<size_t>(in.gcount()));
    if (auto size = HeaderSize(prefix)) return *size;
    if (!in) break;
  }
  GRASPKIT_TRY(const std::string bytes, ReadFile(path));
  return Decoded(bytes, path.string());
}

bool IsImageExtension(const std::string& extension) {
  static const std::array<const char*, 8> kExtensions = {".jpg", ".jpeg", ".png", ".bmp",
                                                          ".tif", ".tiff", ".webp", ".jpe"};
  return std::any_of(kExtensions.begin(), kExtensions.end(), [&](const char* e) { return extension == e; });
}

}  // namespace graspkit::formats
