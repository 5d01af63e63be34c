// SPDX-License-Identifier: MIT
// --shard K/N and graspkit merge end to end: N shards run as N parallel processes, then
// merged, give the bytes one run gives (docs/scale.md).
#include <cstdlib>
#include <future>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::RunGraspkit;
using testing::TempDir;
using testing::TreeOf;

const fs::path kSamples = testing::SourceDir() / "samples";

// Runs `command` + {OUT_k, "--shard", "k/n"} for k = 0..n-1 as parallel processes; the outputs.
std::vector<fs::path> RunShards(const std::vector<std::string>& command, const std::string& out_flag,
                                const fs::path& prefix, int n) {
  std::vector<std::future<CommandResult>> runs;
  std::vector<fs::path> outs;
  for (int k = 0; k < n; ++k) {
    outs.push_back(prefix.string() + std::to_string(k));
    std::vector<std::string> args = command;
    if (!out_flag.empty()) args.push_back(out_flag);
    args.push_back(outs.back().string());
    args.insert(args.end(), {"--shard", std::to_string(k) + "/" + std::to_string(n), "--threads", "1"});
    runs.push_back(std::async(std::launch::async, [args] { return RunGraspkit(args); }));
  }
  for (auto& run : runs) {
    const CommandResult r = run.get();
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  return outs;
}

// The merged shards equal the single run's output, file for file and byte for byte.
void ExpectMergeIsTheSingleRun(const std::vector<fs::path>& parts, const fs::path& single) {
  std::vector<std::string> merge = {"merge"};
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) merge.push_back(it->string());  // any order
  const fs::path merged = single.string() + "-merged";
  merge.insert(merge.end(), {"--out", merged.string()});
  const CommandResult r = RunGraspkit(merge);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto expected = TreeOf(single), got = TreeOf(merged);
  ASSERT_FALSE(expected.empty());
  ASSERT_EQ(got.size(), expected.size()) << single;
  for (const auto& [path, bytes] : expected) {
    ASSERT_TRUE(got.count(path)) << path;
    EXPECT_TRUE(got.at(path) == bytes) << single << ": " << path << " differs";
  }
  const nlohmann::json config = nlohmann::json::parse(testing::ReadText(merged.string() + ".graspkit.json"));
  EXPECT_EQ(config["merged"]["shards"], parts.size());
  EXPECT_FALSE(config.contains("shard"));
}

std::vector<std::string> AugmentCommand(const std::string& to) {
  return {"augment", (kSamples / "tabletop/labelme").string(), "--config", (kSamples / "sorting_paper.yaml").string(),
          "--copies", "2", "--to", to, "--quiet"};
}

TEST(Shards, AugmentInFourParallelShardsMergesToTheSingleRunInEveryFormat) {
  TempDir tmp;
  for (const std::string to : {"coco", "yolo", "yolo-seg", "yolo-obb", "voc", "rolabelimg", "labelme", "dota",
                               "boxlist", "cornell", "jacquard", "webdataset"}) {
    SCOPED_TRACE(to);
    const fs::path single = tmp / ("one-" + to);
    std::vector<std::string> one = AugmentCommand(to);
    one.push_back(single.string());
    const CommandResult r = RunGraspkit(one);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<fs::path> parts = RunShards(AugmentCommand(to), "", tmp / ("part-" + to + "-"), 4);
    ExpectMergeIsTheSingleRun(parts, single);
  }
}

TEST(Shards, ConvertShardsMergeToTheSingleConversion) {
  TempDir tmp;
  for (const std::string to : {"coco", "voc", "yolo"}) {
    const std::vector<std::string> command = {"convert", (kSamples / "tabletop/voc").string(), "--to", to};
    std::vector<std::string> one = command;
    one.push_back((tmp / ("one-" + to)).string());
    ASSERT_EQ(RunGraspkit(one).exit_code, 0);
    // convert takes no --threads: RunShards' is refused, so shards run here.
    std::vector<fs::path> parts;
    for (int k = 0; k < 3; ++k) {
      std::vector<std::string> args = command;
      parts.push_back(tmp / ("part-" + to + std::to_string(k)));
      args.insert(args.end(), {parts.back().string(), "--shard", std::to_string(k) + "/3"});
      const CommandResult r = RunGraspkit(args);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_NE(r.out.find("shard " + std::to_string(k) + "/3: "), std::string::npos) << r.out;
    }
    ExpectMergeIsTheSingleRun(parts, tmp / ("one-" + to));
  }
}

TEST(Shards, CompositeShardsMergeWithTheirStackingGraphs) {
  TempDir tmp;
  const std::vector<std::string> command = {
      "composite", "--objects", (kSamples / "tabletop/labelme").string(), "--backgrounds",
      (kSamples / "synthesis/backgrounds").string(), "--config", (kSamples / "synthesis/composite.yaml").string(),
      "--count", "12", "--to", "coco", "--quiet"};
  std::vector<std::string> one = command;
  one.insert(one.end(), {"--out", (tmp / "one").string()});
  ASSERT_EQ(RunGraspkit(one).exit_code, 0);
  const std::vector<fs::path> parts = RunShards(command, "--out", tmp / "part", 3);
  ExpectMergeIsTheSingleRun(parts, tmp / "one");
  EXPECT_EQ(TreeOf(tmp / "one.stacking"), TreeOf(tmp / "one-merged.stacking"));
  EXPECT_EQ(TreeOf(tmp / "one.stacking").size(), 12u);
}

TEST(Shards, SequenceShardsSplitWholePackedFiles) {
  TempDir tmp;
  const std::vector<std::string> command = {
      "sequences", "--objects", (kSamples / "tabletop/labelme").string(), "--config",
      (kSamples / "synthesis/sequences.yaml").string(), "--count", "25", "--shard-size", "5", "--png", "--quiet"};
  std::vector<std::string> one = command;
  one.insert(one.end(), {"--out", (tmp / "one").string()});
  ASSERT_EQ(RunGraspkit(one).exit_code, 0);
  const std::vector<fs::path> parts = RunShards(command, "--out", tmp / "part", 4);
  size_t packed = 0;
  for (const fs::path& part : parts)
    for (const auto& [path, bytes] : TreeOf(part)) packed += path.ends_with(".npy");
  EXPECT_EQ(packed, 5u);
  ExpectMergeIsTheSingleRun(parts, tmp / "one");
}

// Three shards of the augment run at tmp/p0..p2 (and `seed` as given).
std::vector<fs::path> AugmentShards(const TempDir& tmp, const std::string& name, int n, const std::string& seed = "1") {
  std::vector<std::string> command = AugmentCommand("coco");
  command.insert(command.end(), {"--seed", seed});
  return RunShards(command, "", tmp / name, n);
}

TEST(Merge, RefusesShardsOfDifferentRunsMissingOrGivenTwice) {
  TempDir tmp;
  const std::vector<fs::path> parts = AugmentShards(tmp, "p", 3);
  const std::vector<fs::path> other = AugmentShards(tmp, "q", 3, "2");
  const std::vector<fs::path> four = AugmentShards(tmp, "r", 4);
  const std::string out = (tmp / "out").string();
  auto merge = [&](std::vector<fs::path> given) {
    std::vector<std::string> args = {"merge"};
    for (const fs::path& p : given) args.push_back(p.string());
    args.insert(args.end(), {"--out", out});
    return RunGraspkit(args);
  };
  CommandResult r = merge({parts[0], parts[2]});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: merge: 1 of the 3 shards missing: 1\n");
  r = merge({parts[0], parts[1], parts[1], parts[2]});
  EXPECT_EQ(r.err, "graspkit: error: merge: shard 1 of 3 given twice: " + parts[1].string() + " and " +
                       parts[1].string() + "\n");
  r = merge({parts[0], parts[1], other[2]});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("graspkit: error: merge: parts of different runs: " + parts[0].string() + " (run "),
            std::string::npos)
      << r.err;
  r = merge({parts[0], four[1], parts[2]});
  EXPECT_EQ(r.err, "graspkit: error: merge: " + parts[0].string() + " is shard 0 of 3 but " + four[1].string() +
                       " is shard 1 of 4\n");
  r = merge({parts[0], parts[1], parts[2], kSamples / "tabletop/labelme"});
  EXPECT_NE(r.err.find("is a shard but " + (kSamples / "tabletop/labelme").string() + " is not"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Merge, ShardFromTheEnvironmentOfAJobArray) {
  TempDir tmp;
  std::vector<std::string> command = AugmentCommand("yolo");
  command.insert(command.end(), {(tmp / "slurm").string(), "--shard", "auto"});
  ::setenv("SLURM_ARRAY_TASK_ID", "3", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "1", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "5", 1);
  const CommandResult r = RunGraspkit(command);
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("shard 2/5: 2 of the 10 images"), std::string::npos) << r.out;
  const nlohmann::json config = nlohmann::json::parse(testing::ReadText(tmp / "slurm.graspkit.json"));
  EXPECT_EQ(config["shard"]["index"], 2);
  EXPECT_EQ(config["shard"]["count"], 5);
  EXPECT_EQ(config["shard"]["items"].size(), 6u);  // 2 images x (original + 2 copies)

  const CommandResult bad = RunGraspkit({"augment", (kSamples / "tabletop/labelme").string(), (tmp / "x").string(),
                                         "--config", (kSamples / "sorting_paper.yaml").string(), "--shard", "4/4"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.err, "graspkit: error: --shard 4/4: shard 4 of 4 does not exist (K must be within 0..N-1)\n");
}

TEST(Merge, JoinsDatasetsWithAClassMapAndRefusesImagesOfTheSameName) {
  TempDir tmp;
  const fs::path a = tmp / "a", b = tmp / "b";
  ASSERT_EQ(RunGraspkit({"convert", (kSamples / "tabletop/voc").string(), a.string(), "--to", "coco"}).exit_code, 0);
  ASSERT_EQ(RunGraspkit({"augment", (kSamples / "tabletop/labelme").string(), b.string(), "--config",
                         (kSamples / "sorting_paper.yaml").string(), "--copies", "1", "--quiet"})
                .exit_code,
            0);
  CommandResult r = RunGraspkit({"merge", a.string(), b.string(), "--out", (tmp / "ab").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("merge: the image 'tabletop_01.jpg' is in " + a.string() + " and in " + b.string()),
            std::string::npos)
      << r.err;
  testing::WriteText(tmp / "map.yaml", "mug: cup\nbottle: null\n");
  r = RunGraspkit({"merge", a.string(), b.string(), "--out", (tmp / "ab").string(), "--lenient", "--class-map",
                   (tmp / "map.yaml").string(), "--to", "coco", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["result"]["samples"], 20);  // 10 of a, 10 copies of b (b's 10 originals left out)
  EXPECT_EQ(j["counts"]["images left out: a part before had an image of the same name"], 10);
  EXPECT_GT(j["counts"]["objects dropped by the class map"].get<int>(), 0);
  const nlohmann::json coco = nlohmann::json::parse(testing::ReadText(tmp / "ab/annotations/instances_train.json"));
  std::vector<std::string> names;
  for (const auto& c : coco["categories"]) names.push_back(c["name"]);
  EXPECT_EQ(std::count(names.begin(), names.end(), "mug"), 0);
  EXPECT_EQ(std::count(names.begin(), names.end(), "bottle"), 0);
  EXPECT_EQ(std::count(names.begin(), names.end(), "cup"), 1);

  testing::WriteText(tmp / "bad.yaml", "mug: [a, b]\n");
  r = RunGraspkit({"merge", a.string(), "--out", (tmp / "c").string(), "--class-map", (tmp / "bad.yaml").string()});
  EXPECT_EQ(r.err, "graspkit: error: " + (tmp / "bad.yaml").string() + ":line 1: class 'mug': expected a new name or null\n");
}

}  // namespace
}  // namespace graspkit
