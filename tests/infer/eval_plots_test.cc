// SPDX-License-Identifier: MIT
// Plots: the same drawing as SVG and PNG, written atomically.
#include "infer/eval_plots.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit::infer {
namespace {

TEST(PrPlot, SvgHasTheCurveAxesAndLegend) {
  PlotCanvas c = PrPlot(PrCurve{"cup", {0.0, 0.5, 1.0}, {1.0, 1.0, 0.5}, "AP 0.8333"}, "cup (voc)");
  const std::string svg = c.ToSvg();
  EXPECT_NE(svg.find("<polyline points=\"70.00,62.00 340.00,62.00 610.00,241.00 \""), std::string::npos) << svg;
  EXPECT_NE(svg.find(">AP 0.8333</text>"), std::string::npos);
  EXPECT_NE(svg.find(">recall</text>"), std::string::npos);
  EXPECT_NE(svg.find(">precision</text>"), std::string::npos);
  cv::Mat png = c.ToImage();
  EXPECT_EQ(png.cols, 640);
  // The curve's blue is drawn at (recall 0.25, precision 1).
  const cv::Vec3b px = png.at<cv::Vec3b>(62, 205);
  EXPECT_GT(px[0], px[2]);
}

TEST(SafeStem, ReplacesAnythingOdd) { EXPECT_EQ(SafeStem("traffic light/2"), "traffic_light_2"); }

TEST(WritePlots, WritesBothFormatsAndRefusesAnExistingFolder) {
  testing::TempDir dir;
  std::vector<std::pair<std::string, PlotCanvas>> plots;
  plots.emplace_back("confusion", ConfusionPlot({"a", "background"}, {{1, 2}, {3, 0}}));
  ASSERT_TRUE(WritePlots(dir / "plots", Overwrite::kNo, plots));
  EXPECT_TRUE(std::filesystem::exists(dir / "plots" / "confusion.svg"));
  EXPECT_FALSE(cv::imread((dir / "plots" / "confusion.png").string()).empty());
  EXPECT_FALSE(WritePlots(dir / "plots", Overwrite::kNo, plots));
  EXPECT_TRUE(WritePlots(dir / "plots", Overwrite::kYes, plots));
}

}  // namespace
}  // namespace graspkit::infer
