// SPDX-License-Identifier: MIT
#include "augment/photometric.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace graspkit::augment {
namespace {

cv::Mat Checkerboard() {
  cv::Mat image(64, 64, CV_8UC3);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) image.at<cv::Vec3b>(y, x) = ((x / 8 + y / 8) % 2) ? cv::Vec3b(200, 150, 100) : cv::Vec3b(40, 60, 80);
  return image;
}

double Spread(const cv::Mat& image) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  return stddev[0];
}

TEST(Photometric, BlursSmoothEdges) {
  cv::Mat a = Checkerboard(), b = Checkerboard();
  GaussianBlur(a, 2.0);
  MotionBlur(b, 9, 0.3);
  EXPECT_LT(Spread(a), Spread(Checkerboard()) * 0.9);
  EXPECT_LT(Spread(b), Spread(Checkerboard()) * 0.95);
}

TEST(Photometric, NoiseHasTheRequestedSpreadAndIsFixedByItsSeed) {
  cv::Mat flat(200, 200, CV_8UC3, cv::Scalar::all(128)), again = flat.clone(), other = flat.clone();
  AddGaussianNoise(flat, 6, /*per_channel=*/true, 42);
  AddGaussianNoise(again, 6, /*per_channel=*/true, 42);
  AddGaussianNoise(other, 6, /*per_channel=*/true, 43);
  EXPECT_NEAR(Spread(flat), 6, 0.3);
  EXPECT_EQ(cv::norm(flat, again, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(flat, other, cv::NORM_INF), 0);
  cv::Mat grey_noise(50, 50, CV_8UC3, cv::Scalar::all(128));
  AddGaussianNoise(grey_noise, 6, /*per_channel=*/false, 1);
  cv::Mat planes[3];
  cv::split(grey_noise, planes);
  EXPECT_EQ(cv::norm(planes[0], planes[2], cv::NORM_INF), 0);
}

TEST(Photometric, BrightnessContrastAndGammaMapIntensities) {
  cv::Mat image(4, 4, CV_8UC1, cv::Scalar(100));
  AdjustBrightnessContrast(image, 0.2, 1.0);
  EXPECT_EQ(image.at<uint8_t>(0, 0), 151);  // 100 + 0.2 * 255
  cv::Mat two(1, 2, CV_8UC1);
  two.at<uint8_t>(0) = 50, two.at<uint8_t>(1) = 150;  // mean 100
  AdjustBrightnessContrast(two, 0, 2.0);
  EXPECT_EQ(two.at<uint8_t>(0), 0);
  EXPECT_EQ(two.at<uint8_t>(1), 200);
  cv::Mat g(1, 1, CV_8UC1, cv::Scalar(64));
  AdjustGamma(g, 2.0);
  EXPECT_EQ(g.at<uint8_t>(0), 16);  // 255 * (64/255)^2 = 16.06
}

TEST(Photometric, HueShiftTurnsTheColourWheel) {
  cv::Mat red(2, 2, CV_8UC3, cv::Scalar(0, 0, 255));
  JitterHsv(red, 120, 1, 1);  // red + 120 degrees = green
  const cv::Vec3b px = red.at<cv::Vec3b>(0, 0);
  EXPECT_EQ(px, cv::Vec3b(0, 255, 0));
}

TEST(Photometric, GreyscaleAndJpegKeepTheShapeAndTheAlpha) {
  cv::Mat bgra(32, 32, CV_8UC4, cv::Scalar(10, 120, 240, 77));
  ToGrayscale(bgra);
  ASSERT_EQ(bgra.channels(), 4);
  const cv::Vec4b px = bgra.at<cv::Vec4b>(3, 3);
  EXPECT_EQ(px[0], px[1]);
  EXPECT_EQ(px[1], px[2]);
  EXPECT_EQ(px[3], 77);
  cv::Mat image = Checkerboard();
  RecompressJpeg(image, 20);
  EXPECT_EQ(image.size(), cv::Size(64, 64));
  EXPECT_GT(cv::norm(image, Checkerboard(), cv::NORM_INF), 0);
  EXPECT_LT(cv::norm(image, Checkerboard(), cv::NORM_L1) / image.total(), 40);
}

}  // namespace
}  // namespace graspkit::augment
