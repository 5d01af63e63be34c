// SPDX-License-Identifier: MIT
#include "augment/composite_config.h"

#include <gtest/gtest.h>

namespace graspkit::augment {
namespace {

std::string ErrorOf(const std::string& yaml) {
  const auto config = ParseCompositeConfig(yaml, "composite.yaml");
  return config ? "no error" : config.error().ToString();
}

TEST(CompositeConfig, ReadsEveryKindOfKey) {
  const auto config = ParseCompositeConfig(R"(
seed: 7
size: [640, 480]
objects: [2, 4]
scale: [0.5, 1.5]
rotation_deg: [-30, 30]
overlap: max
max_overlap: 0.25
edge: poisson
occluded: mark
class_weights: {cup: 2, box: 0.5}
photometric: {p: 0.5, hue_deg: [-10, 10]}
regions:
  belt.jpg: [[[0, 100], [640, 100], [640, 380], [0, 380]]]
)",
                                           "composite.yaml");
  ASSERT_TRUE(config) << config.error().ToString();
  EXPECT_EQ(config->seed, 7u);
  EXPECT_EQ(config->size, cv::Size(640, 480));
  EXPECT_EQ(config->objects, (Range{2, 4}));
  EXPECT_EQ(config->overlap, OverlapPolicy::kMax);
  EXPECT_EQ(config->edge, EdgeMode::kPoisson);
  EXPECT_EQ(config->occluded, OccludedPolicy::kMark);
  EXPECT_EQ(config->class_weights.at("box"), 0.5);
  EXPECT_EQ(config->photometric.hue_deg, (Range{-10, 10}));
  ASSERT_EQ(config->regions.at("belt.jpg").size(), 1u);
  EXPECT_EQ(config->regions.at("belt.jpg")[0][2], (Point{640, 380}));
}

TEST(CompositeConfig, EffectiveConfigurationReadsBackTheSame) {
  CompositeConfig config;
  config.seed = 3;
  config.scale = {0.1, 0.7};
  config.class_weights = {{"cup", 0.1}};
  config.regions["a.png"] = {{{0, 0}, {10.5, 0}, {10.5, 20}}};
  config.photometric.contrast = {0.8, 1.25};
  const std::string text = WriteCompositeConfig(config);
  const auto back = ParseCompositeConfig(text, "effective.yaml");
  ASSERT_TRUE(back) << back.error().ToString() << "\n" << text;
  EXPECT_EQ(WriteCompositeConfig(*back), text);
  EXPECT_EQ(back->scale, config.scale);
  EXPECT_EQ(back->class_weights, config.class_weights);
  EXPECT_EQ(back->regions, config.regions);
  EXPECT_EQ(back->photometric.contrast, config.photometric.contrast);
}

TEST(CompositeConfig, EmptyFileGivesTheDefaults) {
  const auto config = ParseCompositeConfig("", "composite.yaml");
  ASSERT_TRUE(config);
  EXPECT_EQ(config->objects, (Range{2, 4}));
}

TEST(CompositeConfig, BadValuesNameTheKeyAndTheLine) {
  EXPECT_EQ(ErrorOf("class_weights: {? [cup]: 2}\n"),
            "composite.yaml:line 1, class_weights: a key must be plain text, not a list or a map");
  EXPECT_EQ(ErrorOf("objects: [-1, 3]\n"), "composite.yaml:line 1, objects: both ends must be within [0, 250], got [-1, 3]");
  EXPECT_EQ(ErrorOf("seed: 1\nobjects: [2.5, 3]\n"), "composite.yaml:line 2, objects: must be whole numbers, got [2.5, 3]");
  EXPECT_EQ(ErrorOf("objects: [4, 2]\n"), "composite.yaml:line 1, objects: range must be [low, high] with low <= high, got [4, 2]");
  EXPECT_EQ(ErrorOf("edge: soft\n"), "composite.yaml:line 1, edge: must be one of hard, feather, blur, poisson, got 'soft'");
  EXPECT_EQ(ErrorOf("photometric:\n  p: 2\n"), "composite.yaml:line 2, photometric.p: value must be within [0, 1], got 2");
  EXPECT_EQ(ErrorOf("class_weights: {cup: -1}\n"),
            "composite.yaml:line 1, class_weights.cup: weight must be a finite number >= 0, got -1");
  EXPECT_EQ(ErrorOf("class_weights: [cup]\n"),
            "composite.yaml:line 1, class_weights: must be a map of class name to weight, such as {cup: 2, box: 1}");
  EXPECT_EQ(ErrorOf("regions: {a.png: [[[0, 0], [1, 1]]]}\n"),
            "composite.yaml:line 1, regions.a.png[0]: a region needs at least 3 points, got 2");
  EXPECT_EQ(ErrorOf("size: [640, 0]\n"),
            "composite.yaml:line 1, size: width and height must both be 0 or both be positive, got [640, 0]");
  EXPECT_EQ(ErrorOf("scale: big\n"), "composite.yaml:line 1, scale: must be a number or a list [low, high], got 'big'");
  EXPECT_EQ(ErrorOf("objects: [1, 2]\n  bad: [\n"), "composite.yaml:line 2: not valid YAML: end of map not found");
}

TEST(CompositeConfig, UnknownKeyListsTheKnownOnes) {
  const std::string error = ErrorOf("count: 5\n");
  EXPECT_EQ(error.substr(0, 64), "composite.yaml:line 1, count: unknown key 'count' (known: seed, ");
  EXPECT_NE(error.find("class_weights, regions)"), std::string::npos) << error;
}

}  // namespace
}  // namespace graspkit::augment
