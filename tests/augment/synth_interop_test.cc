// SPDX-License-Identifier: MIT
// Composite scenes and mask sequences from labelme's own instance-segmentation example
// (real photos, polygons, several shapes of one object joined by group_id).
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "augment/composite.h"
#include "augment/sequence.h"
#include "core/rle.h"
#include "formats/format.h"
#include "tests/kit/test_kit.h"

namespace graspkit::augment {
namespace {

std::vector<Cutout> LabelmeCutouts(const std::filesystem::path& data) {
  Report report;
  const auto dataset = formats::Read(data / "labelme" / "instance_segmentation" / "data_annotated", {}, report);
  EXPECT_TRUE(dataset) << dataset.error().ToString();
  const auto cutouts = LoadCutouts(*dataset, {}, report);
  EXPECT_TRUE(cutouts) << cutouts.error().ToString();
  return *cutouts;
}

TEST(SynthInterop, LabelmePolygonsPasteExactlyOntoTheirLabels) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  const std::vector<Cutout> cutouts = LabelmeCutouts(data);
  ASSERT_GE(cutouts.size(), 5u);
  CompositeConfig config;
  config.objects = {1, 1};
  config.scale = {0.5, 1.0};
  const cv::Scalar magenta(255, 0, 255);  // a colour the photos do not show
  const auto backgrounds = BackgroundSet::FromImages({{"m.png", cv::Mat(600, 800, CV_8UC3, magenta)}}, config);
  ASSERT_TRUE(backgrounds);
  const auto maker = SceneMaker::Create(cutouts, *backgrounds, config);
  ASSERT_TRUE(maker) << maker.error().ToString();
  for (uint64_t i = 0; i < 12; ++i) {
    Report report;
    std::string background;
    const Scene scene = *maker->Make(i, background, report);
    ASSERT_EQ(scene.objects.size(), 1u);
    cv::Mat differs;
    cv::inRange(scene.image, magenta, magenta, differs);
    differs = differs == 0;
    const Object& object = scene.objects[0];
    const Mask label = std::holds_alternative<Polygon>(object.geometry)
                           ? rle::FromPolygon(std::get<Polygon>(object.geometry), scene.image.rows, scene.image.cols)
                           : std::get<Mask>(object.geometry);
    const cv::Mat pixels = rle::Decode(label) > 0;
    const double iou = static_cast<double>(cv::countNonZero(pixels & differs)) / cv::countNonZero(pixels | differs);
    EXPECT_GE(iou, 0.99) << "scene " << i << " source " << scene.graph.objects[0].source;
  }
}

TEST(SynthInterop, LabelmeObjectsMoveOnATurntable) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  const std::vector<Cutout> cutouts = LabelmeCutouts(data);
  SequenceConfig config;
  config.platform.kind = PlatformKind::kTurntable;
  config.object_scale = {0.2, 0.3};
  const auto maker = SequenceMaker::Create(cutouts, config);
  ASSERT_TRUE(maker);
  std::vector<uint8_t> frames(maker->SampleBytes());
  for (uint64_t i = 0; i < 10; ++i) {
    Report report;
    const SequenceSample sample = maker->Make(i, frames.data(), report);
    const cv::Mat first(config.size, CV_8U, frames.data());
    EXPECT_GT(cv::countNonZero(first), 20) << "sample " << i;
    EXPECT_EQ(sample.objects.at(0).future.size(), 5u);
  }
}

}  // namespace
}  // namespace graspkit::augment
