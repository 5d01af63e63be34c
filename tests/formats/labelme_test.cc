// SPDX-License-Identifier: MIT
// LabelMe JSON: every shape_type, group_id merging, flags and extra keys, imageData.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/geometry_ops.h"
#include "core/rle.h"
#include "formats/base64.h"
#include "formats/format.h"
#include "formats/labelme.h"
#include "formats/labelme_format.h"
#include "tests/formats/fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

using nlohmann::json;
using testing::SameGeometry;
using testing::TempDir;

json Shape(const std::string& label, const std::string& type, json points, json group_id = nullptr) {
  return {{"label", label}, {"points", std::move(points)}, {"group_id", std::move(group_id)},
          {"shape_type", type},  {"flags", json::object()}};
}

json File(json shapes, int height = 48, int width = 64) {
  return {{"version", "5.4.1"}, {"flags", json::object()}, {"shapes", std::move(shapes)},
          {"imagePath", "x.png"}, {"imageData", nullptr}, {"imageHeight", height}, {"imageWidth", width}};
}

Result<ParsedLabelMe> Parse(const json& file, Report& report) {
  return ParseLabelMe(file.dump(), "x.json", "/nonexistent", false, report);
}

std::string PngBase64(const cv::Mat& patch) {
  std::vector<uchar> png;
  cv::imencode(".png", patch, png);
  return EncodeBase64(std::string(png.begin(), png.end()));
}

TEST(Base64, EncodesAndDecodesRfcVectors) {
  EXPECT_EQ(EncodeBase64("Man"), "TWFu");
  EXPECT_EQ(EncodeBase64("Ma"), "TWE=");
  EXPECT_EQ(EncodeBase64("M"), "TQ==");
  EXPECT_EQ(DecodeBase64("TWE="), "Ma");
  EXPECT_EQ(DecodeBase64("TQ"), "M");
  EXPECT_FALSE(DecodeBase64("T!=="));
}

TEST(LabelMe, ReadsEveryShapeType) {
  cv::Mat patch = cv::Mat::zeros(3, 4, CV_8U);
  patch.at<uint8_t>(0, 0) = 255;
  patch.at<uint8_t>(2, 3) = 255;
  json mask = Shape("bowl", "mask", {{10, 20}, {13, 22}});
  mask["mask"] = PngBase64(patch);
  json old = {{"label", "cup"}, {"points", {{0, 0}, {4, 0}, {4, 4}}}};  // labelme 3: no shape_type
  const json file = File({Shape("cup", "rectangle", {{20, 30}, {2, 3}}),
                          Shape("cup", "polygon", {{0, 0}, {4, 0}, {4, 4}}),
                          Shape("pen", "oriented_rectangle", {{10, 10}, {20, 10}, {20, 14}, {10, 14}}),
                          Shape("pen", "oriented_rectangle", {{10, 10}, {20, 10}, {22, 14}, {10, 14}}),
                          Shape("bowl", "circle", {{30, 20}, {33, 24}}),
                          Shape("cable", "line", {{1, 1}, {5, 5}}),
                          Shape("cable", "linestrip", {{1, 1}, {5, 5}}),
                          Shape("tip", "point", {{7, 8}}),
                          Shape("tips", "points", {{7, 8}, {9, 10}}),
                          mask,
                          old});
  Report report;
  const Result<ParsedLabelMe> parsed = Parse(file, report);
  ASSERT_TRUE(parsed) << parsed.error().ToString();
  const auto& o = parsed->sample.objects;
  ASSERT_EQ(o.size(), 11u);
  EXPECT_TRUE(SameGeometry(o[0].geometry, Box{2, 3, 20, 30}, 0));  // corners in any order
  EXPECT_TRUE(SameGeometry(o[1].geometry, Polygon{{{{0, 0}, {4, 0}, {4, 4}}}}, 0));
  EXPECT_TRUE(SameGeometry(o[2].geometry, RotatedBox{15, 12, 10, 4, 0}, 1e-12));
  EXPECT_EQ(KindOf(o[3].geometry), GeometryKind::kPolygon) << "not a rectangle: kept as drawn";
  EXPECT_EQ(o[3].attributes.at("labelme:shape_type"), "oriented_rectangle");
  EXPECT_TRUE(SameGeometry(o[4].geometry, Circle{{30, 20}, 5}, 1e-12));
  EXPECT_TRUE(SameGeometry(o[5].geometry, Polyline{{{1, 1}, {5, 5}}}, 0));
  EXPECT_EQ(o[6].attributes.at("labelme:shape_type"), "linestrip");
  EXPECT_TRUE(SameGeometry(o[7].geometry, PointSet{{{7, 8}}, {}}, 0));
  EXPECT_TRUE(SameGeometry(o[8].geometry, PointSet{{{7, 8}, {9, 10}}, {}}, 0));
  const Mask& m = std::get<Mask>(o[9].geometry);
  EXPECT_EQ(rle::Area(m), 2);
  const cv::Mat dense = rle::Decode(m);
  EXPECT_EQ(dense.at<uint8_t>(20, 10), 1);
  EXPECT_EQ(dense.at<uint8_t>(22, 13), 1);
  EXPECT_EQ(KindOf(o[10].geometry), GeometryKind::kPolygon);
  EXPECT_EQ(parsed->sample.attributes.at("labelme:version"), "5.4.1");
}

TEST(LabelMe, MergesShapesSharingLabelAndGroupId) {
  const json file = File({Shape("person", "polygon", {{0, 0}, {4, 0}, {4, 4}}, 1),
                          Shape("person", "polygon", {{10, 0}, {14, 0}, {14, 4}}),  // no group: alone
                          Shape("person", "rectangle", {{20, 20}, {30, 30}}, 1),
                          Shape("dog", "polygon", {{0, 10}, {4, 10}, {4, 14}}, 1),  // other label
                          Shape("person", "line", {{0, 0}, {9, 9}}, 1)});            // lines stay apart
  Report report;
  const Result<ParsedLabelMe> parsed = Parse(file, report);
  ASSERT_TRUE(parsed) << parsed.error().ToString();
  const auto& o = parsed->sample.objects;
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(parsed->class_names[0], "person");
  EXPECT_EQ(o[0].group_id, 1);
  EXPECT_TRUE(SameGeometry(o[0].geometry,
                           Polygon{{{{0, 0}, {4, 0}, {4, 4}}, {{20, 20}, {30, 20}, {30, 30}, {20, 30}}}}, 0));
  EXPECT_EQ(o[1].group_id, std::nullopt);
  EXPECT_EQ(parsed->class_names[2], "dog");
  EXPECT_EQ(KindOf(o[3].geometry), GeometryKind::kPolyline);
  EXPECT_EQ(o[3].group_id, 1);
  EXPECT_EQ(report.CountOf("LabelMe shapes merged into instances by group_id"), 2);

  // Written back: one shape per ring, the rectangle a rectangle again, one group_id.
  Dataset dataset;
  Sample sample = parsed->sample;
  for (size_t k = 0; k < sample.objects.size(); ++k)
    sample.objects[k].category_id = dataset.AddCategory(parsed->class_names[k]);
  const nlohmann::ordered_json out = FormatLabelMe(sample, dataset, {"x.png", std::nullopt}, report);
  ASSERT_EQ(out["shapes"].size(), 5u);
  EXPECT_EQ(out["shapes"][1]["shape_type"], "rectangle");
  EXPECT_EQ(out["shapes"][1]["points"], json({{20.0, 20.0}, {30.0, 30.0}}));
  EXPECT_EQ(out["shapes"][0]["group_id"], 1);
  EXPECT_EQ(out["shapes"][1]["group_id"], 1);
}

TEST(LabelMe, MergesMasksWithPolygonsAsOneMask) {
  cv::Mat patch = cv::Mat::ones(2, 2, CV_8U) * 255;
  json mask = Shape("cup", "mask", {{0, 0}, {1, 1}}, 3);
  mask["mask"] = PngBase64(patch);
  const json file = File({mask, Shape("cup", "rectangle", {{10, 10}, {12, 12}}, 3)}, 20, 20);
  Report report;
  const Result<ParsedLabelMe> parsed = Parse(file, report);
  ASSERT_TRUE(parsed) << parsed.error().ToString();
  ASSERT_EQ(parsed->sample.objects.size(), 1u);
  const Mask& m = std::get<Mask>(parsed->sample.objects[0].geometry);
  EXPECT_EQ(rle::Area(m), 4 + 4);
  EXPECT_EQ(report.CountOf("LabelMe shapes rasterised to merge with masks in their group"), 1);
}

TEST(LabelMe, KeepsFlagsDescriptionAndUnknownKeys) {
  json shape = Shape("cup", "rectangle", {{1, 1}, {5, 5}});
  shape["flags"] = {{"difficult", true}, {"occluded", false}, {"handle_visible", true}};
  shape["description"] = "behind the mug";
  shape["confidence_of_labeller"] = 0.5;
  json file = File({shape});
  file["flags"] = {{"blurry", true}};
  file["camera"] = {{"id", 3}};
  Report report;
  const Result<ParsedLabelMe> parsed = Parse(file, report);
  ASSERT_TRUE(parsed) << parsed.error().ToString();
  const Object& o = parsed->sample.objects[0];
  EXPECT_TRUE(o.difficult);
  EXPECT_FALSE(o.occluded);
  EXPECT_EQ(o.attributes.at("flags"), json({{"handle_visible", true}}));
  EXPECT_EQ(o.attributes.at("description"), "behind the mug");
  EXPECT_EQ(o.attributes.at("confidence_of_labeller"), 0.5);
  EXPECT_EQ(parsed->sample.attributes.at("flags"), json({{"blurry", true}}));
  EXPECT_EQ(parsed->sample.attributes.at("camera"), json({{"id", 3}}));

  Dataset dataset;
  Sample sample = parsed->sample;
  sample.objects = {o};
  sample.objects[0].category_id = dataset.AddCategory("cup");
  const nlohmann::ordered_json out = FormatLabelMe(sample, dataset, {"x.png", std::nullopt}, report);
  EXPECT_EQ(out["flags"], json({{"blurry", true}}));
  EXPECT_EQ(out["camera"], json({{"id", 3}}));
  EXPECT_EQ(out["version"], "5.4.1");
  EXPECT_EQ(out["shapes"][0]["flags"], json({{"difficult", true}, {"handle_visible", true}}));
  EXPECT_EQ(out["shapes"][0]["description"], "behind the mug");
  EXPECT_EQ(out["shapes"][0]["confidence_of_labeller"], 0.5);
}

TEST(LabelMe, DecodesAndChecksImageData) {
  cv::Mat image(30, 40, CV_8UC3, cv::Scalar(1, 2, 3));
  std::vector<uchar> png;
  cv::imencode(".png", image, png);
  const std::string bytes(png.begin(), png.end());
  json file = File(json::array(), 30, 40);
  file["imagePath"] = "";
  file["imageData"] = EncodeBase64(bytes);
  Report report;
  const Result<ParsedLabelMe> parsed = Parse(file, report);
  ASSERT_TRUE(parsed) << parsed.error().ToString();
  EXPECT_EQ(parsed->sample.embedded_image, bytes);
  EXPECT_EQ(parsed->sample.image_path, "x.png");  // named after the JSON file, typed by its bytes
  EXPECT_EQ(parsed->sample.channels, 3);

  file["imageHeight"] = 31;
  const Result<ParsedLabelMe> wrong = Parse(file, report);
  ASSERT_FALSE(wrong);
  EXPECT_EQ(wrong.error().ToString(), "x.json:$.imageHeight: imageHeight 31 does not match imageData (40x30 pixels)");
  const Result<ParsedLabelMe> lenient = ParseLabelMe(file.dump(), "x.json", "/nonexistent", true, report);
  ASSERT_TRUE(lenient);
  EXPECT_EQ(lenient->sample.height, 31);
  EXPECT_EQ(report.CountOf("LabelMe image sizes that disagree with the image (the label's kept)"), 1);
}

TEST(LabelMe, NormalisesWindowsImagePaths) {
  json file = File(json::array());
  file["imagePath"] = "..\\images\\x.png";
  Report report;
  const Result<ParsedLabelMe> parsed = Parse(file, report);
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->sample.image_path, "../images/x.png");
}

TEST(LabelMe, WritesMasksAsCroppedPatches) {
  cv::Mat dense = cv::Mat::zeros(20, 30, CV_8U);
  dense(cv::Rect(5, 7, 4, 3)).setTo(1);
  Dataset dataset;
  Sample sample;
  sample.width = 30;
  sample.height = 20;
  Object o;
  o.category_id = dataset.AddCategory("bowl");
  o.geometry = rle::Encode(dense);
  sample.objects = {o};
  Report report;
  const nlohmann::ordered_json out = FormatLabelMe(sample, dataset, {"x.png", std::nullopt}, report);
  const auto& shape = out["shapes"][0];
  EXPECT_EQ(shape["shape_type"], "mask");
  EXPECT_EQ(shape["points"], json({{5.0, 7.0}, {8.0, 9.0}}));  // inclusive bottom-right, as labelme
  const std::string png = *DecodeBase64(shape["mask"].get<std::string>());
  const cv::Mat patch = cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8U, const_cast<char*>(png.data())),
                                     cv::IMREAD_UNCHANGED);
  EXPECT_EQ(patch.cols, 4);
  EXPECT_EQ(patch.rows, 3);
  EXPECT_EQ(cv::countNonZero(patch), 12);
}

TEST(LabelMe, DetectsFoldersAndFiles) {
  TempDir tmp;
  testing::WriteText(tmp / "lm/a.json", File(json::array()).dump());
  EXPECT_EQ(Detect(tmp / "lm"), Format::kLabelMe);
  EXPECT_EQ(Detect(tmp / "lm/a.json"), Format::kLabelMe);
}

}  // namespace
}  // namespace graspkit::formats
