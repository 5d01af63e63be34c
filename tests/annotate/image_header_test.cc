// SPDX-License-Identifier: MIT
#include "annotate/image_header.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/annotate/fixture_images.h"
#include "tests/kit/test_kit.h"

namespace graspkit::annotate {
namespace {

using testing::TempDir;
using testing::WriteText;

TEST(ImageHeader, JpegSizeAndChannels) {
  const std::string jpeg = test::EncodedImage(".jpg", 64, 48, 3);
  auto header = ParseImageHeader(jpeg);
  ASSERT_TRUE(header) << header.error().ToString();
  EXPECT_EQ(header->type, ImageType::kJpeg);
  EXPECT_EQ(header->width, 64);
  EXPECT_EQ(header->height, 48);
  EXPECT_EQ(header->channels, 3);
  EXPECT_EQ(header->exif_orientation, 1);
}

TEST(ImageHeader, GreyJpegHasOneChannel) {
  auto header = ParseImageHeader(test::EncodedImage(".jpg", 10, 20, 1));
  ASSERT_TRUE(header);
  EXPECT_EQ(header->channels, 1);
}

TEST(ImageHeader, PngAndBmp) {
  auto png = ParseImageHeader(test::EncodedImage(".png", 33, 17, 4));
  ASSERT_TRUE(png);
  EXPECT_EQ(png->type, ImageType::kPng);
  EXPECT_EQ(png->width, 33);
  EXPECT_EQ(png->height, 17);
  EXPECT_EQ(png->channels, 4);
  auto bmp = ParseImageHeader(test::EncodedImage(".bmp", 31, 7, 3));
  ASSERT_TRUE(bmp);
  EXPECT_EQ(bmp->type, ImageType::kBmp);
  EXPECT_EQ(bmp->width, 31);
  EXPECT_EQ(bmp->height, 7);
}

// The displayed size must be what OpenCV's imread (which applies EXIF) returns.
TEST(ImageHeader, ExifOrientationMatchesWhatImreadShows) {
  TempDir dir;
  for (bool big_endian : {true, false}) {
    const std::string jpeg = test::WithExifOrientation(test::EncodedImage(".jpg", 64, 48, 3), 6, big_endian);
    WriteText(dir / "rotated.jpg", jpeg);
    auto header = ReadImageHeader(dir / "rotated.jpg");
    ASSERT_TRUE(header) << header.error().ToString();
    EXPECT_EQ(header->exif_orientation, 6);
    EXPECT_EQ(header->width, 64);
    EXPECT_EQ(header->DisplayedWidth(), 48);
    const cv::Mat shown = cv::imread((dir / "rotated.jpg").string(), cv::IMREAD_COLOR);
    EXPECT_EQ(shown.cols, header->DisplayedWidth());
    EXPECT_EQ(shown.rows, header->DisplayedHeight());
  }
}

TEST(ImageHeader, SeeksPastLargeSegmentsInAFile) {
  TempDir dir;
  std::string jpeg = test::EncodedImage(".jpg", 40, 30, 3);
  jpeg = test::WithExifOrientation(jpeg, 8, /*big_endian=*/true);
  jpeg = test::WithAppSegment(jpeg, 0xE2, 60000);  // an ICC-sized segment before SOF
  jpeg = test::WithAppSegment(jpeg, 0xED, 50000);
  WriteText(dir / "big.jpg", jpeg);
  auto header = ReadImageHeader(dir / "big.jpg");
  ASSERT_TRUE(header) << header.error().ToString();
  EXPECT_EQ(header->width, 40);
  EXPECT_EQ(header->height, 30);
  EXPECT_EQ(header->exif_orientation, 8);
}

TEST(ImageHeader, FileSizeAndPrefixFingerprint) {
  TempDir dir;
  const std::string a = test::EncodedImage(".png", 40, 30, 3, 1), b = test::EncodedImage(".png", 40, 30, 3, 2);
  WriteText(dir / "a.png", a);
  WriteText(dir / "a_copy.png", a);
  WriteText(dir / "b.png", b);
  auto ha = ReadImageHeader(dir / "a.png"), hc = ReadImageHeader(dir / "a_copy.png"), hb = ReadImageHeader(dir / "b.png");
  ASSERT_TRUE(ha && hb && hc);
  EXPECT_EQ(ha->file_bytes, static_cast<int64_t>(a.size()));
  EXPECT_EQ(ha->prefix_hash, hc->prefix_hash);
  EXPECT_NE(ha->prefix_hash, hb->prefix_hash);
  EXPECT_EQ(ParseImageHeader(a)->prefix_hash, ha->prefix_hash);  // the same fingerprint from bytes in memory
}

TEST(ImageHeader, TruncatedPrefixSaysTruncated) {
  const std::string jpeg = test::WithAppSegment(test::EncodedImage(".jpg", 40, 30, 3), 0xE2, 5000);
  auto header = ParseImageHeader(jpeg.substr(0, 3000), "x.jpg");
  ASSERT_FALSE(header);
  EXPECT_EQ(header.error().ToString(), "x.jpg: truncated JPEG: no frame header before the end");
}

TEST(ImageHeader, ErrorsNameTheFile) {
  TempDir dir;
  WriteText(dir / "text.jpg", "hello, not an image");
  auto header = ReadImageHeader(dir / "text.jpg");
  ASSERT_FALSE(header);
  EXPECT_EQ(header.error().message, "unknown image type (not JPEG, PNG or BMP)");
  EXPECT_EQ(header.error().path, (dir / "text.jpg").string());

  auto missing = ReadImageHeader(dir / "missing.png");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, "cannot open image: No such file or directory");

  WriteText(dir / "cut.jpg", test::EncodedImage(".jpg", 40, 30, 3).substr(0, 20));
  auto cut = ReadImageHeader(dir / "cut.jpg");
  ASSERT_FALSE(cut);
  EXPECT_EQ(cut.error().message.rfind("truncated JPEG", 0), 0u) << cut.error().message;
}

}  // namespace
}  // namespace graspkit::annotate
