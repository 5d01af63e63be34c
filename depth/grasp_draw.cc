// SPDX-License-Identifier: MIT
#include "depth/grasp_draw.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace graspkit::depth {

namespace {

// OpenCV draws integer pixel indices; graspkit's pixel (x, y) is inside pixel (floor x, floor y).
cv::Point ToCv(const Eigen::Vector2d& p, int shift) {
  const double scale = 1 << shift;
  return cv::Point(static_cast<int>(std::lround((p.x() - 0.5) * scale)), static_cast<int>(std::lround((p.y() - 0.5) * scale)));
}

}  // namespace

void DrawGrasps(cv::Mat& bgr, const std::vector<DrawnGrasp>& grasps) {
  constexpr int kShift = 4;
  for (const DrawnGrasp& g : grasps) {
    const cv::Scalar colour = g.reachable ? cv::Scalar(40, 220, 40) : cv::Scalar(40, 40, 230);
    const Eigen::Vector2d across = g.jaw_a - g.jaw_b;
    Eigen::Vector2d along(-across.y(), across.x());
    along = along.norm() > 0 ? along.normalized() * 6.0 : Eigen::Vector2d(6, 0);
    // The two jaws, short bars along the object at either end of the opening.
    for (const Eigen::Vector2d& jaw : {g.jaw_a, g.jaw_b})
      cv::line(bgr, ToCv(jaw - along, kShift), ToCv(jaw + along, kShift), colour, 3, cv::LINE_AA, kShift);
    cv::line(bgr, ToCv(g.jaw_a, kShift), ToCv(g.jaw_b, kShift), colour, 1, cv::LINE_AA, kShift);
    cv::circle(bgr, ToCv(g.pixel, kShift), 4 << kShift, cv::Scalar(0, 255, 255), 2, cv::LINE_AA, kShift);
  }
  // Labels last, each moved down until it overlaps no earlier one (stacked objects share a place).
  std::vector<cv::Rect> placed;
  for (const DrawnGrasp& g : grasps) {
    const std::string text = (g.order > 0 ? std::to_string(g.order) + " " : std::string()) + g.label;
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
    cv::Point at(static_cast<int>(g.pixel.x()) + 8, static_cast<int>(g.pixel.y()) - 8);
    for (int tries = 0; tries < 6; ++tries) {
      const cv::Rect box(at.x, at.y - size.height, size.width, size.height + baseline);
      bool clear = true;
      for (const cv::Rect& r : placed) clear &= (box & r).area() == 0;
      if (clear) break;
      at.y += size.height + baseline + 2;
    }
    placed.emplace_back(at.x, at.y - size.height, size.width, size.height + baseline);
    cv::putText(bgr, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(bgr, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
}

cv::Mat DepthPicture(const cv::Mat& depth) {
  double lo = INFINITY, hi = 0;
  for (int r = 0; r < depth.rows; ++r) {
    const float* z = depth.ptr<float>(r);
    for (int c = 0; c < depth.cols; ++c)
      if (z[c] > 0) lo = std::min(lo, static_cast<double>(z[c])), hi = std::max(hi, static_cast<double>(z[c]));
  }
  cv::Mat grey(depth.size(), CV_8U, cv::Scalar(0));
  if (hi > lo) {
    for (int r = 0; r < depth.rows; ++r) {
      const float* z = depth.ptr<float>(r);
      uchar* g = grey.ptr<uchar>(r);
      for (int c = 0; c < depth.cols; ++c)
        if (z[c] > 0) g[c] = static_cast<uchar>(40 + 215 * (hi - z[c]) / (hi - lo));
    }
  }
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

}  // namespace graspkit::depth
