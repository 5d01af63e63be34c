// SPDX-License-Identifier: MIT
#include "augment/photometric.h"

#include <cmath>
#include <functional>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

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

void ApplyLut(cv::Mat& image, const std::function<double(int)>& f) {
  cv::Mat lut(1, 256, CV_8U);
  for (int v = 0; v < 256; ++v) lut.at<uint8_t>(v) = cv::saturate_cast<uint8_t>(f(v));
  cv::LUT(image, lut, image);
}

}  // namespace

void GaussianBlur(cv::Mat& image, double sigma_px) {
  const int k = 2 * static_cast<int>(std::ceil(3 * sigma_px)) + 1;
  OnColour(image, [&](cv::Mat& m) { cv::GaussianBlur(m, m, cv::Size(k, k), sigma_px, sigma_px, cv::BORDER_REFLECT_101); });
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
  OnColour(image, [&](cv::Mat& m) { cv::filter2D(m, m, -1, kernel, {-1, -1}, 0, cv::BORDER_REFLECT_101); });
}

void AddGaussianNoise(cv::Mat& image, double stddev, bool per_channel, uint64_t seed) {
  OnColour(image, [&](cv::Mat& m) {
    cv::RNG rng(seed);
    cv::Mat noise(m.size(), CV_16SC(per_channel ? m.channels() : 1));
    rng.fill(noise, cv::RNG::NORMAL, 0, stddev);
    if (!per_channel && m.channels() > 1) {
      std::vector<cv::Mat> same(m.channels(), noise);
      cv::merge(same, noise);
    }
    cv::add(m, noise, m, cv::noArray(), CV_8U);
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
    cv::imencode(".jpg", m, bytes, {cv::IMWRITE_JPEG_QUALITY, quality});
    m = cv::imdecode(bytes, m.channels() == 1 ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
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
