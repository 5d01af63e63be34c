// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "formats/coco.h"
#include "tests/formats/generated_datasets.h"

namespace graspkit::formats {
namespace {

Dataset Truth() {
  Dataset truth;
  truth.root = "/data/images";
  truth.categories = {{1, "person", "", {}}, {90, "toothbrush", "", {}}};
  for (int id : {42, 7, 1000}) {
    Sample sample;
    sample.image_path = std::to_string(id) + ".jpg";
    sample.width = 8;
    sample.height = 6;
    sample.source_id = id;
    sample.objects.push_back(Object{});
    truth.samples.push_back(sample);
  }
  return truth;
}

Result<Dataset> Parse(const std::string& text, Report& report, ReadOptions options = {}) {
  return ParseCocoResults(text, "dt.json", Truth(), options, report);
}

std::string ParseError(const std::string& text) {
  Report report;
  Result<Dataset> dataset = Parse(text, report);
  EXPECT_FALSE(dataset);
  return dataset ? "" : dataset.error().ToString();
}

TEST(CocoResults, DetectionsLandOnTheirTruthSampleInFileOrder) {
  Report report;
  Result<Dataset> dt = Parse(R"([
    {"image_id": 7, "category_id": 90, "bbox": [1, 2, 3, 4], "score": 0.5},
    {"image_id": 42, "category_id": 1, "bbox": [0.5, 0.25, 2, 1], "score": 0.25, "area": 1.5},
    {"image_id": 7, "category_id": 1, "bbox": [0, 0, 1, 1], "score": 0.75, "extra": "x"}])",
                             report);
  ASSERT_TRUE(dt) << dt.error().ToString();
  ASSERT_EQ(dt->samples.size(), 3u);
  EXPECT_EQ(dt->root, "/data/images");
  EXPECT_EQ(dt->categories, Truth().categories);
  EXPECT_EQ(dt->samples[0].source_id, 42);
  EXPECT_EQ(dt->samples[2].objects.size(), 0u);
  ASSERT_EQ(dt->samples[1].objects.size(), 2u);
  const Object& first = dt->samples[1].objects[0];
  EXPECT_EQ(first.category_id, 90);
  EXPECT_EQ(first.geometry, Geometry(Box{1, 2, 4, 6}));
  EXPECT_EQ(first.score, 0.5);
  EXPECT_EQ(dt->samples[1].objects[1].attributes.at("extra"), "x");
  EXPECT_EQ(dt->samples[0].objects[0].area, 1.5);
}

TEST(CocoResults, SegmentationAndKeypointResults) {
  Report report;
  Result<Dataset> dt = Parse(R"([
    {"image_id": 42, "category_id": 1, "segmentation": {"counts": [2, 2, 44], "size": [6, 8]}, "bbox": [0, 2, 1, 2],
     "score": 0.5},
    {"image_id": 42, "category_id": 1, "keypoints": [1, 2, 0.9, 3, 4, 0.1], "score": 0.5}])",
                             report);
  ASSERT_TRUE(dt) << dt.error().ToString();
  const std::vector<Object>& objects = dt->samples[0].objects;
  EXPECT_EQ(objects[0].geometry, Geometry(Mask{6, 8, {2, 2, 44}}));
  EXPECT_EQ(objects[0].bbox, (Box{0, 2, 1, 4}));
  EXPECT_EQ(objects[1].geometry, Geometry(PointSet{{{1, 2}, {3, 4}}, {}}));
  EXPECT_EQ(objects[1].attributes.at("keypoint_scores"), nlohmann::json::parse("[0.9, 0.1]"));
}

TEST(CocoResults, WriteThenReadIsEqual) {
  Report report;
  Result<Dataset> dt = Parse(R"([
    {"image_id": 7, "category_id": 90, "bbox": [1.125, 2, 3, 4.5], "score": 0.123456789012},
    {"image_id": 1000, "category_id": 1, "segmentation": {"counts": [2, 2, 44], "size": [6, 8]}, "bbox": [0, 2, 1, 2],
     "score": 0.5}])",
                             report);
  ASSERT_TRUE(dt);
  Result<std::string> text = FormatCocoResults(*dt, report);
  ASSERT_TRUE(text);
  Result<Dataset> back = Parse(*text, report);
  ASSERT_TRUE(back) << back.error().ToString();
  testing::ExpectIdenticalDatasets(*back, *dt);
}

TEST(CocoResultsErrors, NotAList) {
  EXPECT_EQ(ParseError(R"({"annotations": []})"),
            "dt.json:$: expected a list of detections (a COCO results file is a JSON list), got an object");
}

TEST(CocoResultsErrors, UnknownIdsMissingScoreAndWrongTypes) {
  EXPECT_EQ(ParseError(R"([{"image_id": 7, "category_id": 1, "bbox": [0, 0, 1, 1], "score": 1},
                           {"image_id": 8, "category_id": 1, "bbox": [0, 0, 1, 1], "score": 1}])"),
            "dt.json:$[1].image_id: image id 8 is not in the ground truth");
  EXPECT_EQ(ParseError(R"([{"image_id": 7, "category_id": 2, "bbox": [0, 0, 1, 1], "score": 1}])"),
            "dt.json:$[0].category_id: category id 2 is not in the ground truth");
  EXPECT_EQ(ParseError(R"([{"image_id": 7, "category_id": 1, "bbox": [0, 0, 1, 1]}])"),
            "dt.json:$[0]: missing \"score\"");
  EXPECT_EQ(ParseError(R"([{"image_id": 7, "category_id": 1, "bbox": [0, 0, 1, 1], "score": "high"}])"),
            "dt.json:$[0].score: expected a number, got a string");
  EXPECT_EQ(ParseError(R"([{"image_id": 7, "category_id": 1, "bbox": [0, 0, -1, 1], "score": 1}])"),
            "dt.json:$[0].bbox: box has zero or negative size (width -1, height 1)");
  EXPECT_EQ(ParseError(R"([{"image_id": 7, "category_id": 1, "score": 1}])"),
            "dt.json:$[0]: no \"bbox\", \"segmentation\" or \"keypoints\"");
}

TEST(CocoResults, LenientSkipsBadDetections) {
  ReadOptions options;
  options.lenient = true;
  Report report;
  Result<Dataset> dt = Parse(R"([{"image_id": 8, "category_id": 1, "bbox": [0, 0, 1, 1], "score": 1},
                                 {"image_id": 7, "category_id": 1, "bbox": [0, 0, 1, 1], "score": 1}])",
                             report, options);
  ASSERT_TRUE(dt);
  EXPECT_EQ(dt->ObjectCount(), 1u);
  EXPECT_EQ(report.CountOf("bad records skipped (--lenient)"), 1);
}

TEST(CocoResults, TruthWithoutSourceIdsIsNumberedFromOne) {
  Dataset truth = Truth();
  for (Sample& sample : truth.samples) sample.source_id.reset();
  Report report;
  Result<Dataset> dt = ParseCocoResults(R"([{"image_id": 3, "category_id": 1, "bbox": [0, 0, 1, 1], "score": 1}])",
                                        "dt.json", truth, {}, report);
  ASSERT_TRUE(dt) << dt.error().ToString();
  EXPECT_EQ(dt->samples[2].objects.size(), 1u);
}

}  // namespace
}  // namespace graspkit::formats
