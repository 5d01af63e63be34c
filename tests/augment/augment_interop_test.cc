// SPDX-License-Identifier: MIT
// Labels made by other tools (../shared/data) follow the pixels: LabelMe polygons (some
// merged from several shapes by group_id) and roLabelImg rotated boxes.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "augment/config.h"
#include "augment/pipeline.h"
#include "core/geometry_ops.h"
#include "formats/format.h"
#include "tests/augment/scene.h"
#include "tests/kit/test_kit.h"

namespace graspkit::augment {
namespace {

constexpr const char* kPipeline = R"(min_visibility: 0
min_size: 0
transforms:
  - {type: rotate, degrees: [8, 14], interpolation: nearest}
  - {type: crop, scale: [0.8, 0.9]}
  - {type: hflip}
)";

// Every object of every sample, drawn alone and moved by the same plan as the labels,
// must match its moved label.
// Objects smaller than `min_px` moved pixels are skipped; small ones match less closely
// (their boundary is a larger share of them).
void ExpectLabelsFollowPixels(const std::filesystem::path& source, int min_px = 3000, double min_iou = 0.97) {
  Report read_report;
  formats::ReadOptions read;
  read.lenient = true;  // roLabelImg's demo4.xml records a size its image does not have
  Result<Dataset> dataset = formats::Read(source, read, read_report);
  ASSERT_TRUE(dataset) << dataset.error().ToString();
  Result<PipelineConfig> config = ParseConfig(kPipeline, "interop.yaml");
  ASSERT_TRUE(config);
  Result<Pipeline> pipeline = Pipeline::Create(std::move(*config));
  ASSERT_TRUE(pipeline);
  int checked = 0;
  for (const Sample& sample : dataset->samples) {
    if (sample.width == 0) continue;  // labels without their image (DOTA's example keeps one)
    const cv::Size size(sample.width, sample.height);
    std::vector<Object> objects = sample.objects;
    for (size_t i = 0; i < objects.size(); ++i) objects[i].track_id = static_cast<int>(i);
    RandomStream rng(3, sample.image_path, 1);
    Report report;
    const Plan plan = pipeline->Draw(size, objects, rng, report);
    const Augmented labels = pipeline->Run(plan, cv::Mat::zeros(size, CV_8U), objects, report);
    for (const Object& moved : labels.objects) {
      const cv::Mat alone = testing::Render(objects[*moved.track_id].geometry, size);
      const cv::Mat pixels = pipeline->Run(plan, alone, {}, report).image != 0;
      if (cv::countNonZero(pixels) < min_px) continue;  // thin or cut to a sliver
      const cv::Mat label = testing::Render(moved.geometry, pixels.size()) != 0;
      SCOPED_TRACE(sample.image_path + " object " + std::to_string(*moved.track_id));
      if (KindOf(moved.geometry) == GeometryKind::kBox) {
        // A plain box under rotation can only enclose its pixels (corner rule).
        EXPECT_EQ(cv::countNonZero(pixels & ~label), 0);
      } else {
        EXPECT_GE(testing::IoU(pixels, label), min_iou);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 3);
}

TEST(AugmentInterop, LabelMePolygonsFollowThePixels) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  ExpectLabelsFollowPixels(data / "labelme" / "instance_segmentation" / "data_annotated");
}

TEST(AugmentInterop, RoLabelImgRotatedBoxesFollowThePixels) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  ExpectLabelsFollowPixels(data / "rolabelimg");
}

TEST(AugmentInterop, DotaQuadrilateralsFollowThePixels) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  ExpectLabelsFollowPixels(data / "dota", /*min_px=*/400, /*min_iou=*/0.9);  // small vehicles
}

TEST(AugmentInterop, DotaQuadrilateralsStayClockwiseAndHeadFirstUnderFlip) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  formats::ReadOptions read;
  read.lenient = true;
  Report report;
  Result<Dataset> dataset = formats::Read(data / "dota", read, report);
  ASSERT_TRUE(dataset) << dataset.error().ToString();
  Result<PipelineConfig> config = ParseConfig("min_visibility: 0\ntransforms: [{type: hflip}]\n", "flip.yaml");
  Result<Pipeline> pipeline = Pipeline::Create(std::move(*config));
  int quads = 0;
  for (const Sample& sample : dataset->samples) {
    if (sample.width == 0) continue;  // only P1888 comes with its image
    RandomStream rng(1, sample.image_path, 1);
    const Augmented out = pipeline->Apply(cv::Mat::zeros(sample.height, sample.width, CV_8U), sample.objects, rng, report);
    ASSERT_EQ(out.objects.size(), sample.objects.size());
    for (size_t i = 0; i < out.objects.size(); ++i) {
      const auto& before = std::get<Polygon>(sample.objects[i].geometry).rings.at(0);
      const auto& after = std::get<Polygon>(out.objects[i].geometry).rings.at(0);
      ASSERT_EQ(after.size(), 4u);
      EXPECT_EQ(SignedArea(after) > 0, SignedArea(before) > 0);
      auto mirrored = [&](Point p) { return Point(sample.width - p.x, p.y); };
      EXPECT_EQ(after[0], mirrored(before[1]));  // the head edge p0 p1 comes first, walked the same way round
      EXPECT_EQ(after[1], mirrored(before[0]));
      ++quads;
    }
  }
  EXPECT_GT(quads, 10);
}

}  // namespace
}  // namespace graspkit::augment
