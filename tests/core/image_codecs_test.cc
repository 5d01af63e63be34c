// SPDX-License-Identifier: MIT
// core/image_codecs: OpenCV's codecs opened on first use behave as OpenCV's own calls.
#include "core/image_codecs.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

cv::Mat Pattern() {
  cv::Mat image(5, 7, CV_8UC3);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(x * 30, y * 50, (x * y * 7) % 256);
  return image;
}

bool Same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(ImageCodecs, OpenOnFirstUseAndRoundTripLosslessly) {
  EXPECT_FALSE(ImageCodecsLoaded());
  const cv::Mat image = Pattern();
  std::vector<uchar> png;
  ASSERT_TRUE(EncodeImage(".png", image, png));
  EXPECT_TRUE(ImageCodecsLoaded());
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');
  EXPECT_TRUE(Same(DecodeImage(png, cv::IMREAD_UNCHANGED), image));

  testing::TempDir dir;
  const std::string file = (dir / "pattern.png").string();
  ASSERT_TRUE(WriteImage(file, image));
  EXPECT_TRUE(Same(ReadImage(file, cv::IMREAD_UNCHANGED), image));
  EXPECT_EQ(ReadImage(file, cv::IMREAD_GRAYSCALE).channels(), 1);
}

TEST(ImageCodecs, FailuresAreEmptyResultsAsInOpenCV) {
  EXPECT_TRUE(ReadImage("/nonexistent/graspkit/none.png").empty());
  const std::vector<uchar> garbage = {1, 2, 3, 4, 5};
  EXPECT_TRUE(DecodeImage(garbage, cv::IMREAD_COLOR).empty());
  // OpenCV's imdecode throws on an empty buffer (an empty image file): empty here too.
  EXPECT_TRUE(DecodeImage(std::vector<uchar>{}, cv::IMREAD_COLOR).empty());
  EXPECT_TRUE(DecodeImage(cv::Mat(), cv::IMREAD_UNCHANGED).empty());
  std::vector<int> quality = {cv::IMWRITE_JPEG_QUALITY, 90};
  std::vector<uchar> jpeg;
  ASSERT_TRUE(EncodeImage(".jpg", Pattern(), jpeg, quality));
  EXPECT_EQ(jpeg[0], 0xFF);
  EXPECT_EQ(DecodeImage(jpeg, cv::IMREAD_COLOR).size(), cv::Size(7, 5));
}

TEST(ImageCodecs, AnUncompressedBmpShorterThanItsHeaderClaimsIsRefusedBeforeDecoding) {
  // Found by fuzz/array_files: a 50-byte BMP claiming 25,957 x 12,544 pixels had OpenCV
  // allocate 977 MB before it read a row.
  std::vector<uchar> bmp;
  ASSERT_TRUE(EncodeImage(".bmp", Pattern(), bmp));
  EXPECT_EQ(DecodeImage(bmp, cv::IMREAD_COLOR).size(), cv::Size(7, 5));
  const std::vector<uchar> cut(bmp.begin(), bmp.end() - 1);
  EXPECT_TRUE(DecodeImage(cut, cv::IMREAD_COLOR).empty());
  EXPECT_EQ(LastImageFailure(), fmt::format("truncated: its header claims 7 x 5 pixels ({} bytes), the file holds {}",
                                            bmp.size(), cut.size()));
  testing::TempDir dir;
  testing::WriteText(dir / "cut.bmp", std::string(cut.begin(), cut.end()));
  EXPECT_TRUE(ReadImage((dir / "cut.bmp").string()).empty());
  EXPECT_NE(LastImageFailure().find("truncated"), std::string::npos);
}

}  // namespace
}  // namespace graspkit
