// SPDX-License-Identifier: MIT
#include "formats/coco.h"

#include <gtest/gtest.h>

#include "core/geometry_ops.h"
#include "core/rle.h"
#include "tests/formats/generated_datasets.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

// Two images, sparse category ids, every kind of segmentation, extra keys at every level.
const char* const kInstances = R"({
  "info": {"year": 2024, "description": "test"},
  "licenses": [{"id": 1, "name": "CC"}],
  "images": [
    {"id": 42, "file_name": "a/000042.jpg", "width": 8, "height": 6, "license": 1},
    {"id": 7, "file_name": "000007.png", "width": 4, "height": 3}
  ],
  "categories": [
    {"id": 90, "name": "toothbrush", "supercategory": "indoor"},
    {"id": 1, "name": "person", "supercategory": "person", "keypoints": ["nose", "eye"], "skeleton": [[1, 2]]}
  ],
  "annotations": [
    {"id": 5, "image_id": 42, "category_id": 90, "bbox": [1, 1.5, 3, 2], "area": 4.25, "iscrowd": 0,
     "segmentation": [[1, 1.5, 4, 1.5, 4, 3.5], [5, 5, 6, 5, 6, 6]]},
    {"id": 6, "image_id": 42, "category_id": 1, "bbox": [0, 0, 2, 2], "area": 3, "iscrowd": 1,
     "segmentation": {"counts": [2, 2, 4, 2, 38], "size": [6, 8]}},
    {"id": 7, "image_id": 7, "category_id": 1, "bbox": [0.5, 0.5, 2, 1], "area": 2, "iscrowd": 0,
     "keypoints": [1, 1, 2, 2, 1, 1], "num_keypoints": 2, "extra": {"k": [1, "x"]}},
    {"id": 8, "image_id": 42, "category_id": 90, "bbox": [2, 2, 1, 1], "area": 1, "iscrowd": 0,
     "segmentation": [], "attributes": {"occluded": true, "track_id": 3, "colour": "red"}}
  ]
})";

Dataset MustParse(const std::string& text, Report& report, ReadOptions options = {}) {
  Result<Dataset> dataset = ParseCoco(text, "in.json", options, report);
  EXPECT_TRUE(dataset) << dataset.error().ToString();
  return dataset ? std::move(*dataset) : Dataset{};
}

std::string ParseError(const std::string& text, ReadOptions options = {}) {
  Report report;
  Result<Dataset> dataset = ParseCoco(text, "in.json", options, report);
  EXPECT_FALSE(dataset);
  return dataset ? "" : dataset.error().ToString();
}

TEST(CocoRead, ImagesCategoriesAndExtraKeys) {
  Report report;
  const Dataset dataset = MustParse(kInstances, report);
  ASSERT_EQ(dataset.samples.size(), 2u);
  EXPECT_EQ(dataset.samples[0].image_path, "a/000042.jpg");
  EXPECT_EQ(dataset.samples[0].source_id, 42);
  EXPECT_EQ(dataset.samples[0].width, 8);
  EXPECT_EQ(dataset.samples[0].height, 6);
  EXPECT_EQ(dataset.samples[0].attributes.at("license"), 1);
  ASSERT_EQ(dataset.categories.size(), 2u);
  EXPECT_EQ(dataset.categories[0].id, 90);
  EXPECT_EQ(dataset.categories[0].supercategory, "indoor");
  EXPECT_EQ(dataset.categories[1].attributes.at("skeleton"), nlohmann::json::parse("[[1, 2]]"));
  EXPECT_EQ(dataset.attributes.at("info").at("year"), 2024);
  EXPECT_EQ(dataset.attributes.at("licenses").size(), 1u);
}

TEST(CocoRead, NullSupercategoryIsNone) {
  // labelme2coco writes "supercategory": null; a number is still an error.
  Report report;
  const Dataset dataset = MustParse(
      R"({"images": [], "categories": [{"id": 1, "name": "cup", "supercategory": null}], "annotations": []})", report);
  ASSERT_EQ(dataset.categories.size(), 1u);
  EXPECT_EQ(dataset.categories[0].supercategory, "");
  EXPECT_TRUE(dataset.categories[0].attributes.empty());
  EXPECT_EQ(ParseError(R"({"images": [], "categories": [{"id": 1, "name": "cup", "supercategory": 3}]})"),
            "in.json:$.categories[0].supercategory: expected a string, got a number");
}

TEST(CocoRead, AnnotationGeometryAreaAndFlags) {
  Report report;
  const Dataset dataset = MustParse(kInstances, report);
  const std::vector<Object>& objects = dataset.samples[0].objects;
  ASSERT_EQ(objects.size(), 3u);

  const Polygon& polygon = std::get<Polygon>(objects[0].geometry);
  ASSERT_EQ(polygon.rings.size(), 2u);
  EXPECT_EQ(polygon.rings[0], (std::vector<Point>{{1, 1.5}, {4, 1.5}, {4, 3.5}}));
  EXPECT_EQ(objects[0].bbox, (Box{1, 1.5, 4, 3.5}));
  EXPECT_EQ(objects[0].area, 4.25);  // carried, not the polygon's area
  EXPECT_EQ(objects[0].attributes.at("coco:id"), 5);

  const Mask& mask = std::get<Mask>(objects[1].geometry);
  EXPECT_EQ(mask.height, 6);
  EXPECT_EQ(mask.width, 8);
  EXPECT_EQ(mask.counts, (std::vector<uint32_t>{2, 2, 4, 2, 38}));
  EXPECT_TRUE(objects[1].iscrowd);

  // An empty segmentation list: the geometry is the bbox and the [] is kept for writing.
  EXPECT_EQ(objects[2].geometry, Geometry(Box{2, 2, 3, 3}));
  EXPECT_FALSE(objects[2].bbox);
  EXPECT_TRUE(objects[2].occluded);
  EXPECT_EQ(objects[2].track_id, 3);
  EXPECT_EQ(objects[2].attributes.at("attributes"), nlohmann::json::parse(R"({"colour": "red"})"));
  EXPECT_EQ(objects[2].attributes.at("coco:empty_segmentation"), true);

  const Object& person = dataset.samples[1].objects.at(0);
  EXPECT_EQ(person.geometry, Geometry(Box{0.5, 0.5, 2.5, 1.5}));
  ASSERT_TRUE(person.keypoints);
  EXPECT_EQ(person.keypoints->points, (std::vector<Point>{{1, 1}, {2, 1}}));
  EXPECT_EQ(person.keypoints->visibility, (std::vector<int>{2, 1}));
  EXPECT_EQ(person.attributes.at("num_keypoints"), 2);
  EXPECT_EQ(person.attributes.at("extra"), nlohmann::json::parse(R"({"k": [1, "x"]})"));
}

TEST(CocoRead, CompressedRleEqualsUncompressed) {
  const Mask mask{6, 8, {2, 2, 4, 2, 38}};
  std::string text = kInstances;
  const std::string plain = R"({"counts": [2, 2, 4, 2, 38], "size": [6, 8]})";
  const nlohmann::json compressed = {{"counts", rle::Compress(mask)}, {"size", {6, 8}}};
  text.replace(text.find(plain), plain.size(), compressed.dump());
  Report report;
  const Dataset dataset = MustParse(text, report);
  EXPECT_EQ(std::get<Mask>(dataset.samples[0].objects[1].geometry), mask);
}

TEST(CocoWrite, ReadWriteReadIsEqual) {
  Report report;
  const Dataset dataset = MustParse(kInstances, report);
  Report write_report;
  Result<std::string> text = FormatCoco(dataset, {}, write_report);
  ASSERT_TRUE(text) << text.error().ToString();
  testing::ExpectIdenticalDatasets(MustParse(*text, report), dataset);
  EXPECT_EQ(write_report.counts().size(), 0u) << write_report.ToText();
}

TEST(CocoWrite, CrowdMasksUncompressedOthersCompressedByDefault) {
  Dataset dataset = testing::FormatsTestDataset();
  Report report;
  Result<std::string> text = FormatCoco(dataset, {}, report);
  ASSERT_TRUE(text);
  const nlohmann::json doc = nlohmann::json::parse(*text);
  int crowd = 0, other = 0;
  for (const nlohmann::json& a : doc["annotations"]) {
    if (!a.contains("segmentation") || !a["segmentation"].is_object()) continue;
    if (a["iscrowd"] == 1) crowd += a["segmentation"]["counts"].is_array();
    else other += a["segmentation"]["counts"].is_string();
  }
  EXPECT_GT(crowd, 0);
  EXPECT_GT(other, 0);
}

// What a COCO file can hold of `dataset`, as the writer documents it.
Dataset AsCocoHoldsIt(const Dataset& dataset) {
  Dataset out = dataset;
  int64_t next_id = 1;
  for (Sample& sample : out.samples) {
    sample.split.clear();
    sample.channels = 0;
    std::vector<Object> kept;
    for (Object object : sample.objects) {
      const Geometry original = object.geometry;
      if (std::holds_alternative<Polyline>(original) || std::holds_alternative<PointSet>(original)) continue;
      if (const auto* rotated = std::get_if<RotatedBox>(&original)) object.geometry = PolygonOf(*rotated);
      if (const auto* circle = std::get_if<Circle>(&original)) object.geometry = PolygonOf(*circle, 32);
      if (const auto* grasp = std::get_if<Grasp>(&original)) {
        const std::array<Point, 4> corners = Corners(*grasp);
        object.geometry = Polygon{{std::vector<Point>(corners.begin(), corners.end())}};
      }
      if (!std::holds_alternative<Box>(original) && !object.bbox) object.bbox = BoundingBox(original);
      if (!object.area) object.area = Area(object.geometry);  // of what is written
      object.grasps.clear();
      object.attributes["coco:id"] = next_id++;
      if (object.keypoints) {
        int labelled = 0;
        for (int v : object.keypoints->visibility) labelled += v > 0;
        object.attributes["num_keypoints"] = labelled;
      }
      kept.push_back(object);
    }
    sample.objects = kept;
  }
  return out;
}

// The annotations are formatted without a JSON tree: the text must be what nlohmann's dump
// of the record gives, key order, numbers, flags merged into "attributes", extra keys
// after them and the clashing or private ones left out.
TEST(CocoWrite, AnnotationRecordTextIsNlohmannsDump) {
  Dataset dataset;
  dataset.categories.push_back(Category{3, "cup", "", {}});
  Sample sample;
  sample.image_path = "a.jpg";
  sample.width = 64;
  sample.height = 48;
  Object object;
  object.category_id = 3;
  object.geometry = Polygon{{{{1, 2}, {10.5, 2}, {10.5, 1e-7}}, {{20, 20}, {30, 20}, {30, 30.25}}}};
  object.area = 12.0;
  object.difficult = true;
  object.group_id = 4;
  object.score = 0.1 + 0.2;
  object.keypoints = PointSet{{{3, 4}, {5, 6}}, {2, 0}};
  object.attributes["attributes"] = {{"colour", "red"}, {"difficult", false}};
  object.attributes["area"] = 99;        // a key the record has: not written twice
  object.attributes["coco:id"] = 17;     // a private hint: the id, not a key
  object.attributes["note \"x\""] = nlohmann::json::array({1.5, "\u00e9"});
  sample.objects.push_back(object);
  dataset.samples.push_back(sample);
  Report report;
  Result<std::string> text = FormatCoco(dataset, {}, report);
  ASSERT_TRUE(text) << text.error().ToString();
  const nlohmann::json doc = nlohmann::json::parse(*text);
  const std::string annotation = nlohmann::ordered_json::parse(*text)["annotations"][0].dump();
  EXPECT_EQ(annotation,
            R"({"id":17,"image_id":1,"category_id":3,"segmentation":[[1.0,2.0,10.5,2.0,10.5,1e-07],[20.0,20.0,30.0,)"
            R"(20.0,30.0,30.25]],"bbox":[1.0,1e-07,29.0,30.2499999],"area":12.0,"iscrowd":0,"keypoints":[3.0,4.0,2,5.0,)"
            R"(6.0,0],"num_keypoints":1,"attributes":{"colour":"red","difficult":true,"group_id":4},)"
            R"("score":0.30000000000000004,"note \"x\"":[1.5,"é"]})");
  // And the file's own bytes hold the record as written (parse and dump change nothing).
  EXPECT_NE(text->find(annotation), std::string::npos);
}

// Image and category records are formatted without a JSON tree too: the text must be
// nlohmann's dump of the record built key by key.
TEST(CocoWrite, ImageAndCategoryRecordTextIsNlohmannsDump) {
  Dataset dataset;
  Category cup{3, "cup \"big\"", "", {}};
  cup.attributes["supercategory"] = "kitchen";  // kept: the category has none of its own
  cup.attributes["colour"] = nlohmann::json::array({"red", 1});
  Category mug{5, "mug", "kitchen", {}};
  mug.attributes["supercategory"] = "other";  // a key the record has: not written twice
  dataset.categories = {cup, mug};
  Sample sample;
  sample.image_path = "caf\u00e9/a b.jpg";
  sample.width = 64;
  sample.height = 48;
  sample.attributes["width"] = 99;  // a key the record has
  sample.attributes["coco:id"] = 7;  // a private hint
  sample.attributes["license"] = 1;
  sample.attributes["big"] = uint64_t{18446744073709551615u};
  sample.attributes["ratio"] = 0.1 + 0.2;
  sample.attributes["checked"] = true;
  sample.attributes["none"] = nullptr;
  sample.attributes["source"] = {{"database", "The VOC2007 Database"}, {"image", "flickr"}};
  sample.attributes["tab\there"] = "line\nbreak";
  dataset.samples.push_back(sample);
  Report report;
  Result<std::string> text = FormatCoco(dataset, {}, report);
  ASSERT_TRUE(text) << text.error().ToString();
  const nlohmann::ordered_json doc = nlohmann::ordered_json::parse(*text);
  nlohmann::ordered_json image;
  image["id"] = 1;  // the sample has no source id: numbered from 1
  image["file_name"] = sample.image_path;
  image["width"] = 64;
  image["height"] = 48;
  for (const auto& [name, value] : sample.attributes)
    if (name != "width" && name != "coco:id") image[name] = value;
  EXPECT_EQ(doc["images"][0].dump(), image.dump());
  EXPECT_NE(text->find(image.dump()), std::string::npos);
  EXPECT_NE(text->find(R"({"id":3,"name":"cup \"big\"","colour":["red",1],"supercategory":"kitchen"})"), std::string::npos)
      << *text;
  EXPECT_NE(text->find(R"({"id":5,"name":"mug","supercategory":"kitchen"})"), std::string::npos) << *text;
}

// A file of several megabytes is formatted in blocks: the file holds the same bytes as the
// text in one string, for a single file and for a folder layout's split file.
TEST(CocoWrite, FileWrittenInBlocksIsTheWholeText) {
  Dataset dataset;
  dataset.categories.push_back(Category{1, "cup", "", {}});
  for (int i = 0; i < 6000; ++i) {
    Sample sample;
    sample.image_path = "img" + std::to_string(i) + ".jpg";
    sample.width = 640;
    sample.height = 480;
    for (int k = 0; k < 4; ++k) {
      Object object;
      object.category_id = 1;
      const double x = i % 600 + k * 0.25, y = k * 10 + 0.5;
      object.geometry = Polygon{{{{x, y}, {x + 30.125, y}, {x + 30.125, y + 20}, {x, y + 20}}}};
      object.attributes["note"] = "object " + std::to_string(k);
      sample.objects.push_back(object);
    }
    dataset.samples.push_back(sample);
  }
  Report report;
  Result<std::string> text = FormatCoco(dataset, {}, report);
  ASSERT_TRUE(text) << text.error().ToString();
  ASSERT_GT(text->size(), 3u << 20);  // several blocks
  testing::TempDir tmp;
  WriteOptions options;
  options.format = Format::kCoco;
  options.images = ImageMode::kNone;
  Report write_report;
  ASSERT_TRUE(Write(dataset, tmp / "one.json", options, write_report));
  EXPECT_TRUE(testing::ReadText(tmp / "one.json") == *text);
  ASSERT_TRUE(Write(dataset, tmp / "folder", options, write_report));
  EXPECT_TRUE(testing::ReadText(tmp / "folder" / "annotations" / "instances_default.json") == *text);
}

TEST(CocoWrite, RoundTripOfEveryGeometryKindAndFlag) {
  const Dataset dataset = testing::FormatsTestDataset();
  Report report;
  Result<std::string> text = FormatCoco(dataset, {}, report);
  ASSERT_TRUE(text) << text.error().ToString();
  Report read_report;
  const Dataset back = MustParse(*text, read_report);
  // What COCO holds comes back exactly (shortest round-trip decimals); the rest is counted.
  testing::ExpectIdenticalDatasets(back, AsCocoHoldsIt(dataset));
  EXPECT_EQ(report.CountOf("rotated boxes written as polygons (exact)"), 1);
  EXPECT_EQ(report.CountOf("circles approximated by 32-gon polygons"), 1);
  EXPECT_EQ(report.CountOf("grasps written as polygons (their rectangle)"), 1);
  EXPECT_EQ(report.CountOf("polylines not representable in COCO: dropped"), 1);
  EXPECT_EQ(report.CountOf("point sets not representable in COCO: dropped"), 1);
  EXPECT_EQ(report.CountOf("grasps on objects dropped (not representable in COCO)"), 2);
}

TEST(CocoWrite, ImageAndAnnotationIdsRenumberedWhenNotUnique) {
  Dataset dataset = testing::FormatsTestDataset();
  dataset.samples[1].source_id = dataset.samples[0].source_id;
  EXPECT_EQ(CocoImageIds(dataset), (std::vector<int64_t>{1, 2, 3}));
  dataset.samples[1].source_id = 1000;
  EXPECT_EQ(CocoImageIds(dataset)[1], 1000);
}

// One test per kind of bad input, each with its exact message.
TEST(CocoReadErrors, SyntaxErrorNamesLineAndColumn) {
  EXPECT_EQ(ParseError("{\"images\": [\n  {\"id\": 1, \"bbox\": [NaN, 1, 2, 3]}]}"),
            "in.json:line 2, column 22: invalid JSON: syntax error while parsing value - invalid literal; "
            "last read: '\"bbox\": [N'");
}

TEST(CocoReadErrors, WrongTypesNameTheJsonPath) {
  EXPECT_EQ(ParseError(R"({"images": [{"id": "1", "file_name": "a.jpg"}], "categories": []})"),
            "in.json:$.images[0].id: expected an integer, got a string");
  EXPECT_EQ(ParseError(R"({"images": [{"id": 1.5, "file_name": "a.jpg"}], "categories": []})"),
            "in.json:$.images[0].id: expected an integer, got 1.5");
  EXPECT_EQ(ParseError(R"({"images": {}, "categories": []})"), "in.json:$.images: expected an array, got an object");
  EXPECT_EQ(ParseError(R"([])"),
            "in.json:$: expected a COCO instances object, got an array (a results file is read against its "
            "ground truth)");
  EXPECT_EQ(ParseError(R"({"images": [{"id": 1, "file_name": "a.jpg"}], "categories": [{"id": 1, "name": "a"}],
      "annotations": [{"image_id": 1, "category_id": 1, "bbox": [0, 0, "2", 3]}]})"),
            "in.json:$.annotations[0].bbox[2]: expected a number, got a string");
  EXPECT_EQ(ParseError(R"({"images": [{"id": 1, "file_name": "a.jpg"}], "categories": [{"id": 1, "name": "a"}],
      "annotations": [{"image_id": 1, "category_id": 1, "bbox": [0, 0, 2, 3], "iscrowd": 2}]})"),
            "in.json:$.annotations[0].iscrowd: expected 0 or 1, got 2");
  EXPECT_EQ(ParseError(R"({"images": [{"id": 1, "file_name": "a.jpg"}], "categories": [{"id": 1, "name": "a"}],
      "annotations": [{"image_id": 1, "category_id": 1, "segmentation": [1, 2, 3, 4, 5, 6]}]})"),
            "in.json:$.annotations[0].segmentation[0]: expected an array, got a number");
}

TEST(CocoReadErrors, MissingKeys) {
  EXPECT_EQ(ParseError(R"({"categories": []})"), "in.json:$: missing \"images\"");
  EXPECT_EQ(ParseError(R"({"images": [{"id": 1}], "categories": []})"), "in.json:$.images[0]: missing \"file_name\"");
  EXPECT_EQ(ParseError(R"({"images": [{"id": 1, "file_name": "a.jpg"}], "categories": [{"id": 1, "name": "a"}],
      "annotations": [{"image_id": 1, "category_id": 1}]})"),
            "in.json:$.annotations[0]: no \"bbox\" and no \"segmentation\"");
}

TEST(CocoReadErrors, ZeroSizeBoxes) {
  EXPECT_EQ(ParseError(R"({"images": [{"id": 1, "file_name": "a.jpg"}], "categories": [{"id": 1, "name": "a"}],
      "annotations": [{"image_id": 1, "category_id": 1, "bbox": [5, 5, 0, 3]}]})"),
            "in.json:$.annotations[0].bbox: box has zero or negative size (width 0, height 3)");
}

TEST(CocoReadErrors, UnknownAndDuplicateIds) {
  const std::string head = R"({"images": [{"id": 1, "file_name": "a.jpg"}], "categories": [{"id": 3, "name": "a"}],)";
  EXPECT_EQ(ParseError(head + R"("annotations": [{"image_id": 2, "category_id": 3, "bbox": [0, 0, 1, 1]}]})"),
            "in.json:$.annotations[0].image_id: image id 2 is not in $.images");
  EXPECT_EQ(ParseError(head + R"("annotations": [{"image_id": 1, "category_id": 4, "bbox": [0, 0, 1, 1]}]})"),
            "in.json:$.annotations[0].category_id: category id 4 is not in $.categories");
  EXPECT_EQ(ParseError(R"({"images": [{"id": 1, "file_name": "a.jpg"}, {"id": 1, "file_name": "b.jpg"}],
      "categories": []})"),
            "in.json:$.images[1].id: duplicate image id 1");
  EXPECT_EQ(ParseError(R"({"images": [], "categories": [{"id": 1, "name": "a"}, {"id": 1, "name": "b"}]})"),
            "in.json:$.categories[1].id: duplicate category id 1");
}

// pycocotools evaluates a mask at its own size when it differs from its image's; so does
// graspkit, counting it.
TEST(CocoRead, RleOfAnotherSizeThanItsImageIsKeptAndCounted) {
  Report report;
  auto dataset = ParseCoco(
      R"({"images": [{"id": 1, "file_name": "a.jpg", "width": 4, "height": 2}], "categories": [{"id": 1, "name": "a"}],
      "annotations": [{"image_id": 1, "category_id": 1, "bbox": [0, 0, 1, 1], "segmentation": {"counts": [8], "size": [4, 2]}}]})",
      "in.json", {}, report);
  ASSERT_TRUE(dataset) << dataset.error().ToString();
  const Mask& mask = std::get<Mask>(dataset->samples[0].objects[0].geometry);
  EXPECT_EQ(mask.height, 4);
  EXPECT_EQ(mask.width, 2);
  EXPECT_EQ(report.CountOf("RLE masks whose size differs from their image's (kept at their own size: IoU -1 against "
                           "masks of another size, as pycocotools)"),
            1);
}

TEST(CocoReadErrors, BadPolygonsRleAndKeypoints) {
  const std::string head =
      R"({"images": [{"id": 1, "file_name": "a.jpg", "width": 4, "height": 2}], "categories": [{"id": 1, "name": "a"}],
      "annotations": [{"image_id": 1, "category_id": 1, "bbox": [0, 0, 1, 1], )";
  EXPECT_EQ(ParseError(head + R"("segmentation": [[1, 2, 3]]}]})"),
            "in.json:$.annotations[0].segmentation[0]: a polygon needs pairs of coordinates [x1, y1, ...], found 3 "
            "numbers");
  EXPECT_EQ(ParseError(head + R"("segmentation": {"counts": [-1, 9], "size": [2, 4]}}]})"),
            "in.json:$.annotations[0].segmentation.counts[0]: bad run length -1");
  EXPECT_EQ(ParseError(head + R"("keypoints": [1, 2, 3]}]})"),
            "in.json:$.annotations[0].keypoints[2]: keypoint visibility must be 0, 1 or 2, found 3");
  EXPECT_EQ(ParseError(head + R"("keypoints": [1, 2]}]})"),
            "in.json:$.annotations[0].keypoints: keypoints come in triples [x, y, v, ...], found 2 numbers");
}

TEST(CocoReadErrors, LenientSkipsAndCountsBadAnnotations) {
  const std::string text = R"({"images": [{"id": 1, "file_name": "a.jpg"}], "categories": [{"id": 1, "name": "a"}],
      "annotations": [{"image_id": 9, "category_id": 1, "bbox": [0, 0, 1, 1]},
                      {"image_id": 1, "category_id": 1, "bbox": [0, 0, 1, 1]}]})";
  ReadOptions options;
  options.lenient = true;
  Report report;
  const Dataset dataset = MustParse(text, report, options);
  EXPECT_EQ(dataset.ObjectCount(), 1u);
  EXPECT_EQ(report.CountOf("bad records skipped (--lenient)"), 1);
  ASSERT_EQ(report.warnings().size(), 1u);
  EXPECT_EQ(report.warnings()[0], "skipped: in.json:$.annotations[0].image_id: image id 9 is not in $.images");
}

TEST(CocoRead, FileNotFound) {
  Report report;
  Result<Dataset> dataset = ReadCoco("/nonexistent/instances.json", {}, report);
  ASSERT_FALSE(dataset);
  EXPECT_EQ(dataset.error().ToString(), "/nonexistent/instances.json: file not found");
}

TEST(CocoRead, ImageRootFromTheFolderLayout) {
  testing::TempDir dir;
  fs::create_directories(dir / "val2017");
  fs::create_directories(dir / "annotations");
  testing::WriteText(dir / "annotations" / "instances_val2017.json", R"({"images": [], "categories": []})");
  Report report;
  Result<Dataset> dataset = ReadCoco(dir / "annotations" / "instances_val2017.json", {}, report);
  ASSERT_TRUE(dataset) << dataset.error().ToString();
  EXPECT_EQ(dataset->root, dir / "val2017");
}

}  // namespace
}  // namespace graspkit::formats
