// SPDX-License-Identifier: MIT
#include "depth/png_writer.h"

#include <csetjmp>
#include <cstdio>
#include <vector>

#include <png.h>

namespace graspkit::depth {

namespace {

struct Context {
  std::string* out = nullptr;
  char message[200] = {};
};

void OnError(png_structp png, png_const_charp message) {
  auto* context = static_cast<Context*>(png_get_error_ptr(png));
  std::snprintf(context->message, sizeof context->message, "%s", message);
  png_longjmp(png, 1);
}
void OnWarning(png_structp, png_const_charp) {}
void Write(png_structp png, png_bytep data, png_size_t size) {
  static_cast<Context*>(png_get_io_ptr(png))->out->append(reinterpret_cast<const char*>(data), size);
}
void Flush(png_structp) {}

bool Encode(Context& context, const cv::Mat& image, std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &context, OnError, OnWarning);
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
  png_set_write_fn(png, &context, Write, Flush);
  const bool colour = image.channels() == 3, sixteen = image.depth() == CV_16U;
  png_set_IHDR(png, info, image.cols, image.rows, sixteen ? 16 : 8, colour ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // One filter for every row: Sub predicts each sample from its left neighbour, which
  // suits smooth renderings and depth; zlib level 1.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, 1);  // zlib's Z_BEST_SPEED
  png_write_info(png, info);
  if (colour) png_set_bgr(png);
  if (sixteen) png_set_swap(png);  // PNG stores 16-bit samples big-endian
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Result<std::string> EncodePngFast(const cv::Mat& image) {
  if (image.empty() || !(image.type() == CV_8UC1 || image.type() == CV_8UC3 || image.type() == CV_16UC1))
    return Fail("EncodePngFast needs a non-empty 8-bit grey, 8-bit BGR or 16-bit grey image");
  std::string out;
  Context context;
  context.out = &out;
  std::vector<png_bytep> rows(image.rows);
  for (int r = 0; r < image.rows; ++r) rows[r] = const_cast<png_bytep>(image.ptr<png_byte>(r));
  if (!Encode(context, image, rows)) return Fail(std::string("cannot encode the PNG: ") + context.message);
  return out;
}

}  // namespace graspkit::depth
