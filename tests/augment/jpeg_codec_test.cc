// SPDX-License-Identifier: MIT
// The direct libjpeg-turbo codec gives exactly what OpenCV's imdecode / imencode give.
#include "augment/jpeg_codec.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace graspkit::augment {
namespace {

cv::Mat Picture(int channels) {
  cv::Mat image(123, 157, CV_8UC3);
  cv::randu(image, 0, 255);
  cv::GaussianBlur(image, image, cv::Size(7, 7), 2);  // some structure for the DCT
  cv::circle(image, {60, 50}, 30, cv::Scalar(20, 200, 90), -1);
  if (channels == 1) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  return image;
}

std::string OpenCvJpeg(const cv::Mat& image, int quality) {
  std::vector<uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, quality}));
  return std::string(bytes.begin(), bytes.end());
}

TEST(JpegCodec, EncodesTheBytesOpenCvEncodes) {
  for (int channels : {3, 1}) {
    for (int quality : {95, 75, 30}) {
      const cv::Mat image = Picture(channels);
      const std::optional<std::string> ours = EncodeJpeg(image, quality);
      ASSERT_TRUE(ours);
      EXPECT_EQ(*ours, OpenCvJpeg(image, quality)) << channels << " channels, quality " << quality;
    }
  }
  // A view into a larger image (rows not contiguous) encodes the same as its copy.
  const cv::Mat big = Picture(3);
  const cv::Mat roi = big(cv::Rect(10, 7, 100, 90));
  EXPECT_EQ(*EncodeJpeg(roi, 90), OpenCvJpeg(roi.clone(), 90));
}

TEST(JpegCodec, DecodesThePixelsOpenCvDecodes) {
  for (int channels : {3, 1}) {
    const std::string bytes = OpenCvJpeg(Picture(channels), 90);
    const std::optional<cv::Mat> ours = DecodeJpeg(bytes);
    ASSERT_TRUE(ours);
    const cv::Mat theirs =
        cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(ours->type(), theirs.type());
    ASSERT_EQ(ours->size(), theirs.size());
    EXPECT_EQ(cv::norm(*ours, theirs, cv::NORM_INF), 0);
  }
}

TEST(JpegCodec, RefusesWhatItCannotHandle) {
  EXPECT_FALSE(IsJpeg("\x89PNG"));
  EXPECT_FALSE(DecodeJpeg("not a jpeg"));
  const std::string bytes = OpenCvJpeg(Picture(3), 90);
  EXPECT_FALSE(DecodeJpeg(bytes.substr(0, 40)));  // truncated inside the headers
  EXPECT_FALSE(EncodeJpeg(cv::Mat(4, 4, CV_8UC4, cv::Scalar(1, 2, 3, 4)), 90));
  EXPECT_FALSE(EncodeJpeg(cv::Mat(4, 4, CV_16UC3), 90));
  EXPECT_FALSE(EncodeJpeg(cv::Mat(), 90));
}

}  // namespace
}  // namespace graspkit::augment
