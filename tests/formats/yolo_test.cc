// SPDX-License-Identifier: MIT
#include "formats/yolo.h"

#include <gtest/gtest.h>

#include "formats/derive.h"
#include "tests/formats/generated_datasets.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

std::string ParseError(const std::string& text, Format format = Format::kYolo, int class_count = 0) {
  Result<ParsedYoloLabel> label = ParseYoloLabel(text, "a.txt", format, 200, 100, class_count, false);
  EXPECT_FALSE(label);
  return label ? "" : label.error().ToString();
}

TEST(YoloLabel, BoxPolygonAndCornerLinesWithConfidence) {
  Result<ParsedYoloLabel> label =
      ParseYoloLabel("0 0.5 0.5 0.25 0.5\n2 0.1 0.2 0.3 0.2 0.3 0.4\n1 0.5 0.5 0.25 0.5 0.75\n"
                     "1 0.1 0.2 0.3 0.2 0.3 0.4 0.125\n",
                     "a.txt", Format::kYoloSeg, 200, 100, 0, false);
  ASSERT_TRUE(label) << label.error().ToString();
  ASSERT_EQ(label->objects.size(), 4u);
  EXPECT_EQ(label->objects[0].object.category_id, 1);
  EXPECT_EQ(label->objects[0].object.geometry, Geometry(Box{75, 25, 125, 75}));
  EXPECT_EQ(label->objects[1].object.geometry, Geometry(Polygon{{{{20, 20}, {60, 20}, {60, 40}}}}));
  EXPECT_EQ(label->objects[2].object.score, 0.75);
  EXPECT_EQ(label->objects[3].object.score, 0.125);
  EXPECT_EQ(label->objects[3].object.geometry, label->objects[1].object.geometry);

  Result<ParsedYoloLabel> obb =
      ParseYoloLabel("3 0.1 0.1 0.5 0.1 0.5 0.3 0.1 0.3\n", "a.txt", Format::kYoloObb, 200, 100, 0, false);
  ASSERT_TRUE(obb);
  EXPECT_EQ(obb->objects[0].object.geometry, Geometry(Polygon{{{{20, 10}, {100, 10}, {100, 30}, {20, 30}}}}));
}

TEST(YoloLabelErrors, OutOfRangeZeroSizeAndCountsNameTheLine) {
  EXPECT_EQ(ParseError("0 0.5 0.5 0.2 0.2\n0 1.2 0.5 0.2 0.2\n"),
            "a.txt:line 2: YOLO coordinates are normalised to [0, 1], got 1.2 (centre x)");
  EXPECT_EQ(ParseError("0 0.5 0.5 0.2 -0.1\n"),
            "a.txt:line 1: YOLO coordinates are normalised to [0, 1], got -0.1 (height)");
  EXPECT_EQ(ParseError("0 0.5 0.5 0 0.2\n"), "a.txt:line 1: box has zero size (width 0, height 0.2)");
  EXPECT_EQ(ParseError("0 0.5 0.5 nan 0.2\n"), "a.txt:line 1: not a finite number: 'nan'");
  EXPECT_EQ(ParseError("0 0.5 0.5\n"),
            "a.txt:line 1: expected a class and a box (5 values, 6 with a confidence) or a polygon of 3 or more "
            "points, got 3 values");
  EXPECT_EQ(ParseError("0 0.1 0.1 0.5 0.1 0.5 0.3\n", Format::kYoloObb),
            "a.txt:line 1: expected a class and 4 corners (9 values, 10 with a confidence), got 7 values");
  EXPECT_EQ(ParseError("0 0.1 0.1 0.5 0.1 0.5 0.3 0.1 1.5\n", Format::kYoloObb),
            "a.txt:line 1: YOLO coordinates are normalised to [0, 1], got 1.5 (y of point 4)");
  EXPECT_EQ(ParseError("car 0.5 0.5 0.2 0.2\n"), "a.txt:line 1: expected an integer, got 'car'");
  EXPECT_EQ(ParseError("-1 0.5 0.5 0.2 0.2\n"), "a.txt:line 1: class index -1 is negative");
  EXPECT_EQ(ParseError("3 0.5 0.5 0.2 0.2\n", Format::kYolo, 3),
            "a.txt:line 1: class index 3 is not among the 3 names (0..2)");
}

// What each YOLO variant holds of `dataset` once written to `root`.
Dataset AsYoloHoldsIt(const Dataset& dataset, Format format, const fs::path& root) {
  const Capabilities caps = format == Format::kYolo      ? YoloCapabilities()
                            : format == Format::kYoloSeg ? YoloSegCapabilities()
                                                         : YoloObbCapabilities();
  Report report;
  Dataset out = PrepareForWrite(dataset, caps, format, report);
  out.root = root;
  std::map<int, int> ids;
  for (size_t k = 0; k < out.categories.size(); ++k) {
    ids[out.categories[k].id] = static_cast<int>(k) + 1;
    out.categories[k].id = static_cast<int>(k) + 1;
  }
  for (Sample& sample : out.samples) {
    if (sample.split.empty()) sample.split = "train";
    const fs::path image(sample.image_path);
    sample.image_path = ("images" / fs::path(sample.split) / image.filename()).generic_string();
    sample.channels = 3;
    sample.source_id.reset();
    for (Object& o : sample.objects) {
      o.category_id = ids[o.category_id];
      o.bbox.reset();
      o.area.reset();
      if (auto* polygon = std::get_if<Polygon>(&o.geometry))  // clipped to the image
        for (Point& p : polygon->rings[0]) p = Point(std::clamp(p.x, 0.0, 1.0 * sample.width), std::clamp(p.y, 0.0, 1.0 * sample.height));
    }
  }
  return testing::SortedByImagePath(out);
}

class YoloRoundTrip : public ::testing::TestWithParam<Format> {};

TEST_P(YoloRoundTrip, EveryGeometryKindComesBackAsTheVariantHoldsIt) {
  const Format format = GetParam();
  testing::TempDir dir;
  Dataset dataset = testing::FormatsTestDataset();
  testing::WriteTestImages(dataset, dir / "source");
  dataset.attributes["download"] = "https://example.com/data.zip";
  dataset.attributes["info"] = {{"version", "1.0"}, {"year", 2014}, {"flag", "true"}};  // strings stay strings
  WriteOptions write;
  write.format = format;
  Report report;
  ASSERT_TRUE(Write(dataset, dir / "yolo", write, report)) << report.ToText();
  EXPECT_TRUE(fs::exists(dir / "yolo" / "data.yaml"));
  EXPECT_TRUE(fs::exists(dir / "yolo" / "labels" / "val" / "b.txt"));
  EXPECT_TRUE(fs::exists(dir / "yolo" / "images" / "train" / "c.jpg"));
  EXPECT_EQ(report.CountOf("samples without a split written to the train split"), 1);
  EXPECT_EQ(report.CountOf("difficult flags dropped (not representable in " + std::string(DisplayName(format)) + ")"),
            1);

  Result<Format> detected = Detect(dir / "yolo");
  ASSERT_TRUE(detected) << detected.error().ToString();
  // A box-only dataset written as OBB or seg is told apart by its lines.
  EXPECT_EQ(*detected, format);
  Report read_report;
  Result<Dataset> back = Read(dir / "yolo", {}, read_report);
  ASSERT_TRUE(back) << back.error().ToString();
  testing::ExpectIdenticalDatasets(testing::SortedByImagePath(*back), AsYoloHoldsIt(dataset, format, dir / "yolo"), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Variants, YoloRoundTrip, ::testing::Values(Format::kYolo, Format::kYoloSeg, Format::kYoloObb),
                         [](const auto& info) {
                           std::string name = FormatName(info.param);
                           std::erase(name, '-');
                           return name;
                         });

TEST(YoloLayout, UltralyticsDatasetWithNamesListBackgroundImageAndRelativePath) {
  testing::TempDir dir;
  const fs::path root = dir / "datasets" / "coco8";
  Dataset images;
  for (const char* name : {"images/train/a.jpg", "images/train/bg.jpg", "images/val/c.png"}) {
    Sample sample;
    sample.image_path = name;
    sample.width = 40;
    sample.height = 20;
    images.samples.push_back(sample);
  }
  testing::WriteTestImages(images, root);
  testing::WriteText(root / "labels" / "train" / "a.txt", "1 0.5 0.5 0.5 0.5\n");
  testing::WriteText(root / "labels" / "val" / "c.txt", "0 0.25 0.25 0.5 0.5 0.9\n");
  testing::WriteText(root / "labels" / "val" / "orphan.txt", "0 0.5 0.5 0.5 0.5\n");
  testing::WriteText(root / "coco8.yaml",
                     "path: .\ntrain: images/train\nval: images/val\ntest:\nnames: [person, 'bicycle']\n"
                     "download: https://example.com/coco8.zip\n");
  Report report;
  ReadOptions read;
  read.format = Format::kYolo;
  Result<Dataset> dataset = Read(root / "coco8.yaml", read, report);
  ASSERT_TRUE(dataset) << dataset.error().ToString();
  ASSERT_EQ(dataset->samples.size(), 3u);
  EXPECT_EQ(dataset->categories, (std::vector<Category>{{1, "person", "", {}}, {2, "bicycle", "", {}}}));
  EXPECT_EQ(dataset->samples[0].objects.at(0).category_id, 2);
  EXPECT_EQ(dataset->samples[0].objects[0].geometry, Geometry(Box{10, 5, 30, 15}));
  EXPECT_EQ(dataset->samples[1].image_path, "images/train/bg.jpg");
  EXPECT_TRUE(dataset->samples[1].objects.empty());  // a background image
  EXPECT_EQ(dataset->samples[2].split, "val");
  EXPECT_EQ(dataset->samples[2].objects.at(0).score, 0.9);
  EXPECT_EQ(dataset->attributes.at("download"), "https://example.com/coco8.zip");
  EXPECT_EQ(report.CountOf("label files without an image (left out)"), 1);
}

TEST(YoloLayoutErrors, DataYamlProblemsNameTheLine) {
  testing::TempDir dir;
  fs::create_directories(dir / "images" / "train");
  testing::WriteText(dir / "data.yaml", "train: images/train\nnames: [a, b\n");
  Report report;
  Result<Dataset> bad = ReadYolo(dir / "data.yaml", {}, report);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(), (dir / "data.yaml").string() + ":line 3, column 1: invalid YAML: end of sequence flow not found");
  testing::WriteText(dir / "data.yaml", "train: images/train\nnc: 3\nnames: [a, b]\n");
  bad = ReadYolo(dir / "data.yaml", {}, report);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(), (dir / "data.yaml").string() + ":line 2: nc is 3 but names has 2 classes");
}

TEST(YoloLayoutErrors, LabelOfAMissingClassNamesTheFileAndLine) {
  testing::TempDir dir;
  Dataset images;
  Sample sample;
  sample.image_path = "images/train/a.jpg";
  sample.width = sample.height = 8;
  images.samples.push_back(sample);
  testing::WriteTestImages(images, dir.path());
  testing::WriteText(dir / "labels" / "train" / "a.txt", "0 0.5 0.5 0.5 0.5\n2 0.5 0.5 0.5 0.5\n");
  testing::WriteText(dir / "data.yaml", "train: images/train\nval: images/train\nnames: {0: a, 1: b}\n");
  Report report;
  Result<Dataset> bad = ReadYolo(dir.path(), {}, report);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(),
            (dir / "labels" / "train" / "a.txt").string() + ":line 2: class index 2 is not among the 2 names (0..1)");
}

}  // namespace
}  // namespace graspkit::formats
