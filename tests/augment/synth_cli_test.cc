// SPDX-License-Identifier: MIT
// `graspkit composite` and `graspkit sequences` end to end, through the real binary, on
// the project's own samples (samples/tabletop, samples/synthesis).
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "augment/npy.h"
#include "tests/kit/test_kit.h"

namespace graspkit::augment {
namespace {

namespace fs = std::filesystem;
using graspkit::testing::ReadText;
using graspkit::testing::RunGraspkit;
using graspkit::testing::SourceDir;
using graspkit::testing::TempDir;
using graspkit::testing::WriteText;

std::string Tabletop() { return (SourceDir() / "samples" / "tabletop" / "labelme").string(); }
std::string Backgrounds() { return (SourceDir() / "samples" / "synthesis" / "backgrounds").string(); }
std::string SampleConfig(const std::string& name) { return (SourceDir() / "samples" / "synthesis" / name).string(); }

std::map<std::string, std::string> Files(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = ReadText(entry.path());
  return files;
}

TEST(CompositeCommand, WritesCocoWithStackingGraphsAndTheEffectiveConfiguration) {
  TempDir dir;
  const auto result = RunGraspkit({"composite", "--objects", Tabletop(), "--backgrounds", Backgrounds(), "--count", "6", "--out",
                                   (dir / "scenes").string(), "--to", "coco", "--config", SampleConfig("composite.yaml"), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto report = nlohmann::json::parse(result.out);
  EXPECT_EQ(report["result"]["images"], 6);
  EXPECT_EQ(report["result"]["edge"], "blur");
  EXPECT_EQ(report["result"]["seed"], 7);
  EXPECT_TRUE(fs::is_directory(dir / "scenes"));
  for (int i = 0; i < 6; ++i) {
    const auto graph = nlohmann::json::parse(ReadText(dir / "scenes.stacking" / ("00000" + std::to_string(i) + ".json")));
    EXPECT_EQ(graph["image"], "00000" + std::to_string(i) + ".jpg");
    EXPECT_GE(graph["objects"].size(), 2u);
    EXPECT_LE(graph["objects"].size(), 4u);
  }
  const auto effective = nlohmann::json::parse(ReadText(dir / "scenes.graspkit.json"));
  EXPECT_EQ(effective["command"], "composite");
  EXPECT_EQ(effective["composite"]["seed"], 7);
  EXPECT_EQ(effective["composite"]["edge"], "blur");
  EXPECT_EQ(effective["write"]["format"], "coco");
  // What was written reads back as a dataset with 6 images.
  const auto info = RunGraspkit({"info", (dir / "scenes").string(), "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("\"images\": 6"), std::string::npos) << info.out;
}

TEST(CompositeCommand, SameSeedGivesIdenticalOutputWithOneOrTwoThreads) {
  TempDir dir;
  for (const std::string threads : {"1", "2"}) {
    const auto result = RunGraspkit({"composite", "--objects", Tabletop(), "--backgrounds", Backgrounds(), "--count", "8", "--out",
                                     (dir / ("t" + threads)).string(), "--seed", "5", "--threads", threads, "--quiet"});
    ASSERT_EQ(result.exit_code, 0) << result.err;
  }
  EXPECT_EQ(Files(dir / "t1"), Files(dir / "t2"));
  EXPECT_EQ(Files(dir / "t1.stacking"), Files(dir / "t2.stacking"));
}

TEST(CompositeCommand, BadConfigurationsAndSourcesSayWhatIsWrong) {
  TempDir dir;
  WriteText(dir / "bad.yaml", "seed: 1\nobjects: [-1, 3]\n");
  auto result = RunGraspkit({"composite", "--objects", Tabletop(), "--backgrounds", Backgrounds(), "--count", "2", "--out",
                             (dir / "out").string(), "--config", (dir / "bad.yaml").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "graspkit: error: " + (dir / "bad.yaml").string() +
                            ":line 2, objects: both ends must be within [0, 250], got [-1, 3]\n");
  result = RunGraspkit({"composite", "--objects", Tabletop(), "--backgrounds", Backgrounds(), "--count", "-4", "--out",
                        (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "graspkit: error: count must be at least 1, got -4\n");
  const std::string voc = (SourceDir() / "samples" / "tabletop" / "voc").string();
  result = RunGraspkit({"composite", "--objects", voc, "--backgrounds", Backgrounds(), "--count", "2", "--out", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find(": no object with a polygon or mask to cut out (51 objects in 10 images)"), std::string::npos)
      << result.err;
  fs::create_directories(dir / "tiny");
  WriteText(dir / "scale.yaml", "scale: [3, 4]\n");
  result = RunGraspkit({"composite", "--objects", Tabletop(), "--backgrounds", Backgrounds(), "--count", "2", "--out",
                        (dir / "out").string(), "--config", (dir / "scale.yaml").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("is smaller than object"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(SequencesCommand, WritesShardsWithLabelsAndTheEffectiveConfiguration) {
  TempDir dir;
  const auto result = RunGraspkit({"sequences", "--objects", Tabletop(), "--platform", "conveyor", "--count", "25", "--out",
                                   (dir / "seq").string(), "--shard-size", "10", "--size", "64", "--frames", "4", "--horizon", "3",
                                   "--config", SampleConfig("sequences.yaml"), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto report = nlohmann::json::parse(result.out);
  EXPECT_EQ(report["result"]["shards"], 3);
  EXPECT_EQ(report["result"]["platform"], "conveyor");
  const auto masks = ReadNpy(dir / "seq" / "shard_00002.npy");
  ASSERT_TRUE(masks) << masks.error().ToString();
  EXPECT_EQ(masks->shape, (std::vector<int64_t>{5, 4, 64, 64}));
  const auto labels = nlohmann::json::parse(ReadText(dir / "seq" / "shard_00002.json"));
  EXPECT_EQ(labels["platform"], "conveyor");
  EXPECT_EQ(labels["samples"][0]["id"], "000020");  // one object per sample: the id is the sample's
  EXPECT_EQ(labels["samples"][0]["steps"].size(), 3u);
  const auto effective = nlohmann::json::parse(ReadText(dir / "seq.graspkit.json"));
  EXPECT_EQ(effective["sequences"]["frames"], 4);
  EXPECT_EQ(effective["sequences"]["seed"], 3);
}

TEST(SequencesCommand, BadValuesSayWhatIsWrong) {
  TempDir dir;
  auto result = RunGraspkit({"sequences", "--objects", Tabletop(), "--count", "5", "--out", (dir / "seq").string(), "--frames", "0"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "graspkit: error: frames: value must be within [1, 64], got 0\n");
  result = RunGraspkit({"sequences", "--objects", Tabletop(), "--count", "0", "--out", (dir / "seq").string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "graspkit: error: count must be at least 1, got 0\n");
  EXPECT_FALSE(fs::exists(dir / "seq"));
}

TEST(SynthCommands, HelpStatesTheConventions) {
  for (const std::string command : {"composite", "sequences"}) {
    const auto result = RunGraspkit({command, "--help"});
    EXPECT_EQ(result.exit_code, 0);
    EXPECT_NE(result.out.find("clockwise on screen"), std::string::npos) << command;
  }
}

}  // namespace
}  // namespace graspkit::augment
