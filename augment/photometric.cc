// SPDX-License-Identifier: MIT
#include "augment/photometric.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/image_codecs.h"

namespace graspkit::augment {

namespace {

// Runs `op` on the colour channels (1 or 3) and puts an alpha channel back unchanged.
void OnColour(cv::Mat& image, const std::function<void(cv::Mat&)>& op) {
  GRASPKIT_CHECK(image.depth() == CV_8U, "photometric operations take 8-bit images");
  if (image.channels() != 4) {
    op(image);
    return;
  }
  std::vector<cv::Mat> planes;
  cv::split(image, planes);
  cv::Mat alpha = planes[3];
  planes.pop_back();
  cv::Mat colour;
  cv::merge(planes, colour);
  op(colour);
  cv::split(colour, planes);
  planes.push_back(alpha);
  cv::merge(planes, image);
}

// A small, fast, well-mixed generator whose output is the same everywhere.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

 private:
  uint64_t state_;
};

constexpr size_t kQuantiles = 4096;

// Standard normal quantiles at the midpoints (i + 0.5) / kQuantiles, by bisection on erfc.
const std::vector<float>& NormalQuantiles() {
  static const std::vector<float> table = [] {
    std::vector<float> q(kQuantiles);
    for (size_t i = 0; i < q.size(); ++i) {
      const double p = (i + 0.5) / q.size();
      double lo = -10, hi = 10;
      for (int k = 0; k < 40; ++k) {
        const double mid = (lo + hi) / 2;
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
      }
      q[i] = static_cast<float>((lo + hi) / 2);
    }
    return q;
  }();
  return table;
}

void ApplyLut(cv::Mat& image, const std::function<double(int)>& f) {
  cv::Mat lut(1, 256, CV_8U);
  for (int v = 0; v < 256; ++v) lut.at<uint8_t>(v) = cv::saturate_cast<uint8_t>(f(v));
  cv::LUT(image, lut, image);
}

}  // namespace

void GaussianBlur(cv::Mat& image, double sigma_px) {
  const int k = 2 * static_cast<int>(std::ceil(3 * sigma_px)) + 1;
  // Out of place: in place, OpenCV leaves its fast fixed-point path (10x slower).
  OnColour(image, [&](cv::Mat& m) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(k, k), sigma_px, sigma_px, cv::BORDER_REFLECT_101);
    m = out;
  });
}

void MotionBlur(cv::Mat& image, int length_px, double angle_rad) {
  if (length_px <= 1) return;
  const int size = length_px % 2 ? length_px : length_px + 1;
  cv::Mat kernel = cv::Mat::zeros(size, size, CV_32F);
  const double half = (length_px - 1) / 2.0, c = (size - 1) / 2.0;
  constexpr int kShift = 8;
  auto fixed = [](double v) { return static_cast<int>(std::lround(v * (1 << kShift))); };
  cv::line(kernel, {fixed(c - half * std::cos(angle_rad)), fixed(c - half * std::sin(angle_rad))},
           {fixed(c + half * std::cos(angle_rad)), fixed(c + half * std::sin(angle_rad))}, 1.0, 1, cv::LINE_AA, kShift);
  kernel /= cv::sum(kernel)[0];
  OnColour(image, [&](cv::Mat& m) {
    cv::Mat out;
    cv::filter2D(m, out, -1, kernel, {-1, -1}, 0, cv::BORDER_REFLECT_101);
    m = out;
  });
}

void AddGaussianNoise(cv::Mat& image, double stddev, bool per_channel, uint64_t seed) {
  OnColour(image, [&](cv::Mat& m) {
    // Each draw is 12 random bits looked up in a table of the normal distribution's 4096
    // quantiles (small enough to stay in the L1 cache): five draws per 64-bit number.
    const std::vector<float>& quantiles = NormalQuantiles();
    std::array<int16_t, kQuantiles> table;
    for (size_t i = 0; i < table.size(); ++i)
      table[i] = static_cast<int16_t>(std::clamp(std::lround(quantiles[i] * stddev), -255L, 255L));
    SplitMix64 random(seed);
    const int channels = m.channels();
    const int draws = per_channel ? m.cols * channels : m.cols;
    std::vector<int16_t> noise(static_cast<size_t>(m.cols * channels));
    for (int y = 0; y < m.rows; ++y) {
      for (int i = 0; i < draws;) {
        uint64_t bits = random.Next();
        for (int k = 0; k < 5 && i < draws; ++k, ++i, bits >>= 12) noise[i] = table[bits & (kQuantiles - 1)];
      }
      if (!per_channel) {
        for (int x = m.cols - 1; x >= 0; --x)
          for (int c = channels - 1; c >= 0; --c) noise[x * channels + c] = noise[x];
      }
      uint8_t* row = m.ptr<uint8_t>(y);
      for (size_t i = 0; i < noise.size(); ++i) row[i] = static_cast<uint8_t>(std::clamp(row[i] + noise[i], 0, 255));
    }
  });
}

void AdjustBrightnessContrast(cv::Mat& image, double brightness, double contrast) {
  OnColour(image, [&](cv::Mat& m) {
    const cv::Scalar means = cv::mean(m);
    double mean = 0;
    for (int i = 0; i < m.channels(); ++i) mean += means[i] / m.channels();
    ApplyLut(m, [&](int v) { return contrast * (v - mean) + mean + brightness * 255; });
  });
}

void AdjustGamma(cv::Mat& image, double gamma) {
  OnColour(image, [&](cv::Mat& m) { ApplyLut(m, [&](int v) { return 255 * std::pow(v / 255.0, gamma); }); });
}

void JitterHsv(cv::Mat& image, double hue_deg, double saturation, double value) {
  OnColour(image, [&](cv::Mat& m) {
    if (m.channels() == 1) {
      ApplyLut(m, [&](int v) { return v * value; });
      return;
    }
    cv::Mat hsv;
    cv::cvtColor(m, hsv, cv::COLOR_BGR2HSV);
    std::vector<cv::Mat> planes;
    cv::split(hsv, planes);
    // 8-bit hue is degrees / 2, in [0, 180).
    const int shift = static_cast<int>(std::lround(hue_deg / 2));
    ApplyLut(planes[0], [&](int v) { return ((v + shift) % 180 + 180) % 180; });
    ApplyLut(planes[1], [&](int v) { return v * saturation; });
    ApplyLut(planes[2], [&](int v) { return v * value; });
    cv::merge(planes, hsv);
    cv::cvtColor(hsv, m, cv::COLOR_HSV2BGR);
  });
}

void RecompressJpeg(cv::Mat& image, int quality) {
  OnColour(image, [&](cv::Mat& m) {
    std::vector<uint8_t> bytes;
    EncodeImage(".jpg", m, bytes, {cv::IMWRITE_JPEG_QUALITY, quality});
    m = DecodeImage(bytes, m.channels() == 1 ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
  });
}

void ToGrayscale(cv::Mat& image) {
  OnColour(image, [&](cv::Mat& m) {
    if (m.channels() == 1) return;
    cv::Mat grey;
    cv::cvtColor(m, grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(grey, m, cv::COLOR_GRAY2BGR);
  });
}

}  // namespace graspkit::augment
