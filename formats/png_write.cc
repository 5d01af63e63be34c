// SPDX-License-Identifier: MIT
#include "formats/png_write.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "formats/png_support.h"

namespace graspkit::formats {

void PngOnError(png_structp png, png_const_charp message) {
  auto* context = static_cast<PngContext*>(png_get_error_ptr(png));
  std::snprintf(context->message, sizeof context->message, "%s", message);
  png_longjmp(png, 1);
}

void PngOnWarning(png_structp, png_const_charp) {}

void PngReadBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
  if (context->offset + length > context->bytes->size()) png_error(png, "the file ends early (truncated)");
  std::memcpy(data, context->bytes->data() + context->offset, length);
  context->offset += length;
}

void PngWriteBytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<PngContext*>(png_get_io_ptr(png))->out->append(reinterpret_cast<const char*>(data), length);
}

void PngFlush(png_structp) {}

namespace {

bool Encode(PngContext& context, const cv::Mat& image, const PngEncoding& encoding, std::vector<png_color>& colors,
            std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &context, PngOnError, PngOnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    std::snprintf(context.message, sizeof context.message, "out of memory");
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &context, PngWriteBytes, PngFlush);
  const bool colour = image.channels() == 3, sixteen = image.depth() == CV_16U;
  const int type = encoding.palette ? PNG_COLOR_TYPE_PALETTE : colour ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY;
  png_set_IHDR(png, info, image.cols, image.rows, sixteen ? 16 : 8, type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (encoding.palette) png_set_PLTE(png, info, colors.data(), static_cast<int>(colors.size()));
  if (encoding.fast) {
    // Sub predicts each sample from its left neighbour: it suits renderings and depth.
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_compression_level(png, 1);  // zlib's Z_BEST_SPEED
  }
  png_write_info(png, info);
  if (colour) png_set_bgr(png);
  if (sixteen) png_set_swap(png);  // PNG stores 16-bit samples big-endian
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Result<std::string> EncodePng(const cv::Mat& image, const PngEncoding& encoding) {
  const bool supported = image.type() == CV_8UC1 || (!encoding.palette && (image.type() == CV_8UC3 || image.type() == CV_16UC1));
  if (image.empty() || !supported)
    return Fail("EncodePng needs a non-empty 8-bit grey, 8-bit BGR or 16-bit grey image (8-bit indices with a palette)");
  std::string out;
  PngContext context;
  context.out = &out;
  std::vector<png_color> colors;
  if (encoding.palette)
    for (const auto& c : *encoding.palette) colors.push_back({c[0], c[1], c[2]});
  std::vector<png_bytep> rows(image.rows);
  for (int r = 0; r < image.rows; ++r) rows[r] = const_cast<png_bytep>(image.ptr<png_byte>(r));
  if (!Encode(context, image, encoding, colors, rows)) return Fail(std::string("cannot encode the PNG: ") + context.message);
  return out;
}

}  // namespace graspkit::formats
