// SPDX-License-Identifier: MIT
#include "augment/composite_run.h"

#include <gtest/gtest.h>

#include "tests/augment/synth_fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::augment {
namespace {

using graspkit::testing::ReadText;
using graspkit::testing::TempDir;
using testing::CutoutOf;
using testing::Rect;
using testing::Star;

struct Sources {
  std::vector<Cutout> cutouts = {CutoutOf(Star({100, 80}, 50, 22), "star", {30, 200, 240}, false, 1),
                                 CutoutOf(Rect(60, 50, 150, 100), "slab", {250, 120, 20}, true, 2)};
  std::vector<Category> categories = {{1, "star", "", {}}, {2, "slab", "", {}}};
};

CompositeConfig Busy() {
  CompositeConfig config;
  config.objects = {2, 4};
  config.scale = {0.5, 1.0};
  config.photometric.p = 0.5;
  config.photometric.value = {0.8, 1.2};
  config.edge = EdgeMode::kFeather;
  return config;
}

TEST(MakeComposites, SameBytesWithOneOrTwoThreads) {
  const Sources sources;
  const CompositeConfig config = Busy();
  const BackgroundSet backgrounds = *BackgroundSet::FromImages(
      {{"a.png", cv::Mat(240, 320, CV_8UC3, cv::Scalar(20, 40, 60))}, {"b.png", cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90))}},
      config);
  const SceneMaker maker = *SceneMaker::Create(sources.cutouts, backgrounds, config);
  TempDir dir;
  Report one_report, two_report;
  const auto one = MakeComposites(maker, sources.categories, {.count = 24, .threads = 1}, dir / "one", dir / "one_graph", one_report);
  const auto two = MakeComposites(maker, sources.categories, {.count = 24, .threads = 2}, dir / "two", dir / "two_graph", two_report);
  ASSERT_TRUE(one) << one.error().ToString();
  ASSERT_TRUE(two) << two.error().ToString();
  ASSERT_EQ(one->samples.size(), 24u);
  for (size_t i = 0; i < one->samples.size(); ++i) {
    EXPECT_EQ(one->samples[i].objects, two->samples[i].objects) << "scene " << i;
    const std::string name = one->samples[i].Stem();
    EXPECT_EQ(ReadText(dir / "one" / (name + ".jpg")), ReadText(dir / "two" / (name + ".jpg"))) << name;
    EXPECT_EQ(ReadText(dir / "one_graph" / (name + ".json")), ReadText(dir / "two_graph" / (name + ".json"))) << name;
  }
  EXPECT_EQ(one_report.ToJson(), two_report.ToJson());
  EXPECT_EQ(one->samples[7].image_path, "000007.jpg");
  EXPECT_EQ(one->categories.size(), 2u);
}

TEST(MakeComposites, GraphFileNamesTheImageAndItsObjects) {
  const Sources sources;
  const CompositeConfig config = Busy();
  const BackgroundSet backgrounds = testing::PlainBackgrounds(config);
  const SceneMaker maker = *SceneMaker::Create(sources.cutouts, backgrounds, config);
  TempDir dir;
  Report report;
  const auto dataset = MakeComposites(maker, sources.categories, {.count = 3}, dir / "img", dir / "graph", report);
  ASSERT_TRUE(dataset);
  const auto graph = nlohmann::json::parse(ReadText(dir / "graph" / "000002.json"));
  EXPECT_EQ(graph["image"], "000002.jpg");
  EXPECT_EQ(graph["background"], "plain.png");
  EXPECT_EQ(graph["edge"], "feather");
  size_t labelled = 0;
  for (const auto& o : graph["objects"]) labelled += !o["label_index"].is_null();
  EXPECT_EQ(labelled, dataset->samples[2].objects.size());
  EXPECT_EQ(graph["pick_order"].size(), graph["objects"].size());
  EXPECT_EQ(report.figures()["images"], 3);
}

TEST(MakeComposites, RefusesANegativeCount) {
  const Sources sources;
  const CompositeConfig config = Busy();
  const BackgroundSet backgrounds = testing::PlainBackgrounds(config);
  const SceneMaker maker = *SceneMaker::Create(sources.cutouts, backgrounds, config);
  TempDir dir;
  Report report;
  const auto dataset = MakeComposites(maker, sources.categories, {.count = -1}, dir / "img", dir / "graph", report);
  ASSERT_FALSE(dataset);
  EXPECT_EQ(dataset.error().ToString(), "count must be at least 1, got -1");
}

}  // namespace
}  // namespace graspkit::augment
