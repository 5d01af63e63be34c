// SPDX-License-Identifier: MIT
// Image dimensions without decoding the pixels: PNG and BMP headers, JPEG frame headers
// (turned by the EXIF orientation, as labelling tools and OpenCV show the image); other
// formats are decoded with OpenCV.
#pragma once

#include <filesystem>
#include <string>

#include "core/error.h"

namespace graspkit::formats {

struct ImageSize {
  int width = 0;
  int height = 0;
  int channels = 0;
};

// Of an image file; fails naming the path when it is missing or not an image.
Result<ImageSize> ReadImageSize(const std::filesystem::path& path);
// Of image file bytes held in memory (`what` names them in the error).
Result<ImageSize> ImageSizeOf(const std::string& bytes, const std::string& what);

// Whether `extension` (lower case, with the dot) is an image file extension.
bool IsImageExtension(const std::string& extension);

}  // namespace graspkit::formats
