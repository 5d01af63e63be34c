// SPDX-License-Identifier: MIT
// What formats/' libpng readers and writers share: libpng reports errors by longjmp, the
// message is kept in the context. The functions calling setjmp hold only trivially
// destructible locals of their own. Private to formats/ (it exposes libpng types).
#pragma once

#include <cstddef>
#include <string>

#include <png.h>

namespace graspkit::formats {

struct PngContext {
  char message[256] = "";
  const std::string* bytes = nullptr;  // reading
  size_t offset = 0;
  std::string* out = nullptr;  // writing
};

void PngOnError(png_structp png, png_const_charp message);
void PngOnWarning(png_structp png, png_const_charp message);
void PngReadBytes(png_structp png, png_bytep data, png_size_t length);
void PngWriteBytes(png_structp png, png_bytep data, png_size_t length);
void PngFlush(png_structp png);

}  // namespace graspkit::formats
