// SPDX-License-Identifier: MIT
#include "augment/config.h"
#include "augment/registry.h"

#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit::augment {
namespace {

std::string ErrorOf(const std::string& yaml) {
  Result<PipelineConfig> config = ParseConfig(yaml, "p.yaml");
  return config ? "(no error)" : config.error().ToString();
}

TEST(Config, ReadsTheIssueExample) {
  Result<PipelineConfig> config = ParseConfig(R"(seed: 7
copies: 2
min_visibility: 0.3
transforms:
  - {type: hflip, p: 0.5}
  - {type: rotate, p: 1.0, degrees: [-10, 10], expand: false}
  - {type: one_of, p: 0.3, transforms: [{type: gaussian_blur, sigma: [0.5, 1.5]}, {type: motion_blur, length: [3, 9]}]}
  - {type: gaussian_noise, p: 0.2, std: [2, 8]}
)",
                                              "p.yaml");
  ASSERT_TRUE(config) << config.error().ToString();
  EXPECT_EQ(config->seed, 7u);
  EXPECT_EQ(config->copies, 2);
  ASSERT_EQ(config->transforms.size(), 4u);
  EXPECT_EQ(config->transforms[0]->type(), "hflip");
  EXPECT_DOUBLE_EQ(config->transforms[0]->p, 0.5);
  EXPECT_EQ(config->transforms[2]->children()->size(), 2u);
  EXPECT_EQ((*config->transforms[2]->children())[1]->type(), "motion_blur");
}

TEST(Config, EffectiveConfigurationReadsBackToItself) {
  Result<PipelineConfig> config = ParseConfig(
      "seed: 3\ntransforms: [{type: letterbox, size: [320, 320], fill: [1, 2, 3]}, "
      "{type: some_of, n: [1, 2], transforms: [{type: gamma}, {type: hsv}, {type: jpeg, quality: 40}]}, "
      "{type: one_of, transforms: [{type: grayscale, weight: 2}, {type: rotate, center: [0.2, 0.3]}]}]\n",
      "p.yaml");
  ASSERT_TRUE(config) << config.error().ToString();
  const std::string written = WriteConfig(*config);
  Result<PipelineConfig> again = ParseConfig(written, "effective.yaml");
  ASSERT_TRUE(again) << again.error().ToString() << "\n" << written;
  EXPECT_EQ(WriteConfig(*again), written);
  EXPECT_NE(written.find("weight: 2"), std::string::npos) << written;
  EXPECT_NE(written.find("fill: [1, 2, 3]"), std::string::npos) << written;
}

TEST(Config, JsonFormOfTheEffectiveConfigurationIsAValidConfiguration) {
  Result<PipelineConfig> config = ReadConfig(graspkit::testing::SourceDir() / "samples" / "sorting_paper.yaml");
  ASSERT_TRUE(config);
  Result<PipelineConfig> from_json = ParseConfig(ConfigJson(*config).dump(2), "effective.json");
  ASSERT_TRUE(from_json) << from_json.error().ToString();
  EXPECT_EQ(WriteConfig(*from_json), WriteConfig(*config));
}

TEST(Config, EveryKeyOfEveryTransformIsDocumented) {
  const std::string docs = graspkit::testing::ReadText(graspkit::testing::SourceDir() / "docs" / "augment.md");
  PipelineConfig config;
  const ParamList top = ConfigParams(config);
  for (const Param& p : top.params()) EXPECT_NE(docs.find("| `" + p.key + "` |"), std::string::npos) << p.key;
  for (const std::string& type : TransformTypes()) {
    const size_t section = docs.find("### `" + type + "`");
    ASSERT_NE(section, std::string::npos) << type;
    const size_t end = docs.find("\n### ", section + 1);
    const std::string text = docs.substr(section, end - section);
    const ParamList keys = MakeTransform(type)->Params(false);
    for (const Param& p : keys.params())
      if (p.key != "p") {
        EXPECT_NE(text.find("| `" + p.key + "` |"), std::string::npos) << type << "." << p.key;
      }
  }
}

TEST(Config, ErrorsNameTheLineTheKeyPathTheValueAndTheRule) {
  EXPECT_EQ(ErrorOf("transforms:\n  - {type: rotate, degree: 5}\n"),
            "p.yaml:line 2, transforms[0].degree: unknown key 'degree' (known: p, degrees, random_sign, expand, "
            "center, interpolation, border, fill, type)");
  EXPECT_EQ(ErrorOf("copies: two\ntransforms: []\n"), "p.yaml:line 1, copies: must be a whole number, got 'two'");
  EXPECT_EQ(ErrorOf("transforms:\n  - type: hflip\n  - type: rotate\n    degrees: [-400, 10]\n"),
            "p.yaml:line 4, transforms[1].degrees: both ends must be within [-360, 360], got [-400, 10]");
  EXPECT_EQ(ErrorOf("transforms: [{type: rotate, degrees: [10, -10]}]\n"),
            "p.yaml:line 1, transforms[0].degrees: range must be [low, high] with low <= high, got [10, -10]");
  EXPECT_EQ(ErrorOf("transforms: [{type: rotate, border: mirror}]\n"),
            "p.yaml:line 1, transforms[0].border: must be one of constant, reflect, replicate, wrap, got 'mirror'");
  EXPECT_EQ(ErrorOf("transforms: [{type: hflip, p: 1.5}]\n"),
            "p.yaml:line 1, transforms[0].p: value must be within [0, 1], got 1.5");
  EXPECT_EQ(ErrorOf("transforms: [{type: gaussian_blur, sigma: [0.5, high]}]\n"),
            "p.yaml:line 1, transforms[0].sigma: must be a number or a list [low, high], got 'high'");
  EXPECT_EQ(ErrorOf("transforms:\n  - type: one_of\n    transforms:\n      - {type: gaussian_blur, sigma: 90}\n"),
            "p.yaml:line 4, transforms[0].transforms[0].sigma: both ends must be within [0.05, 50], got [90, 90]");
  EXPECT_EQ(ErrorOf("transforms: [{type: crop, size: [0, 100]}]\n"),
            "p.yaml:line 1, transforms[0].size: must be [0, 0] (use scale) or both sides positive, got [0, 100]");
  EXPECT_EQ(ErrorOf("transforms: [{type: some_of, n: [1, 3], transforms: [{type: hflip}]}]\n"),
            "p.yaml:line 1, transforms[0].n: must not exceed the number of transforms (1), got [1, 3]");
  EXPECT_EQ(ErrorOf("transforms: [{type: hflip, weight: 2}]\n"),
            "p.yaml:line 1, transforms[0].weight: unknown key 'weight' (known: p, type)");
  EXPECT_EQ(ErrorOf("copies: 0\ntransforms: []\n"),
            "p.yaml:line 1, copies: must be at least 1 unless keep_original is true, got 0");
  EXPECT_EQ(ErrorOf("seed: 1\n"), "p.yaml:line 1, transforms: the configuration needs a 'transforms' list");
  EXPECT_EQ(ErrorOf("seed: -4\ntransforms: []\n"), "p.yaml:line 1, seed: must be a whole number >= 0, got '-4'");
  EXPECT_EQ(ErrorOf("transforms: [{p: 0.5}]\n"), "p.yaml:line 1, transforms[0]: needs a 'type' key naming the transform");
  EXPECT_EQ(ErrorOf("transforms: [{type: blur}]\n").substr(0, 60),
            "p.yaml:line 1, transforms[0].type: unknown transform 'blur' ");
  EXPECT_EQ(ErrorOf("transforms: [{type: hflip}\n"), "p.yaml:line 2: not valid YAML: end of sequence flow not found");
  // YAML allows a list or a map as a key; found by fuzz/augment_yaml (it threw).
  EXPECT_EQ(ErrorOf("seed: 1\n? [a, b]\n: 2\ntransforms: []\n"),
            "p.yaml:line 2, (top level): a key must be plain text, not a list or a map");
  EXPECT_EQ(ErrorOf("transforms:\n  - {type: hflip, ? {p: 1}}\n"),
            "p.yaml:line 2, transforms[0]: a key must be plain text, not a list or a map");
}

TEST(Config, ShippedSamplesAreValid) {
  for (const char* name : {"sorting_paper.yaml", "fetch_thesis.yaml"}) {
    Result<PipelineConfig> config = ReadConfig(graspkit::testing::SourceDir() / "samples" / name);
    EXPECT_TRUE(config) << name << ": " << config.error().ToString();
  }
}

}  // namespace
}  // namespace graspkit::augment
