// SPDX-License-Identifier: MIT
#include "formats/indexed_png.h"

#include <csetjmp>
#include <cstring>
#include <vector>

#include "core/files.h"
#include "formats/png_support.h"
#include "formats/png_write.h"

namespace graspkit::formats {

namespace {

// Decodes into `indices` (allocated here once the size is known); false with
// context.message on failure.
bool DecodeIndices(PngContext& context, cv::Mat& indices, std::vector<png_bytep>& rows) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &context, PngOnError, PngOnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    std::snprintf(context.message, sizeof context.message, "out of memory");
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &context, PngReadBytes);
  png_read_info(png, info);
  const int color = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
  if ((color != PNG_COLOR_TYPE_PALETTE && color != PNG_COLOR_TYPE_GRAY) || depth > 8)
    png_error(png, "not an 8-bit palette or greyscale PNG (class or instance indices expected)");
  if (depth < 8) png_set_packing(png);
  if (png_get_interlace_type(png, info) != PNG_INTERLACE_NONE) png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int width = static_cast<int>(png_get_image_width(png, info));
  const int height = static_cast<int>(png_get_image_height(png, info));
  indices.create(height, width, CV_8UC1);
  rows.resize(height);
  for (int y = 0; y < height; ++y) rows[y] = indices.ptr<png_byte>(y);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

const Palette& VocPalette() {
  static const Palette palette = [] {
    Palette p{};
    for (int i = 0; i < 256; ++i) {
      int c = i, r = 0, g = 0, b = 0;
      for (int bit = 7; bit >= 0; --bit, c >>= 3) {
        r |= ((c >> 0) & 1) << bit;
        g |= ((c >> 1) & 1) << bit;
        b |= ((c >> 2) & 1) << bit;
      }
      p[i] = {static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)};
    }
    return p;
  }();
  return palette;
}

Result<cv::Mat> ReadIndexedPng(const std::filesystem::path& path) {
  GRASPKIT_TRY(const std::string bytes, ReadFile(path));
  PngContext context;
  context.bytes = &bytes;
  cv::Mat indices;
  std::vector<png_bytep> rows;
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    return Fail("not a PNG file", path);
  if (!DecodeIndices(context, indices, rows)) return Fail(std::string("cannot read the PNG: ") + context.message, path);
  return indices;
}

Result<std::string> EncodeIndexedPng(const cv::Mat& indices, const Palette& palette) {
  if (indices.type() != CV_8UC1 || indices.empty()) return Fail("EncodeIndexedPng needs a non-empty CV_8UC1 image");
  PngEncoding encoding;
  encoding.palette = &palette;
  return EncodePng(indices, encoding);
}

}  // namespace graspkit::formats
