// SPDX-License-Identifier: MIT
#include "report/charts.h"

#include <gtest/gtest.h>

namespace graspkit::report {
namespace {

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(BarChart, OneBarPerRowWithItsLabelAndValue) {
  const std::string svg = BarChart("objects per class", {{"cup", 15, false}, {"mug & co", 3, true}}, "", 5, "min 5").ToSvg();
  EXPECT_NE(svg.find(">objects per class<"), std::string::npos);
  EXPECT_NE(svg.find(">cup<"), std::string::npos);
  EXPECT_NE(svg.find(">mug &amp; co<"), std::string::npos);
  EXPECT_NE(svg.find(">15<"), std::string::npos);
  EXPECT_NE(svg.find(">3<"), std::string::npos);
  EXPECT_NE(svg.find(">min 5<"), std::string::npos);
  EXPECT_GE(Count(svg, "fill=\"rgb(214,39,40)\""), 1u);  // the marked bar
}

TEST(Histogram, SharesOfEachSeriesSumToOne) {
  // Two true positives in the top bin, four false positives spread over two bins: as shares
  // the tallest bar of each is 1 and 0.5, so the axis ends at 1.
  const std::string svg = Histogram("scores", {{"tp", {0, 160, 0}, {0.95, 0.99}}, {"fp", {200, 0, 0}, {0.05, 0.06, 0.5, 0.51}}},
                                    10, 0, 1, "score", HistogramScale::kShares)
                              .ToSvg();
  EXPECT_NE(svg.find(">tp (2)<"), std::string::npos);
  EXPECT_NE(svg.find(">fp (4)<"), std::string::npos);
  EXPECT_NE(svg.find(">share of its kind<"), std::string::npos);
  EXPECT_NE(svg.find(">1<"), std::string::npos);
  EXPECT_EQ(Count(svg, "fill=\"rgb(0,160,0)\""), 1u + 1u);  // one bin of true positives and the legend
  EXPECT_EQ(Count(svg, "fill=\"rgb(200,0,0)\""), 2u + 1u);  // two bins and the legend
}

}  // namespace
}  // namespace graspkit::report
