// SPDX-License-Identifier: MIT
#include "depth/depth_image.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/files.h"
#include "tests/kit/test_kit.h"

namespace graspkit::depth {
namespace {

TEST(DepthImage, Png16MillimetresRoundTripWithZeroAsNoReading) {
  testing::TempDir dir;
  cv::Mat m(2, 3, CV_32F);
  m.at<float>(0, 0) = 0.7504f, m.at<float>(0, 1) = 0, m.at<float>(0, 2) = 1.2345f;
  m.at<float>(1, 0) = 70.0f, m.at<float>(1, 1) = -1, m.at<float>(1, 2) = 0.0005f;
  auto bytes = EncodeDepth(m, DepthEncoding::kMillimetrePng16);
  ASSERT_TRUE(bytes);
  const auto path = dir / "d.png";
  ASSERT_TRUE(WriteFile(path, std::string(bytes->begin(), bytes->end())));
  const cv::Mat raw = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(raw.type(), CV_16U);
  EXPECT_EQ(raw.at<uint16_t>(0, 0), 750);
  EXPECT_EQ(raw.at<uint16_t>(0, 2), 1235);  // rounded, not truncated
  EXPECT_EQ(raw.at<uint16_t>(1, 0), 0);     // beyond 65.535 m: no reading
  EXPECT_EQ(raw.at<uint16_t>(1, 1), 0);
  EXPECT_EQ(raw.at<uint16_t>(1, 2), 1);
  auto back = ReadDepth(path);
  ASSERT_TRUE(back);
  EXPECT_FLOAT_EQ(back->at<float>(0, 0), 0.75f);
  EXPECT_EQ(back->at<float>(0, 1), 0.0f);
}

TEST(DepthImage, FloatTiffMetresKeepsEveryBitAndNanBecomesZero) {
  testing::TempDir dir;
  cv::Mat m(1, 2, CV_32F);
  m.at<float>(0, 0) = 0.7512345f, m.at<float>(0, 1) = std::numeric_limits<float>::quiet_NaN();
  auto bytes = EncodeDepth(m, DepthEncoding::kMetreFloatTiff);
  ASSERT_TRUE(bytes);
  ASSERT_TRUE(WriteFile(dir / "d.tiff", std::string(bytes->begin(), bytes->end())));
  auto back = ReadDepth(dir / "d.tiff");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->at<float>(0, 0), 0.7512345f);
  EXPECT_EQ(back->at<float>(0, 1), 0.0f);
}

TEST(DepthImage, ColourAndEightBitImagesAreRefusedByName) {
  testing::TempDir dir;
  cv::imwrite((dir / "c.png").string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  cv::imwrite((dir / "g.png").string(), cv::Mat(4, 4, CV_8U, cv::Scalar(7)));
  auto colour = ReadDepth(dir / "c.png");
  ASSERT_FALSE(colour);
  EXPECT_NE(colour.error().message.find("one channel"), std::string::npos);
  auto grey = ReadDepth(dir / "g.png");
  ASSERT_FALSE(grey);
  EXPECT_NE(grey.error().message.find("8-bit"), std::string::npos);
  testing::WriteText(dir / "t.png", "\x89PNG truncated");
  EXPECT_FALSE(ReadDepth(dir / "t.png"));
  EXPECT_FALSE(ReadDepth(dir / "missing.png"));
}

}  // namespace
}  // namespace graspkit::depth
