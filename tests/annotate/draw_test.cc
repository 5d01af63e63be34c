// SPDX-License-Identifier: MIT
#include "annotate/draw.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "annotate/render.h"
#include "tests/annotate/lint_fixture.h"
#include "tests/kit/test_kit.h"

namespace graspkit::annotate {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

Object Obj(int category, Box box, std::optional<double> score = std::nullopt) {
  Object o;
  o.category_id = category;
  o.geometry = box;
  o.score = score;
  return o;
}

TEST(DrawSample, MatchedFalsePositiveAndMissed) {
  Dataset truth;
  const int cup = truth.AddCategory("cup"), bowl = truth.AddCategory("bowl");
  Sample s;
  s.objects = {Obj(cup, Box{20, 40, 80, 100}), Obj(bowl, Box{120, 40, 180, 100})};
  Sample detections;
  detections.objects = {Obj(cup, Box{22, 40, 80, 100}, 0.9), Obj(bowl, Box{20, 140, 80, 190}, 0.8),
                        Obj(cup, Box{120, 150, 180, 190}, 0.1)};
  cv::Mat image(200, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  DrawOptions options;
  options.min_score = 0.2;  // the 0.1 cup is not drawn
  Report report;
  DrawSample(image, truth, s, &detections, options, report);
  EXPECT_EQ(report.CountOf("detections matched to ground truth"), 1);
  EXPECT_EQ(report.CountOf("false positives (no ground truth of the class at the IoU)"), 1);
  EXPECT_EQ(report.CountOf("ground truth objects missed"), 1);
  // Truth edges in the class colour; the false positive's dashed edge in the bowl's.
  EXPECT_EQ(image.at<cv::Vec3b>(70, 120), (cv::Vec3b(ClassColour(1)[0], ClassColour(1)[1], ClassColour(1)[2])));
  int bowl_pixels = 0;
  for (int x = 22; x < 78; ++x)
    bowl_pixels += image.at<cv::Vec3b>(140, x) == cv::Vec3b(ClassColour(1)[0], ClassColour(1)[1], ClassColour(1)[2]);
  EXPECT_GT(bowl_pixels, 20);
  EXPECT_EQ(image.at<cv::Vec3b>(170, 150), cv::Vec3b(0, 0, 0));  // the low-score cup: not drawn
}

TEST(Draw, PicturesPerImageAndContactSheets) {
  TempDir dir;
  const test::XmlFixture f = test::WriteXmlFixture(dir / "set", /*only_fixable=*/true);
  formats::ReadOptions read;
  read.lenient = true;
  DrawOptions options;
  Report report;
  ASSERT_TRUE(Draw(f.root, read, options, dir / "out", report)) << report.ToText();
  const cv::Mat picture = cv::imread((dir / "out" / "000001.png").string());
  ASSERT_FALSE(picture.empty());
  EXPECT_EQ(picture.cols, 64);
  EXPECT_EQ(picture.at<cv::Vec3b>(12, 5), (cv::Vec3b(ClassColour(0)[0], ClassColour(0)[1], ClassColour(0)[2])));

  options.sheet = 4;
  options.tile_px = 64;
  Report sheets;
  ASSERT_TRUE(Draw(f.root, read, options, dir / "sheets", sheets));
  int pages = 0;
  for (const auto& e : fs::directory_iterator(dir / "sheets")) pages += e.path().extension() == ".png";
  EXPECT_EQ(pages, 3);  // 10 images, 4 per sheet
  EXPECT_FALSE(Draw(f.root, read, options, dir / "sheets", sheets));  // exists: refused
}

TEST(DrawOptions, ValidateNamesFieldValueAndRule) {
  DrawOptions o;
  o.iou = 0;
  EXPECT_EQ(o.Validate().error().message, "draw options: iou = 0 must be in (0, 1]");
  o = DrawOptions{};
  o.ext = ".gif";
  EXPECT_EQ(o.Validate().error().message, "draw options: ext = '.gif' must be .png or .jpg");
  o = DrawOptions{};
  o.tile_px = 8;
  EXPECT_EQ(o.Validate().error().message, "draw options: tile_px = 8 must be >= 32");
}

}  // namespace
}  // namespace graspkit::annotate
