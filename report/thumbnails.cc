// SPDX-License-Identifier: MIT
#include "report/thumbnails.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "core/image_codecs.h"

namespace graspkit::report {

HtmlPage::Picture Thumbnail(const cv::Mat& image, int max_side_px, int quality, std::string caption) {
  cv::Mat small = image;
  const int longer = std::max(image.cols, image.rows);
  if (longer > max_side_px) {
    const double scale = double(max_side_px) / longer;
    cv::resize(image, small, cv::Size(std::max(1, int(image.cols * scale + 0.5)), std::max(1, int(image.rows * scale + 0.5))),
               0, 0, cv::INTER_AREA);
  }
  std::vector<uchar> bytes;
  EncodeImage(".jpg", small, bytes, {cv::IMWRITE_JPEG_QUALITY, quality});
  HtmlPage::Picture p;
  p.jpeg.assign(bytes.begin(), bytes.end());
  p.caption = std::move(caption);
  p.width = small.cols;
  p.height = small.rows;
  return p;
}

cv::Mat SideBySide(const cv::Mat& left, const cv::Mat& right) {
  const int height = std::max(left.rows, right.rows), gap = std::max(4, height / 100);
  auto to_height = [height](const cv::Mat& m) {
    if (m.rows == height) return m;
    cv::Mat out;
    cv::resize(m, out, cv::Size(std::max(1, m.cols * height / std::max(m.rows, 1)), height), 0, 0, cv::INTER_LINEAR);
    return out;
  };
  const cv::Mat a = to_height(left), b = to_height(right);
  cv::Mat out(height, a.cols + gap + b.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  a.copyTo(out(cv::Rect(0, 0, a.cols, height)));
  b.copyTo(out(cv::Rect(a.cols + gap, 0, b.cols, height)));
  return out;
}

}  // namespace graspkit::report
