// SPDX-License-Identifier: MIT
#include "annotate/contact_sheet.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace graspkit::annotate {

cv::Mat FitIntoSquare(const cv::Mat& image, int tile_px) {
  if (image.empty()) return image;
  const double scale = std::min(static_cast<double>(tile_px) / image.cols, static_cast<double>(tile_px) / image.rows);
  const int w = std::max(1, static_cast<int>(std::lround(image.cols * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(image.rows * scale)));
  if (w == image.cols && h == image.rows) return image;
  cv::Mat scaled;
  cv::resize(image, scaled, {w, h}, 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  return scaled;
}

cv::Mat ContactSheet(const std::vector<cv::Mat>& images, const std::vector<std::string>& captions, int tile_px) {
  GRASPKIT_CHECK(tile_px >= 32, "tile_px must be >= 32");
  GRASPKIT_CHECK(captions.empty() || captions.size() == images.size(), "one caption per image");
  const int n = static_cast<int>(images.size());
  const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
  const int rows = std::max(1, (n + columns - 1) / columns);
  const int caption_px = captions.empty() ? 0 : 22;
  const int gap = 4;
  const int cell_w = tile_px + gap, cell_h = tile_px + caption_px + gap;
  cv::Mat sheet(rows * cell_h + gap, columns * cell_w + gap, CV_8UC3, cv::Scalar(24, 24, 24));
  for (int i = 0; i < n; ++i) {
    const cv::Mat& image = images[i];
    const int x = gap + (i % columns) * cell_w, y = gap + (i / columns) * cell_h;
    cv::Mat tile = sheet(cv::Rect(x, y, tile_px, tile_px));
    tile.setTo(cv::Scalar(48, 48, 48));
    if (!image.empty()) {
      const cv::Mat scaled = FitIntoSquare(image, tile_px);
      scaled.copyTo(tile(cv::Rect((tile_px - scaled.cols) / 2, (tile_px - scaled.rows) / 2, scaled.cols, scaled.rows)));
    }
    if (!captions.empty()) {
      std::string text = captions[i];
      const double font = 0.45;
      int baseline = 0;
      while (text.size() > 4 && cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline).width > tile_px)
        text = text.substr(0, text.size() - 4) + "..";
      cv::putText(sheet, text, {x, y + tile_px + 16}, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(230, 230, 230), 1,
                  cv::LINE_AA);
    }
  }
  return sheet;
}

}  // namespace graspkit::annotate
