// SPDX-License-Identifier: MIT
// roLabelImg: <robndbox> in roLabelImg's angle convention, <type>-less files, verified.
#include <cmath>

#include <gtest/gtest.h>

#include "core/geometry_ops.h"
#include "formats/format.h"
#include "formats/rolabelimg.h"
#include "formats/voc.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

const char* const kMixed =
    "<annotation verified=\"yes\"><filename>demo</filename>"
    "<object><type>bndbox</type><name>dog</name><bndbox><xmin>241</xmin><ymin>52</ymin><xmax>383</xmax>"
    "<ymax>107</ymax></bndbox></object>"
    "<object><type>robndbox</type><name>ship</name><robndbox><cx>528.0957</cx><cy>392.4731</cy>"
    "<w>207.4283</w><h>783.2257</h><angle>2.632232</angle></robndbox></object>"
    "</annotation>";

TEST(RoLabelImg, ReadsRotatedBoxesIntoTheCanonicalForm) {
  const Result<ParsedXml> parsed = ParseVocXml(kMixed, "demo.xml", VocOffset::kOneBased, false);
  ASSERT_TRUE(parsed) << parsed.error().ToString();
  ASSERT_EQ(parsed->sample.objects.size(), 2u);
  EXPECT_EQ(std::get<Box>(parsed->sample.objects[0].geometry), (Box{240, 51, 383, 107}));
  // w < h in the file: the canonical box swaps them and turns the angle by pi/2.
  const RotatedBox r = std::get<RotatedBox>(parsed->sample.objects[1].geometry);
  EXPECT_DOUBLE_EQ(r.cx, 528.0957);
  EXPECT_DOUBLE_EQ(r.cy, 392.4731);
  EXPECT_DOUBLE_EQ(r.w, 783.2257);
  EXPECT_DOUBLE_EQ(r.h, 207.4283);
  EXPECT_NEAR(r.angle_rad, 2.632232 - M_PI / 2, 1e-12);
  EXPECT_EQ(parsed->sample.attributes.at("verified"), "yes");
}

TEST(RoLabelImg, WritesTypeVerifiedAndRoLabelImgAngles) {
  const Result<ParsedXml> parsed = ParseVocXml(kMixed, "demo.xml", VocOffset::kOneBased, false);
  ASSERT_TRUE(parsed);
  Dataset dataset;
  Sample sample = parsed->sample;
  sample.objects.clear();
  for (size_t k = 0; k < parsed->sample.objects.size(); ++k) {
    sample.objects.push_back(parsed->sample.objects[k]);
    sample.objects.back().category_id = dataset.AddCategory(parsed->class_names[k]);
  }
  Report report;
  const std::string xml = FormatVocXml(sample, dataset, "demo.png", XmlDialect::kRoLabelImg, VocOffset::kOneBased,
                                       report);
  EXPECT_NE(xml.find("<annotation verified=\"yes\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<type>bndbox</type>"), std::string::npos);
  EXPECT_NE(xml.find("<type>robndbox</type>"), std::string::npos);
  EXPECT_NE(xml.find("<w>783.2257</w>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<h>207.4283</h>"), std::string::npos);
  const Result<ParsedXml> again = ParseVocXml(xml, "demo.xml", VocOffset::kOneBased, false);
  ASSERT_TRUE(again);
  const RotatedBox a = std::get<RotatedBox>(parsed->sample.objects[1].geometry);
  const RotatedBox b = std::get<RotatedBox>(again->sample.objects[1].geometry);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(Corners(a)[k].x, Corners(b)[k].x, 1e-9);
    EXPECT_NEAR(Corners(a)[k].y, Corners(b)[k].y, 1e-9);
  }
}

TEST(RoLabelImg, AngleStaysInZeroToPi) {
  Dataset dataset;
  Sample sample;
  Object o;
  o.category_id = dataset.AddCategory("pen");
  o.geometry = RotatedBox{50, 40, 30, 10, -0.5};  // canonical, negative angle
  sample.objects = {o};
  Report report;
  const std::string xml = FormatVocXml(sample, dataset, "a.png", XmlDialect::kRoLabelImg, VocOffset::kOneBased, report);
  const size_t at = xml.find("<angle>");
  ASSERT_NE(at, std::string::npos);
  const double angle = std::stod(xml.substr(at + 7));
  EXPECT_NEAR(angle, M_PI - 0.5, 1e-12);
}

TEST(RoLabelImg, FilesWithoutTypeAreVoc) {
  TempDir tmp;
  WriteText(tmp / "plain/a.xml",
            "<annotation><object><name>cup</name><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>5</xmax>"
            "<ymax>5</ymax></bndbox></object></annotation>");
  WriteText(tmp / "typed/a.xml", kMixed);
  EXPECT_EQ(Detect(tmp / "plain"), Format::kVoc);
  EXPECT_EQ(Detect(tmp / "typed"), Format::kRoLabelImg);
  EXPECT_EQ(Detect(tmp / "typed/a.xml"), Format::kRoLabelImg);
  ReadOptions read;
  read.format = Format::kRoLabelImg;
  Report report;
  const Result<Dataset> d = Read(tmp / "plain", read, report);
  ASSERT_TRUE(d) << d.error().ToString();
  EXPECT_EQ(std::get<Box>(d->samples[0].objects[0].geometry), (Box{0, 0, 5, 5}));
}

TEST(RoLabelImg, PolygonsBecomeMinimumAreaRotatedBoxes) {
  TempDir tmp;
  Dataset d;
  Sample s;
  s.image_path = "a.png";
  Object o;
  o.category_id = d.AddCategory("pen");
  o.geometry = Polygon{{{{10, 10}, {30, 20}, {25, 30}, {5, 20}}}};
  s.objects = {o};
  d.samples = {s};
  WriteOptions options;
  options.format = Format::kRoLabelImg;
  options.images = ImageMode::kNone;
  Report report;
  ASSERT_TRUE(Write(d, tmp / "out", options, report));
  EXPECT_EQ(report.CountOf("polygons written as rotated boxes (minimum-area)"), 1);
  EXPECT_NE(ReadText(tmp / "out/Annotations/a.xml").find("<type>robndbox</type>"), std::string::npos);
}

}  // namespace
}  // namespace graspkit::formats
