// SPDX-License-Identifier: MIT
// The bundled samples (samples/tabletop): each label set reads cleanly and the three
// describe the same objects.
#include <gtest/gtest.h>

#include "core/geometry_ops.h"
#include "formats/format.h"
#include "formats/read_support.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

Dataset ReadSamples(const std::string& folder) {
  const auto root = testing::SourceDir() / "samples/tabletop";
  ReadOptions options;
  options.class_names = *ReadClassNames(root / "classes.txt");
  Report report;
  Result<Dataset> d = Read(root / folder, options, report);
  EXPECT_TRUE(d) << d.error().ToString();
  EXPECT_TRUE(report.warnings().empty());
  return d ? *d : Dataset{};
}

TEST(Samples, TheThreeLabelSetsDescribeTheSameObjects) {
  const Dataset voc = ReadSamples("voc"), ro = ReadSamples("rolabelimg"), lm = ReadSamples("labelme");
  ASSERT_EQ(voc.samples.size(), 10u);
  ASSERT_EQ(ro.samples.size(), 10u);
  ASSERT_EQ(lm.samples.size(), 10u);
  size_t rotated = 0, circles = 0, groups = 0;
  for (size_t i = 0; i < voc.samples.size(); ++i) {
    const Sample& v = voc.samples[i];
    SCOPED_TRACE(v.image_path);
    EXPECT_EQ(v.Stem(), ro.samples[i].Stem());
    EXPECT_EQ(v.Stem(), lm.samples[i].Stem());
    ASSERT_EQ(v.objects.size(), ro.samples[i].objects.size());
    ASSERT_EQ(v.objects.size(), lm.samples[i].objects.size());
    for (size_t k = 0; k < v.objects.size(); ++k) {
      const Object& a = v.objects[k];
      const Object& b = ro.samples[i].objects[k];
      const Object& c = lm.samples[i].objects[k];
      EXPECT_EQ(a.category_id, b.category_id);
      EXPECT_EQ(a.category_id, c.category_id);
      EXPECT_EQ(a.occluded, c.occluded);
      EXPECT_EQ(a.difficult, b.difficult);
      // The VOC box encloses the visible pixels; the roLabelImg box encloses them too
      // (a rotated box can reach further), and the LabelMe outline (vertices on pixel
      // centres, simplified by up to a pixel) stays within 1.5 pixels of them.
      const Box box = std::get<Box>(a.geometry);
      const Box outer = BoundingBox(b.geometry);
      EXPECT_LE(outer.x0, box.x0 + 1e-6);
      EXPECT_LE(outer.y0, box.y0 + 1e-6);
      EXPECT_GE(outer.x1, box.x1 - 1e-6);
      EXPECT_GE(outer.y1, box.y1 - 1e-6);
      const Box outline = BoundingBox(c.geometry);
      EXPECT_NEAR(outline.x0, box.x0, 1.5);
      EXPECT_NEAR(outline.y0, box.y0, 1.5);
      EXPECT_NEAR(outline.x1, box.x1, 1.5);
      EXPECT_NEAR(outline.y1, box.y1, 1.5);
      rotated += KindOf(b.geometry) == GeometryKind::kRotatedBox;
      circles += KindOf(c.geometry) == GeometryKind::kCircle;
      groups += c.group_id.has_value();
    }
  }
  EXPECT_GT(rotated, 10u);
  EXPECT_GT(circles, 5u);
  EXPECT_GT(groups, 2u) << "some objects are split in two by another lying across them";
}

}  // namespace
}  // namespace graspkit::formats
