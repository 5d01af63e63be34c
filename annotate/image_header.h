// SPDX-License-Identifier: MIT
// Image size without decoding: reads a JPEG's SOF segment (and its EXIF orientation), a
// PNG's IHDR chunk or a BMP's info header, touching only the first bytes of the file.
// This is what keeps `graspkit lint` bounded by header reads, not by image decoding.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/error.h"

namespace graspkit::annotate {

enum class ImageType { kJpeg, kPng, kBmp };

struct ImageHeader {
  ImageType type = ImageType::kJpeg;
  int width = 0;   // as stored in the file (before any EXIF rotation)
  int height = 0;
  int channels = 0;
  // EXIF orientation tag (1..8; 1 = upright, also when absent). Orientations 5..8 turn
  // the picture a quarter: viewers and OpenCV's imread show it height x width.
  int exif_orientation = 1;
  int64_t file_bytes = -1;  // size of the file (ReadImageHeader) or of the bytes given
  // Hash of the first kPrefixBytes bytes (or all, when fewer): with file_bytes, a
  // fingerprint that tells most different files apart without reading them again.
  uint64_t prefix_hash = 0;
  static constexpr size_t kPrefixBytes = 4096;


  bool QuarterTurned() const { return exif_orientation >= 5 && exif_orientation <= 8; }
  int DisplayedWidth() const { return QuarterTurned() ? height : width; }
  int DisplayedHeight() const { return QuarterTurned() ? width : height; }
};

// Parses a header from the first bytes of a file. `bytes` must hold at least the whole
// header; for a JPEG with large APP segments before its SOF, a prefix may not suffice:
// then the error message starts with "truncated".
Result<ImageHeader> ParseImageHeader(const std::string& bytes, const std::string& path = {});

// Reads just enough of `path` to parse its header (seeking past large JPEG segments).
// Fails naming the path: missing file, unknown type, or a corrupt header.
Result<ImageHeader> ReadImageHeader(const std::filesystem::path& path);

const char* ImageTypeName(ImageType type);  // "jpeg", "png", "bmp"

}  // namespace graspkit::annotate
