// SPDX-License-Identifier: MIT
// COCO files made by others: cocoapi's val2014 ground truth cut to 100 images and its fake
// bbox results (../shared/data/coco-eval, from MiXaiLL76/faster_coco_eval).
#include <gtest/gtest.h>

#include "formats/coco.h"
#include "tests/formats/generated_datasets.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

TEST(CocoInterop, Val2014GroundTruthReadsWritesAndReadsBackEqual) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  Report report;
  Result<Dataset> truth = ReadCoco(data / "coco-eval" / "instances_val2014_100.json", {}, report);
  ASSERT_TRUE(truth) << truth.error().ToString();
  EXPECT_EQ(truth->samples.size(), 100u);
  EXPECT_EQ(truth->ObjectCount(), 839u);
  EXPECT_EQ(truth->categories.size(), 80u);
  EXPECT_EQ(truth->categories.back().id, 90);  // sparse ids kept
  int crowd_masks = 0;
  for (const Sample& sample : truth->samples)
    for (const Object& object : sample.objects) crowd_masks += object.iscrowd && std::holds_alternative<Mask>(object.geometry);
  EXPECT_EQ(crowd_masks, 9);
  EXPECT_TRUE(truth->attributes.count("info"));
  EXPECT_TRUE(truth->attributes.count("licenses"));

  testing::TempDir dir;
  Report write_report;
  const fs::path out = dir / "annotations" / "instances_val2014_100.json";  // same split name
  ASSERT_TRUE(WriteCoco(*truth, out, {}, write_report));
  EXPECT_EQ(write_report.counts().size(), 0u) << write_report.ToText();
  Result<Dataset> back = ReadCoco(out, {}, report);
  ASSERT_TRUE(back) << back.error().ToString();
  back->root = truth->root;
  testing::ExpectIdenticalDatasets(*back, *truth);
}

TEST(CocoInterop, FakeBboxResultsRead) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  Report report;
  Result<Dataset> truth = ReadCoco(data / "coco-eval" / "instances_val2014_100.json", {}, report);
  ASSERT_TRUE(truth);
  Result<Dataset> dt =
      ReadCocoResults(data / "coco-eval" / "instances_val2014_fakebbox100_results.json", *truth, {}, report);
  ASSERT_TRUE(dt) << dt.error().ToString();
  EXPECT_EQ(dt->ObjectCount(), 734u);
  // The first detection of the file: image 42, category 18, bbox [258.15, 41.29, 348.26, 243.78].
  const Sample* image42 = nullptr;
  for (const Sample& sample : dt->samples)
    if (sample.source_id == 42) image42 = &sample;
  ASSERT_NE(image42, nullptr);
  const Object& first = image42->objects.at(0);
  EXPECT_EQ(first.category_id, 18);
  EXPECT_EQ(first.score, 0.236);
  const Box box = std::get<Box>(first.geometry);
  EXPECT_NEAR(box.x0, 258.15, 1e-12);
  EXPECT_NEAR(box.Width(), 348.26, 1e-9);
}

}  // namespace
}  // namespace graspkit::formats
