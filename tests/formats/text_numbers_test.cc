// SPDX-License-Identifier: MIT
#include "formats/text_numbers.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace graspkit::formats {
namespace {

TEST(FormatNumber, ShortestTextThatReadsBack) {
  EXPECT_EQ(FormatNumber(192.0), "192");
  EXPECT_EQ(FormatNumber(107.36900369003689), "107.36900369003689");
  EXPECT_EQ(FormatNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(1e-7), "1e-07");
}

// The label writers append numbers in place; the text must be FormatNumber's exactly.
TEST(AppendNumber, AppendsFormatNumbersTextAfterTheSeparator) {
  const double values[] = {0.0,
                           -0.0,
                           1.0,
                           -3.0,
                           0.5,
                           1e-7,
                           0.1 + 0.2,
                           107.36900369003689,
                           -2.2250738585072014e-308,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           1e21,
                           123456789012345680.0};
  for (double v : values) {
    std::string out = "x";
    AppendNumber(out, v, ' ');
    EXPECT_EQ(out, "x " + FormatNumber(v)) << v;
    std::string bare;
    AppendNumber(bare, v);
    EXPECT_EQ(bare, FormatNumber(v)) << v;
  }
}

}  // namespace
}  // namespace graspkit::formats
