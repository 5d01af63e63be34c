// SPDX-License-Identifier: MIT
// lint on files other tools made (../shared/data): what it finds there, checked by hand.
#include <gtest/gtest.h>

#include "annotate/lint.h"
#include "tests/kit/test_kit.h"

namespace graspkit::annotate {
namespace {

std::vector<std::string> Errors(const LintResult& result) {
  std::vector<std::string> out;
  for (const Finding& f : result.findings)
    if (f.severity == Severity::kError) out.push_back(f.code + " " + f.file + " | " + f.where);
  return out;
}

TEST(LintInterop, RoLabelImgDemoFourIsLabelledAtAnotherSize) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  auto result = Lint(data / "rolabelimg", LintOptions{});
  ASSERT_TRUE(result) << result.error().ToString();
  EXPECT_EQ(result->format, formats::Format::kRoLabelImg);
  EXPECT_EQ(result->samples, 4);
  // demo4.xml declares 1146x818 for a 2880x1620 picture; every other box is inside its image
  // (roLabelImg's 4-decimal rounding stays within lint's 0.001 px tolerance).
  EXPECT_EQ(Errors(*result), std::vector<std::string>{"image-size-mismatch demo4.xml | annotation/filename"});
}

TEST(LintInterop, LabelMeExamplePolygonsThatCrossThemselves) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  LintOptions options;
  options.min_instances = 0;
  auto result = Lint(data / "labelme/instance_segmentation/data_annotated", options);
  ASSERT_TRUE(result) << result.error().ToString();
  // Checked by hand: in shape 0, edge 7-8 (116.9,223.6)-(163.9,187.6) crosses edge 9-10
  // (147.9,212.6)-(117.9,222.6); shape 3 has a vertex at y = 375.38 in a 375 px image.
  EXPECT_EQ(Errors(*result), (std::vector<std::string>{"self-intersecting 2011_000006.json | $.shapes[0]",
                                                       "self-intersecting 2011_000006.json | $.shapes[1]",
                                                       "outside-image 2011_000006.json | $.shapes[3]"}));
}

TEST(LintInterop, LabelMeBoxExampleIsClean) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  LintOptions options;
  options.min_instances = 0;
  auto result = Lint(data / "labelme/bbox_detection/data_annotated", options);
  ASSERT_TRUE(result) << result.error().ToString();
  EXPECT_EQ(result->errors + result->warnings, 0);
}

}  // namespace
}  // namespace graspkit::annotate
