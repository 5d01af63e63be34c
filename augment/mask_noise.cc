// SPDX-License-Identifier: MIT
#include "augment/mask_noise.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace graspkit::augment {

namespace {

void ErodeOrDilate(cv::Mat& bits, int px) {
  if (px == 0) return;
  const int r = std::abs(px);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1});
  if (px > 0) {
    cv::dilate(bits, bits, kernel);
  } else {
    cv::erode(bits, bits, kernel, {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
  }
}

// The boundary moves by a smooth field of standard deviation `sigma`: a pixel is inside
// when its signed distance to the boundary plus the field is positive.
void JitterBoundary(cv::Mat& bits, double sigma, double scale, RandomStream& rng) {
  if (sigma <= 0 || cv::countNonZero(bits) == 0) return;
  cv::Mat inside, outside;
  cv::distanceTransform(bits, inside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(bits == 0, outside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const cv::Size grid(static_cast<int>(std::ceil(bits.cols / scale)) + 2, static_cast<int>(std::ceil(bits.rows / scale)) + 2);
  cv::Mat coarse(grid, CV_32F), field;
  cv::RNG cv_rng(rng.Next());
  cv_rng.fill(coarse, cv::RNG::NORMAL, 0, sigma);
  cv::resize(coarse, field, bits.size(), 0, 0, cv::INTER_CUBIC);
  const cv::Mat moved = (inside - outside + field) > 0;
  bits = moved & 1;
}

void PunchHoles(cv::Mat& bits, int count, const Range& radius, RandomStream& rng) {
  if (count <= 0) return;
  std::vector<cv::Point> on;
  cv::findNonZero(bits, on);
  for (int i = 0; i < count && !on.empty(); ++i) {
    const cv::Point at = on[static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(on.size()) - 1))];
    cv::circle(bits, at, static_cast<int>(std::lround(rng.Uniform(radius.lo, radius.hi))), 0, cv::FILLED);
  }
}

}  // namespace

void DisturbMask(cv::Mat& bits, const MaskNoise& noise, RandomStream& rng) {
  if (!rng.Bernoulli(noise.p)) return;
  ErodeOrDilate(bits, static_cast<int>(rng.UniformInt(static_cast<int64_t>(noise.erode_dilate_px.lo),
                                                      static_cast<int64_t>(noise.erode_dilate_px.hi))));
  JitterBoundary(bits, noise.boundary_jitter_px, noise.boundary_jitter_scale_px, rng);
  PunchHoles(bits, static_cast<int>(rng.UniformInt(static_cast<int64_t>(noise.holes.lo), static_cast<int64_t>(noise.holes.hi))),
             noise.hole_radius_px, rng);
}

}  // namespace graspkit::augment
