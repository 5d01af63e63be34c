// SPDX-License-Identifier: MIT
#include "augment/jpeg_codec.h"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <jpeglib.h>

#include "core/image_codecs.h"

namespace graspkit::augment {

namespace {

// libjpeg reports errors by calling error_exit, which must not return: it longjmps back.
// The functions that call setjmp keep only trivially destructible locals of their own.
struct ErrorManager {
  jpeg_error_mgr base;
  jmp_buf jump;
};

void OnError(j_common_ptr info) { std::longjmp(reinterpret_cast<ErrorManager*>(info->err)->jump, 1); }
void OnMessage(j_common_ptr) {}

// libjpeg's error manager with errors jumping back to `error.jump` and messages silenced.
jpeg_error_mgr* QuietErrors(ErrorManager& error) {
  jpeg_error_mgr* base = jpeg_std_error(&error.base);
  error.base.error_exit = OnError;
  error.base.output_message = OnMessage;
  return base;
}

bool DecodeInto(std::string_view bytes, cv::Mat& out, std::vector<JSAMPROW>& rows) {
  jpeg_decompress_struct info;
  ErrorManager error;
  info.err = QuietErrors(error);
  if (setjmp(error.jump)) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&info, TRUE);
  // CMYK, and images over the pixel limit (OpenCV's decoder, tried next, refuses those
  // from their header and says why).
  if (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK ||
      size_t{info.image_width} * info.image_height > MaxImagePixels()) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  const bool grey = info.num_components == 1;
  info.out_color_space = grey ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_start_decompress(&info);
  out.create(static_cast<int>(info.output_height), static_cast<int>(info.output_width), grey ? CV_8UC1 : CV_8UC3);
  rows.resize(info.output_height);
  for (int y = 0; y < out.rows; ++y) rows[y] = out.ptr<JSAMPLE>(y);
  while (info.output_scanline < info.output_height)
    jpeg_read_scanlines(&info, rows.data() + info.output_scanline, info.output_height - info.output_scanline);
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

bool EncodeInto(const cv::Mat& image, int quality, unsigned char*& buffer, unsigned long& size,
                std::vector<JSAMPROW>& rows) {
  jpeg_compress_struct info;
  ErrorManager error;
  info.err = QuietErrors(error);
  if (setjmp(error.jump)) {
    jpeg_destroy_compress(&info);
    return false;
  }
  jpeg_create_compress(&info);
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = static_cast<JDIMENSION>(image.cols);
  info.image_height = static_cast<JDIMENSION>(image.rows);
  const bool grey = image.channels() == 1;
  info.input_components = grey ? 1 : 3;
  info.in_color_space = grey ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, quality, TRUE);
  jpeg_start_compress(&info, TRUE);
  rows.resize(image.rows);
  for (int y = 0; y < image.rows; ++y) rows[y] = const_cast<JSAMPLE*>(image.ptr<JSAMPLE>(y));
  while (info.next_scanline < info.image_height)
    jpeg_write_scanlines(&info, rows.data() + info.next_scanline, info.image_height - info.next_scanline);
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  return true;
}

}  // namespace

bool IsJpeg(std::string_view bytes) {
  return bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
         static_cast<unsigned char>(bytes[1]) == 0xD8 && static_cast<unsigned char>(bytes[2]) == 0xFF;
}

std::optional<cv::Mat> DecodeJpeg(std::string_view bytes) {
  cv::Mat out;
  std::vector<JSAMPROW> rows;
  if (!IsJpeg(bytes) || !DecodeInto(bytes, out, rows)) return std::nullopt;
  return out;
}

std::optional<std::string> EncodeJpeg(const cv::Mat& image, int quality) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) return std::nullopt;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  std::vector<JSAMPROW> rows;
  const bool ok = EncodeInto(image, quality, buffer, size, rows);
  // (No optional filled in a branch: GCC 12 at -O1 takes that for uninitialised.)
  std::string out = ok ? std::string(reinterpret_cast<const char*>(buffer), size) : std::string();
  std::free(buffer);
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace graspkit::augment
