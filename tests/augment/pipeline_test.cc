// SPDX-License-Identifier: MIT
#include "augment/pipeline.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "augment/config.h"
#include "core/geometry_ops.h"
#include "tests/augment/scene.h"

namespace graspkit::augment {
namespace {

Pipeline Make(const std::string& yaml) {
  Result<PipelineConfig> config = ParseConfig(yaml, "test.yaml");
  EXPECT_TRUE(config) << config.error().ToString();
  Result<Pipeline> pipeline = Pipeline::Create(std::move(*config));
  EXPECT_TRUE(pipeline) << pipeline.error().ToString();
  return std::move(*pipeline);
}

std::vector<std::string> DrawnSteps(const Pipeline& pipeline, uint64_t seed) {
  RandomStream rng(seed, "image.jpg", 1);
  Report report;
  const Plan plan = pipeline.Draw({640, 480}, {}, rng, report);
  std::vector<std::string> what;
  for (const Step& s : plan.steps) std::visit([&](const auto& step) { what.push_back(step.what); }, s);
  return what;
}

TEST(Pipeline, TransformWithProbabilityZeroNeverRuns) {
  const Pipeline pipeline = Make("transforms: [{type: rotate, p: 0}, {type: hflip, p: 0}]");
  const testing::Scene scene = testing::MakeScene();
  RandomStream rng(1, "a", 1);
  Report report;
  const Augmented out = pipeline.Apply(scene.labels, scene.objects, rng, report);
  EXPECT_TRUE(out.applied.empty());
  EXPECT_EQ(cv::countNonZero(out.image != scene.labels), 0);
  EXPECT_EQ(out.objects, scene.objects);
}

TEST(Pipeline, FusedWarpEqualsTheStepsOneAfterAnother) {
  const Pipeline pipeline = Make(testing::KeepEverything(
      "[{type: crop, size: [420, 320]}, {type: rotate, degrees: 20, interpolation: nearest}, {type: scale, factor: 0.9, "
      "interpolation: nearest}]"));
  const testing::Scene scene = testing::MakeScene();
  RandomStream rng(5, "a", 1);
  Report report;
  const Plan plan = pipeline.Draw(scene.labels.size(), scene.objects, rng, report);
  ASSERT_EQ(plan.steps.size(), 3u);
  const Augmented fused = pipeline.Run(plan, scene.labels, scene.objects, report);

  Augmented stepwise{scene.labels, scene.objects, {}};
  for (const Step& step : plan.steps) {
    Plan one{stepwise.image.size(), {step}};
    stepwise = pipeline.Run(one, stepwise.image, stepwise.objects, report);
  }
  ASSERT_EQ(fused.image.size(), stepwise.image.size());
  // Identical but for edge pixels: stepwise resamples twice (rotate, then scale), fused once.
  EXPECT_LT(cv::countNonZero(fused.image != stepwise.image), fused.image.total() / 100);
  ASSERT_EQ(fused.objects.size(), stepwise.objects.size());
  for (size_t i = 0; i < fused.objects.size(); ++i) {
    const Box a = BoundingBox(fused.objects[i].geometry), b = BoundingBox(stepwise.objects[i].geometry);
    EXPECT_NEAR(a.x0, b.x0, 1.0);
    EXPECT_NEAR(a.y1, b.y1, 1.0);
    EXPECT_EQ(fused.objects[i].truncated, stepwise.objects[i].truncated);
  }
}

TEST(Pipeline, ObjectsBelowMinVisibilityAreDroppedWhole) {
  Object half;
  half.category_id = 1;
  half.geometry = Box{600, 100, 680, 140};  // half off the 640-wide image already once shifted
  half.grasps = {Grasp{610, 120, 20, 5, 0}};
  half.keypoints = PointSet{{{610, 120}}, {2}};
  Object kept;
  kept.category_id = 2;
  kept.geometry = Polygon{{{{100, 100}, {200, 100}, {200, 200}, {100, 200}}}};
  const Pipeline pipeline = Make("min_visibility: 0.6\ntransforms: [{type: translate, x: 0.0625, y: 0}]");
  RandomStream rng(1, "a", 1);
  Report report;
  const Augmented out = pipeline.Apply(cv::Mat::zeros(480, 640, CV_8UC3), {half, kept}, rng, report);
  ASSERT_EQ(out.objects.size(), 1u);
  EXPECT_EQ(out.objects[0].category_id, 2);
  EXPECT_FALSE(out.objects[0].truncated);
  EXPECT_EQ(report.CountOf("objects dropped (left the image)") + report.CountOf("objects dropped (visibility below min_visibility)"), 1);
  EXPECT_EQ(report.CountOf("boxes re-derived from the object's polygon"), 1);
}

TEST(Pipeline, CutObjectsAreMarkedTruncatedAndTinyOnesDropped) {
  Object cut;
  cut.geometry = Box{0, 0, 100, 100};
  Object tiny;
  tiny.geometry = Box{300, 300, 301.5, 340};
  const Pipeline pipeline = Make("min_size: 2\ntransforms: [{type: translate, x: -0.078125, y: 0}]");  // 50 px left
  RandomStream rng(1, "a", 1);
  Report report;
  const Augmented out = pipeline.Apply(cv::Mat::zeros(480, 640, CV_8U), {cut, tiny}, rng, report);
  ASSERT_EQ(out.objects.size(), 1u);
  EXPECT_TRUE(out.objects[0].truncated);
  EXPECT_EQ(std::get<Box>(out.objects[0].geometry), (Box{0, 0, 50, 100}));
  EXPECT_EQ(report.CountOf("objects dropped (smaller than min_size)"), 1);
  EXPECT_EQ(report.CountOf("objects cut by the image border (marked truncated)"), 1);
}

TEST(Pipeline, OneOfChoosesByWeight) {
  const Pipeline pipeline = Make("transforms: [{type: one_of, transforms: [{type: hflip, weight: 3}, {type: vflip}]}]");
  int hflips = 0;
  for (uint64_t seed = 0; seed < 4000; ++seed) hflips += DrawnSteps(pipeline, seed).at(0) == "hflip";
  EXPECT_NEAR(hflips / 4000.0, 0.75, 0.03);
}

TEST(Pipeline, SomeOfAppliesKDistinctTransformsInListOrder) {
  const Pipeline pipeline = Make("transforms: [{type: some_of, n: [2, 2], transforms: [{type: hflip}, {type: vflip}, {type: grayscale}]}]");
  for (uint64_t seed = 0; seed < 50; ++seed) {
    const std::vector<std::string> steps = DrawnSteps(pipeline, seed);
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_LT(std::string("hflip vflip grayscale").find(steps[0]), std::string("hflip vflip grayscale").find(steps[1]));
  }
}

TEST(Pipeline, DrawsDependOnlyOnTheStream) {
  const Pipeline pipeline = Make("transforms: [{type: rotate, p: 0.5}, {type: crop, scale: [0.5, 0.9]}, {type: gaussian_noise}]");
  EXPECT_EQ(DrawnSteps(pipeline, 9), DrawnSteps(pipeline, 9));
  EXPECT_NE(DrawnSteps(pipeline, 9), DrawnSteps(pipeline, 10));
}

TEST(Pipeline, CropWithMinVisibilityKeepsEveryObject) {
  const testing::Scene scene = testing::MakeScene();
  const Pipeline pipeline = Make("min_visibility: 0\ntransforms: [{type: crop, scale: [0.85, 0.95], min_visibility: 0.9, attempts: 50}]");
  for (uint64_t seed = 0; seed < 20; ++seed) {
    RandomStream rng(seed, "a", 1);
    Report report;
    const Augmented out = pipeline.Apply(scene.labels, scene.objects, rng, report);
    if (report.CountOf("crops skipped (no window kept every object)")) continue;
    for (const Object& o : out.objects) {
      const double before = Area(scene.objects[o.category_id - 1].geometry);
      EXPECT_GE(Area(o.geometry) / before, 0.85) << "object " << o.category_id << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace graspkit::augment
