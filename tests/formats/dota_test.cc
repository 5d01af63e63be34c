// SPDX-License-Identifier: MIT
#include "formats/dota.h"

#include <gtest/gtest.h>

#include "formats/derive.h"
#include "tests/formats/generated_datasets.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

std::string ParseError(const std::string& text, bool lenient = false) {
  Result<ParsedDotaLabel> label = ParseDotaLabel(text, "P1.txt", lenient);
  EXPECT_FALSE(label);
  return label ? "" : label.error().ToString();
}

TEST(DotaLabel, HeadersObjectsVertexOrderAndDifficulty) {
  Result<ParsedDotaLabel> label = ParseDotaLabel(
      "\xEF\xBB\xBFimagesource:GoogleEarth\r\ngsd:0.146343590398\r\n"
      "2753 2408 2861 2385 2888 2468 2805 2502 plane 0\r\n"
      "\r\n"
      "1.5 2.25 10 2 10.5 8 1 8.75 small-vehicle 2\n"
      "3 3 4 3 4 4 3 4 ship\n",
      "P1.txt", false);
  ASSERT_TRUE(label) << label.error().ToString();
  EXPECT_EQ(label->attributes.at("imagesource"), "GoogleEarth");
  EXPECT_EQ(label->attributes.at("gsd"), "0.146343590398");  // kept as written
  ASSERT_EQ(label->objects.size(), 3u);
  EXPECT_EQ(label->objects[0].class_name, "plane");
  EXPECT_EQ(label->objects[0].object.geometry,
            Geometry(Polygon{{{{2753, 2408}, {2861, 2385}, {2888, 2468}, {2805, 2502}}}}));
  EXPECT_FALSE(label->objects[0].object.difficult);
  EXPECT_EQ(label->objects[1].line, 5);
  EXPECT_TRUE(label->objects[1].object.difficult);
  EXPECT_EQ(label->objects[1].object.attributes.at("dota:difficult"), 2);
  EXPECT_FALSE(label->objects[2].object.difficult);  // no difficult column
}

TEST(DotaLabel, FormatWritesShortestNumbersAndDifficultyLevels) {
  Dataset dataset;
  dataset.categories = {{1, "plane", "", {}}, {2, "large vehicle", "", {}}};
  Sample sample;
  sample.attributes["imagesource"] = "GF";
  sample.attributes["gsd"] = "null";
  Object a;
  a.category_id = 1;
  a.geometry = Polygon{{{{2753.0, 2408.0}, {2861.5, 2385.0}, {1.0 / 3, 2468.0}, {2805.0, 2502.0}}}};
  Object b;
  b.category_id = 2;
  b.geometry = Polygon{{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}};
  b.difficult = true;
  b.attributes["dota:difficult"] = 2;
  sample.objects = {a, b};
  Report report;
  EXPECT_EQ(FormatDotaLabel(sample, dataset, report),
            "imagesource:GF\ngsd:null\n"
            "2753 2408 2861.5 2385 0.3333333333333333 2468 2805 2502 plane 0\n"
            "0 0 1 0 1 1 0 1 large-vehicle 2\n");
  EXPECT_EQ(report.CountOf("class names with blanks written with '-' (DOTA fields are blank-separated)"), 1);
}

TEST(DotaLabelErrors, ShortLinesNaNAndBadDifficultyNameTheLine) {
  EXPECT_EQ(ParseError("imagesource:GF\n1 2 3 4 5 6 plane 0\n"),
            "P1.txt:line 2: expected 8 coordinates, a class and a difficulty (0, 1 or 2), got 8 fields");
  EXPECT_EQ(ParseError("1 2 3 4 5 6 7 8 plane 0 extra\n"),
            "P1.txt:line 1: expected 8 coordinates, a class and a difficulty (0, 1 or 2), got 11 fields");
  EXPECT_EQ(ParseError("1 2 3 nan 5 6 7 8 plane 0\n"), "P1.txt:line 1: not a finite number: 'nan'");
  EXPECT_EQ(ParseError("1 2 3 x 5 6 7 8 plane 0\n"), "P1.txt:line 1: expected a number, got 'x'");
  EXPECT_EQ(ParseError("1 2 3 4 5 6 7 8 plane 3\n"),
            "P1.txt:line 1: expected the difficulty 0, 1 or 2 after the class, got '3'");
  EXPECT_EQ(ParseError("1 2 3 4 5 6 7 8 plane 0\ngsd:1\n"),
            "P1.txt:line 2: expected 8 coordinates, a class and a difficulty (0, 1 or 2), got 1 field");
}

TEST(DotaLabelErrors, LenientListsBadLines) {
  Result<ParsedDotaLabel> label = ParseDotaLabel("1 2 3\n1 2 3 4 5 6 7 8 plane 0\n", "P1.txt", true);
  ASSERT_TRUE(label);
  EXPECT_EQ(label->objects.size(), 1u);
  ASSERT_EQ(label->skipped.size(), 1u);
  EXPECT_EQ(label->skipped[0].where, "line 1");
}

// What DOTA holds of `dataset`: the prepared geometry, difficult flags, names in
// first-seen order, image paths and sizes of the written layout.
Dataset AsDotaHoldsIt(const Dataset& dataset, const fs::path& root) {
  Report report;
  Dataset out = PrepareForWrite(dataset, DotaCapabilities(), Format::kDota, report);
  out.root = root;
  std::map<int, int> ids;
  std::vector<Category> categories;
  for (Sample& sample : out.samples) {
    const fs::path image(sample.image_path);
    sample.image_path =
        ((sample.split.empty() ? fs::path() : fs::path(sample.split)) / "images" / (image.stem().string() + image.extension().string()))
            .generic_string();
    sample.channels = 3;
    sample.source_id.reset();
    std::erase_if(sample.attributes, [](const auto& kv) { return kv.first != "imagesource" && kv.first != "gsd"; });
    for (Object& o : sample.objects) {
      if (!ids.count(o.category_id)) {
        ids[o.category_id] = static_cast<int>(ids.size()) + 1;
        categories.push_back({ids[o.category_id], dataset.CategoryName(o.category_id), "", {}});
      }
      o.category_id = ids[o.category_id];
      o.bbox.reset();
      o.area.reset();
    }
  }
  out.categories = categories;
  return testing::SortedByImagePath(out);
}

TEST(DotaLayout, RoundTripOfEveryGeometryKindWithSplitsAndImages) {
  testing::TempDir dir;
  Dataset dataset = testing::FormatsTestDataset();
  testing::WriteTestImages(dataset, dir / "source");
  dataset.samples[0].attributes["gsd"] = "0.25";
  dataset.samples[0].objects[0].attributes["dota:difficult"] = 2;
  WriteOptions write;
  write.format = Format::kDota;
  Report report;
  ASSERT_TRUE(Write(dataset, dir / "dota", write, report)) << report.ToText();
  EXPECT_TRUE(fs::exists(dir / "dota" / "train" / "labelTxt" / "a.txt"));
  EXPECT_TRUE(fs::exists(dir / "dota" / "val" / "images" / "b.png"));
  EXPECT_TRUE(fs::exists(dir / "dota" / "labelTxt" / "c.txt"));
  EXPECT_EQ(report.CountOf("polylines not representable in DOTA: dropped"), 1);
  EXPECT_EQ(report.CountOf("rotated boxes written as polygons (exact)"), 1);
  EXPECT_EQ(report.CountOf("samples' attributes dropped (not representable in DOTA)"), 1);

  ASSERT_EQ(Detect(dir / "dota").value_or(Format::kVoc), Format::kDota);
  Report read_report;
  Result<Dataset> back = Read(dir / "dota", {}, read_report);
  ASSERT_TRUE(back) << back.error().ToString();
  testing::ExpectIdenticalDatasets(*back, AsDotaHoldsIt(dataset, dir / "dota"));
}

}  // namespace
}  // namespace graspkit::formats
