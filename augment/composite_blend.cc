// SPDX-License-Identifier: MIT
#include "augment/composite_blend.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

namespace graspkit::augment {

namespace {

// dst = alpha * pixels + (1 - alpha) * dst, alpha CV_32F in [0, 1].
void Mix(cv::Mat& dst, const cv::Mat& pixels, const cv::Mat& alpha) {
  for (int y = 0; y < dst.rows; ++y) {
    const float* a = alpha.ptr<float>(y);
    const uint8_t* p = pixels.ptr<uint8_t>(y);
    uint8_t* d = dst.ptr<uint8_t>(y);
    for (int x = 0; x < dst.cols; ++x) {
      if (a[x] <= 0) continue;
      for (int c = 0; c < 3; ++c) {
        const int i = 3 * x + c;
        d[i] = cv::saturate_cast<uint8_t>(a[x] * p[i] + (1 - a[x]) * d[i]);
      }
    }
  }
}

// seamlessClone takes the guidance gradients only 3 px inside the mask it is given (it
// erodes the mask), and its outermost pixels are the boundary that shows the scene. The
// mask is grown by 4 px so the object's own edge, against its photo's surroundings,
// stays in the guidance field: the object keeps its extent and its contrast.
constexpr int kPoissonGrowth = 4;

}  // namespace

int BlendMargin(const EdgeOptions& edge) {
  switch (edge.mode) {
    case EdgeMode::kHard:
    case EdgeMode::kFeather: return 0;
    case EdgeMode::kBlur: return static_cast<int>(std::ceil(3 * edge.blur_sigma_px)) + 1;
    case EdgeMode::kPoisson: return kPoissonGrowth + 2;  // and seamlessClone's 1 px frame
  }
  return 0;
}

void BlendInto(cv::Mat& dst, const cv::Mat& pixels, const cv::Mat& bits, const EdgeOptions& edge) {
  switch (edge.mode) {
    case EdgeMode::kHard: pixels.copyTo(dst, bits); return;
    case EdgeMode::kFeather: {
      // Distance to the nearest pixel outside the mask (the frame counts as outside).
      cv::Mat padded, distance;
      cv::copyMakeBorder(bits, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
      cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
      cv::Mat alpha = distance(cv::Rect(1, 1, bits.cols, bits.rows)) / edge.feather_px;
      cv::min(alpha, 1.0, alpha);
      Mix(dst, pixels, alpha);
      return;
    }
    case EdgeMode::kBlur: {
      cv::Mat alpha;
      bits.convertTo(alpha, CV_32F);
      const int k = 2 * static_cast<int>(std::ceil(3 * edge.blur_sigma_px)) + 1;
      cv::GaussianBlur(alpha, alpha, cv::Size(k, k), edge.blur_sigma_px, edge.blur_sigma_px, cv::BORDER_REPLICATE);
      Mix(dst, pixels, alpha);
      return;
    }
    case EdgeMode::kPoisson: {
      cv::Mat grown;
      cv::dilate(bits, grown, cv::Mat(), {-1, -1}, kPoissonGrowth);
      grown *= 255;
      const cv::Rect extent = cv::boundingRect(grown);
      if (extent.empty()) return;
      if (extent.width < 3 || extent.height < 3) {
        pixels.copyTo(dst, bits);  // too thin to solve for
        return;
      }
      const cv::Point centre(extent.x + extent.width / 2, extent.y + extent.height / 2);
      cv::Mat out;
      cv::seamlessClone(pixels, dst, grown, centre, out, cv::NORMAL_CLONE);
      out.copyTo(dst);
      return;
    }
  }
}

}  // namespace graspkit::augment
