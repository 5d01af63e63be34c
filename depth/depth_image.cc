// SPDX-License-Identifier: MIT
#include "depth/depth_image.h"

#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include "core/files.h"
#include "core/image_codecs.h"
#include "formats/png_write.h"

namespace graspkit::depth {

Result<DepthEncoding> ParseDepthEncoding(const std::string& name) {
  if (name == "png16-mm") return DepthEncoding::kMillimetrePng16;
  if (name == "tiff32-m") return DepthEncoding::kMetreFloatTiff;
  return Fail("depth encoding must be png16-mm or tiff32-m, not '" + name + "'");
}

const char* DepthEncodingName(DepthEncoding encoding) {
  return encoding == DepthEncoding::kMillimetrePng16 ? "png16-mm" : "tiff32-m";
}

const char* DepthExtension(DepthEncoding encoding) {
  return encoding == DepthEncoding::kMillimetrePng16 ? ".png" : ".tiff";
}

Result<cv::Mat> ReadDepth(const std::filesystem::path& path, double metres_per_unit) {
  auto bytes = ReadFile(path);
  if (!bytes) return Fail(bytes.error());
  const cv::Mat raw = DecodeImage(cv::Mat(1, static_cast<int>(bytes->size()), CV_8U, bytes->data()),
                                  cv::IMREAD_ANYDEPTH | cv::IMREAD_UNCHANGED);
  if (raw.empty()) return Fail("not a readable image", path);
  if (raw.channels() != 1) {
    return Fail("a depth image has one channel; this one has " + std::to_string(raw.channels()), path);
  }
  cv::Mat metres(raw.size(), CV_32F);
  if (raw.depth() == CV_16U) {
    raw.convertTo(metres, CV_32F, metres_per_unit);
  } else if (raw.depth() == CV_32F) {
    raw.copyTo(metres);
  } else if (raw.depth() == CV_64F) {
    raw.convertTo(metres, CV_32F);
  } else {
    return Fail("a depth image is 16-bit (millimetres) or 32-bit float (metres); this one is 8-bit", path);
  }
  for (int r = 0; r < metres.rows; ++r) {
    float* row = metres.ptr<float>(r);
    for (int c = 0; c < metres.cols; ++c) {
      if (!std::isfinite(row[c]) || row[c] <= 0) row[c] = 0;
    }
  }
  return metres;
}

Result<std::vector<unsigned char>> EncodeDepth(const cv::Mat& metres, DepthEncoding encoding) {
  std::vector<unsigned char> bytes;
  if (encoding == DepthEncoding::kMetreFloatTiff) {
    if (!EncodeImage(".tiff", metres, bytes)) return Fail("could not encode a float TIFF depth image");
    return bytes;
  }
  cv::Mat mm(metres.size(), CV_16U);
  for (int r = 0; r < metres.rows; ++r) {
    const float* in = metres.ptr<float>(r);
    uint16_t* out = mm.ptr<uint16_t>(r);
    for (int c = 0; c < metres.cols; ++c) {
      const double v = std::floor(static_cast<double>(in[c]) * 1000.0 + 0.5);  // nearest millimetre
      out[c] = (v > 0 && v <= 65535) ? static_cast<uint16_t>(v) : 0;
    }
  }
  GRASPKIT_TRY(std::string png, formats::EncodePng(mm, {nullptr, true}));
  return std::vector<unsigned char>(png.begin(), png.end());
}

}  // namespace graspkit::depth
