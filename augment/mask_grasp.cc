// SPDX-License-Identifier: MIT
#include "augment/mask_grasp.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "core/angle_conventions.h"

namespace graspkit::augment {

namespace {

// From the area, centroid sums and central second moments of the pixel centres.
std::optional<MomentGrasp> GraspFromMoments(double m00, double m10, double m01, double mu20, double mu11, double mu02,
                                            Point origin) {
  if (m00 <= 0) return std::nullopt;
  // Variances of the pixel squares: those of their centres plus 1/12 (a unit square's own).
  const double xx = mu20 / m00 + 1.0 / 12, yy = mu02 / m00 + 1.0 / 12, xy = mu11 / m00;
  const double spread = std::sqrt((xx - yy) * (xx - yy) + 4 * xy * xy);
  const double major = (xx + yy + spread) / 2, minor = std::max((xx + yy - spread) / 2, 0.0);
  // In the y-down pixel frame atan2 measures clockwise on screen.
  const double major_angle = 0.5 * std::atan2(2 * xy, xx - yy);
  MomentGrasp out;
  out.grasp = CanonicalGrasp({origin.x + m10 / m00 + 0.5, origin.y + m01 / m00 + 0.5, std::sqrt(12 * minor), 0,
                              major_angle + std::numbers::pi / 2});
  out.elongation = minor > 0 ? std::sqrt(major / minor) : INFINITY;
  return out;
}

}  // namespace

std::optional<MomentGrasp> GraspFromMask(const cv::Mat& bits, Point origin) {
  const cv::Moments m = cv::moments(bits, /*binaryImage=*/true);
  return GraspFromMoments(m.m00, m.m10, m.m01, m.mu20, m.mu11, m.mu02, origin);
}

std::vector<std::optional<MomentGrasp>> GraspsFromLabels(const cv::Mat& labels, int count) {
  // Integer sums per label value in one pass over the image (exact up to 2^63).
  struct Sums {
    int64_t n = 0, x = 0, y = 0, xx = 0, xy = 0, yy = 0;
  };
  std::vector<Sums> sums(count + 1);
  auto add = [&](int x, int y, int v) {
    if (v == 0 || v > count) return;
    Sums& s = sums[v];
    ++s.n;
    s.x += x;
    s.y += y;
    s.xx += int64_t{x} * x;
    s.xy += int64_t{x} * y;
    s.yy += int64_t{y} * y;
  };
  for (int y = 0; y < labels.rows; ++y) {
    const uint8_t* row = labels.ptr<uint8_t>(y);
    int x = 0;
    for (; x + 8 <= labels.cols; x += 8) {  // most of a frame is background: eight pixels a test
      uint64_t word;
      std::memcpy(&word, row + x, 8);
      if (word == 0) continue;
      for (int k = 0; k < 8; ++k) add(x + k, y, row[x + k]);
    }
    for (; x < labels.cols; ++x) add(x, y, row[x]);
  }
  std::vector<std::optional<MomentGrasp>> out(count + 1);
  for (int v = 1; v <= count; ++v) {
    const Sums& s = sums[v];
    if (s.n == 0) continue;
    const double n = static_cast<double>(s.n), cx = s.x / n, cy = s.y / n;
    out[v] = GraspFromMoments(n, static_cast<double>(s.x), static_cast<double>(s.y), s.xx - cx * s.x, s.xy - cx * s.y,
                              s.yy - cy * s.y, {0, 0});
  }
  return out;
}

}  // namespace graspkit::augment
