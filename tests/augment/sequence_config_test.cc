// SPDX-License-Identifier: MIT
#include "augment/sequence_config.h"

#include <gtest/gtest.h>

namespace graspkit::augment {
namespace {

std::string ErrorOf(const std::string& yaml) {
  const auto config = ParseSequenceConfig(yaml, "sequences.yaml");
  return config ? "no error" : config.error().ToString();
}

TEST(SequenceConfig, ReadsPlatformAndNoiseKeys) {
  const auto config = ParseSequenceConfig(R"(
platform: turntable
px_per_cm: 3.5
frames: 4
turntable: {centre_px: [64, 60], speed_deg_s: [15, 25], direction: ccw}
noise: {p: 0.3, holes: [0, 2]}
)",
                                          "sequences.yaml");
  ASSERT_TRUE(config) << config.error().ToString();
  EXPECT_EQ(config->platform.kind, PlatformKind::kTurntable);
  EXPECT_EQ(config->platform.px_per_cm, 3.5);
  EXPECT_EQ(config->frames, 4);
  EXPECT_EQ(config->platform.turntable.centre_px, (Point{64, 60}));
  EXPECT_EQ(config->platform.turntable.direction, TurnDirection::kCounterClockwise);
  EXPECT_EQ(config->noise.holes, (Range{0, 2}));
  EXPECT_DOUBLE_EQ(config->StepTime(1), 3 * 20 / 40.0 + 0.5);
}

TEST(SequenceConfig, EffectiveConfigurationReadsBackTheSame) {
  SequenceConfig config;
  config.seed = 11;
  config.platform.conveyor.speed_cm_s = {1.5, 2.5};
  config.noise.boundary_jitter_px = 0.7;
  const std::string text = WriteSequenceConfig(config);
  const auto back = ParseSequenceConfig(text, "effective.yaml");
  ASSERT_TRUE(back) << back.error().ToString() << "\n" << text;
  EXPECT_EQ(WriteSequenceConfig(*back), text);
}

TEST(SequenceConfig, BadValuesNameTheKeyAndTheLine) {
  EXPECT_EQ(ErrorOf("frames: 0\n"), "sequences.yaml:line 1, frames: value must be within [1, 64], got 0");
  EXPECT_EQ(ErrorOf("horizon: -1\n"), "sequences.yaml:line 1, horizon: value must be within [0, 1000], got -1");
  EXPECT_EQ(ErrorOf("objects: [0, 2]\n"), "sequences.yaml:line 1, objects: both ends must be within [1, 255], got [0, 2]");
  EXPECT_EQ(ErrorOf("platform: belt\n"), "sequences.yaml:line 1, platform: must be one of conveyor, turntable, got 'belt'");
  EXPECT_EQ(ErrorOf("conveyor:\n  speed_cm_s: [-1, 3]\n"),
            "sequences.yaml:line 2, conveyor.speed_cm_s: both ends must be within [0, 1000], got [-1, 3]");
  EXPECT_EQ(ErrorOf("size: [64, 64]\nmargin_px: 40\n"),
            "sequences.yaml:line 2, margin_px: must be less than half the view's shorter side (32 px), got 40");
  EXPECT_EQ(ErrorOf("noise: {holes: [0.5, 2]}\n"), "sequences.yaml:line 1, noise.holes: must be whole numbers, got [0.5, 2]");
  EXPECT_EQ(ErrorOf("turntable: {speed: 3}\n"),
            "sequences.yaml:line 1, turntable.speed: unknown key 'speed' (known: centre_px, radius_cm, speed_deg_s, direction)");
}

}  // namespace
}  // namespace graspkit::augment
