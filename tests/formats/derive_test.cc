// SPDX-License-Identifier: MIT
// Bringing a dataset down to what a format holds: derived geometry and dropped fields,
// each counted with the wording users read.
#include <gtest/gtest.h>

#include "core/geometry_ops.h"
#include "formats/derive.h"
#include "formats/registry.h"
#include "tests/formats/fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

Sample OneObject(Geometry g) {
  Sample s;
  s.width = 100;
  s.height = 80;
  Object o;
  o.category_id = 1;
  o.geometry = std::move(g);
  s.objects = {o};
  return s;
}

TEST(Derive, VocGetsBoxesAndMasksOfOutlinesAndSaysSo) {
  testing::TempDir tmp;
  const Dataset d = testing::MakeEveryKindDataset(tmp.path());
  Report report;
  const Dataset voc = PrepareForWrite(d, FindFormat(Format::kVoc)->capabilities(), Format::kVoc, report);
  std::map<std::string, int64_t> counts = report.counts();
  // The circle, painted after the cup polygon, covers part of it (one label image).
  EXPECT_GT(counts["mask pixels covered by a later object (one label image in VOC)"], 0);
  counts.erase("mask pixels covered by a later object (one label image in VOC)");
  const std::map<std::string, int64_t> expected = {
      {"rotated boxes written as boxes (enclosing)", 1},
      {"polygons rasterised to masks", 2},
      {"circles rasterised to masks (as 32-gons)", 1},
      {"grasps written as boxes (enclosing)", 1},
      {"polylines not representable in VOC: dropped", 1},
      {"point sets not representable in VOC: dropped", 1},
      {"keypoint sets dropped (not representable in VOC)", 1},
      {"grasps on objects dropped (not representable in VOC)", 1},
  };
  EXPECT_EQ(counts, expected);
  ASSERT_EQ(voc.samples[0].objects.size(), 7u);
  std::vector<GeometryKind> kinds;
  for (const Object& o : voc.samples[0].objects) kinds.push_back(KindOf(o.geometry));
  EXPECT_EQ(kinds, (std::vector<GeometryKind>{GeometryKind::kBox, GeometryKind::kBox, GeometryKind::kMask,
                                              GeometryKind::kMask, GeometryKind::kMask, GeometryKind::kMask,
                                              GeometryKind::kBox}));
  // Masks keep their outline's exact box for the XML.
  EXPECT_EQ(*voc.samples[0].objects[5].bbox, (Box{44, 5.75, 57, 18.75}));  // the circle's box
  EXPECT_EQ(*voc.samples[0].objects[2].bbox, (Box{40, 5, 55, 20.5}));
}

TEST(Derive, PreparedDatasetsFitAndAreLeftAsTheyAre) {
  testing::TempDir tmp;
  const Dataset d = testing::MakeEveryKindDataset(tmp.path());
  for (const FormatEntry& entry : RegisteredFormats()) {
    SCOPED_TRACE(FormatName(entry.format));
    const Capabilities caps = entry.capabilities();
    Report first, second;
    const Dataset prepared = PrepareForWrite(d, caps, entry.format, first);
    // webdataset holds graspkit's model whole; every other format loses something.
    EXPECT_EQ(FitsAlready(d, caps, entry.format), entry.format == Format::kWebDataset)
        << "the every-kind dataset has something for every format but webdataset to lose";
    EXPECT_TRUE(FitsAlready(prepared, caps, entry.format));
    const Dataset again = PrepareForWrite(prepared, caps, entry.format, second);
    EXPECT_TRUE(second.counts().empty()) << second.ToText();
    EXPECT_EQ(again.samples, prepared.samples);
    EXPECT_EQ(again.categories, prepared.categories);
  }
}

TEST(Derive, CirclesBecome32GonsWherePolygonsAreHeld) {
  Capabilities polygons;
  polygons.geometry = {GeometryKind::kPolygon};
  Report report;
  const auto g = DeriveGeometry(OneObject(Circle{{50, 40}, 10}).objects[0], OneObject(Box{}), polygons, "COCO", report);
  ASSERT_TRUE(g);
  const Polygon& p = std::get<Polygon>(*g);
  ASSERT_EQ(p.rings[0].size(), 32u);
  EXPECT_NEAR(p.rings[0][0].x, 60, 1e-12);
  EXPECT_EQ(report.CountOf("circles approximated by 32-gon polygons"), 1);
}

TEST(Derive, FlagsAFormatCannotCarryAreDroppedAndCounted) {
  Dataset d;
  d.AddCategory("cup");
  Sample s = OneObject(Box{1, 1, 5, 5});
  s.objects[0].difficult = true;
  s.objects[0].occluded = true;
  s.objects[0].group_id = 3;
  s.objects[0].attributes["pose"] = "Left";
  s.objects[0].attributes["labelme:parts"] = nlohmann::json::array();
  s.split = "train";
  d.samples = {s, s, s, s};
  Capabilities boxes;
  boxes.geometry = {GeometryKind::kBox};
  Report report;
  const Dataset out = PrepareForWrite(d, boxes, Format::kYolo, report);
  EXPECT_EQ(report.CountOf("difficult flags dropped (not representable in YOLO)"), 4);
  EXPECT_EQ(report.CountOf("occluded flags dropped (not representable in YOLO)"), 4);
  EXPECT_EQ(report.CountOf("group ids dropped (not representable in YOLO)"), 4);
  EXPECT_EQ(report.CountOf("objects' attributes dropped (not representable in YOLO)"), 4);
  EXPECT_EQ(report.CountOf("sample splits dropped (not representable in YOLO)"), 4);
  EXPECT_FALSE(out.samples[0].objects[0].difficult);
  EXPECT_TRUE(out.samples[0].objects[0].attributes.empty()) << "other formats' hints go without a count";
}

TEST(Derive, QuadrilateralOnlyFormatsGetMinimumAreaRectangles) {
  Capabilities quads;
  quads.geometry = {GeometryKind::kPolygon};
  quads.polygon_vertices = 4;
  quads.polygon_max_rings = 1;
  Report report;
  const Sample s = OneObject(Polygon{{{{10, 10}, {30, 10}, {35, 20}, {30, 30}, {10, 30}}}});
  const auto g = DeriveGeometry(s.objects[0], s, quads, "DOTA", report);
  ASSERT_TRUE(g);
  EXPECT_EQ(std::get<Polygon>(*g).rings[0].size(), 4u);
  EXPECT_EQ(report.CountOf("polygons written as quadrilaterals (minimum-area rectangle)"), 1);
  // A rotated box needs no approximation: its corners are exact.
  Report exact;
  const Sample r = OneObject(RotatedBox{50, 40, 20, 10, 0.2});
  ASSERT_TRUE(DeriveGeometry(r.objects[0], r, quads, "DOTA", exact));
  EXPECT_EQ(exact.CountOf("rotated boxes written as polygons (exact)"), 1);
}

TEST(Derive, BridgedRingsCoverTheSameArea) {
  const Polygon two{{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{20, 0}, {30, 0}, {30, 5}, {20, 5}}}};
  const std::vector<Point> one = BridgeRings(two);
  EXPECT_EQ(one.size(), 4u + 4u + 2u);
  EXPECT_DOUBLE_EQ(std::abs(SignedArea(one)), 100 + 50);
  Capabilities single;
  single.geometry = {GeometryKind::kPolygon};
  single.polygon_max_rings = 1;
  Report report;
  const Sample s = OneObject(two);
  ASSERT_TRUE(DeriveGeometry(s.objects[0], s, single, "YOLO-seg", report));
  EXPECT_EQ(report.CountOf("polygons joined into one ring (zero-width bridges)"), 1);
}

TEST(Derive, MasksNeedAnImageSizeToBeMadeFromPolygons) {
  Capabilities masks;
  masks.geometry = {GeometryKind::kMask};
  Report report;
  Sample unsized = OneObject(Polygon{{{{1, 1}, {9, 1}, {9, 9}}}});
  unsized.width = unsized.height = 0;
  EXPECT_FALSE(DeriveGeometry(unsized.objects[0], unsized, masks, "X", report));
  EXPECT_EQ(report.CountOf("polygons not representable in X: dropped"), 1);
  const Sample sized = OneObject(Polygon{{{{1, 1}, {9, 1}, {9, 9}}}});
  EXPECT_TRUE(DeriveGeometry(sized.objects[0], sized, masks, "X", report));
  EXPECT_EQ(report.CountOf("polygons rasterised to masks"), 1);
}

}  // namespace
}  // namespace graspkit::formats
