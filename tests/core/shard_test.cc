// SPDX-License-Identifier: MIT
#include "core/shard.h"

#include <algorithm>
#include <map>

#include <gtest/gtest.h>

namespace graspkit {
namespace {

std::vector<std::string> Keys(int n) {
  std::vector<std::string> keys;
  for (int i = 0; i < n; ++i) keys.push_back("images/img_" + std::to_string(i) + ".jpg");
  return keys;
}

EnvironmentFn Env(std::map<std::string, std::string> values) {
  auto held = std::make_shared<std::map<std::string, std::string>>(std::move(values));
  return [held](const char* name) -> const char* {
    const auto it = held->find(name);
    return it == held->end() ? nullptr : it->second.c_str();
  };
}

TEST(Shard, EveryItemInExactlyOneShardAndSizesDifferByAtMostOne) {
  const std::vector<std::string> keys = Keys(1003);
  std::vector<int> owner(keys.size(), -1);
  size_t smallest = keys.size(), largest = 0;
  for (int k = 0; k < 7; ++k) {
    const std::vector<size_t> mine = Shard{k, 7}.Select(keys);
    EXPECT_TRUE(std::is_sorted(mine.begin(), mine.end()));
    smallest = std::min(smallest, mine.size());
    largest = std::max(largest, mine.size());
    for (size_t i : mine) {
      EXPECT_EQ(owner[i], -1) << keys[i];
      owner[i] = k;
    }
  }
  EXPECT_EQ(std::count(owner.begin(), owner.end(), -1), 0);
  EXPECT_LE(largest - smallest, 1u);
}

TEST(Shard, OwnerDependsOnTheSetOfKeysNotTheirOrder) {
  std::vector<std::string> keys = Keys(200);
  std::vector<std::string> reversed(keys.rbegin(), keys.rend());
  for (int k = 0; k < 4; ++k) {
    std::vector<std::string> a, b;
    for (size_t i : Shard{k, 4}.Select(keys)) a.push_back(keys[i]);
    for (size_t i : Shard{k, 4}.Select(reversed)) b.push_back(reversed[i]);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b);
  }
}

TEST(Shard, PinnedAcrossPlatforms) {
  // Shards of a run may run on different machines: the split must never change.
  const std::vector<size_t> mine = Shard{1, 3}.Select(Keys(10));
  EXPECT_EQ(mine, (std::vector<size_t>{0, 4, 8}));
}

TEST(Shard, WholeRunSelectsEverything) {
  EXPECT_EQ(Shard{}.Select(Keys(3)), (std::vector<size_t>{0, 1, 2}));
}

TEST(ParseShard, ExplicitKOverN) {
  const Result<Shard> shard = ParseShard("2/5", Env({}));
  ASSERT_TRUE(shard) << shard.error().ToString();
  EXPECT_EQ(shard->index, 2);
  EXPECT_EQ(shard->count, 5);
  EXPECT_EQ(shard->ToString(), "2/5");
}

TEST(ParseShard, RefusesWhatIsNotAShard) {
  for (const char* text : {"5/5", "-1/3", "1", "a/3", "1/0", "1/", "/3", "1/3x", "1/100001"}) {
    const Result<Shard> shard = ParseShard(text, Env({}));
    EXPECT_FALSE(shard) << text;
  }
  EXPECT_EQ(ParseShard("5/5", Env({})).error().message,
            "--shard 5/5: shard 5 of 5 does not exist (K must be within 0..N-1)");
}

TEST(ParseShard, AutoFromGraspkitVariables) {
  const Result<Shard> shard = ParseShard("auto", Env({{"GRASPKIT_SHARD", "3"}, {"GRASPKIT_SHARDS", "8"}}));
  ASSERT_TRUE(shard) << shard.error().ToString();
  EXPECT_EQ(shard->ToString(), "3/8");
}

TEST(ParseShard, AutoFromASlurmArrayWithOffsetAndStep) {
  // --array=1-4 and --array=10-40:10 both give shards 0..3 of 4.
  Result<Shard> shard = ParseShard(
      "auto", Env({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  ASSERT_TRUE(shard) << shard.error().ToString();
  EXPECT_EQ(shard->ToString(), "3/4");
  shard = ParseShard("auto", Env({{"SLURM_ARRAY_TASK_ID", "30"}, {"SLURM_ARRAY_TASK_MIN", "10"},
                                  {"SLURM_ARRAY_TASK_STEP", "10"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  ASSERT_TRUE(shard) << shard.error().ToString();
  EXPECT_EQ(shard->ToString(), "2/4");
  EXPECT_FALSE(ParseShard("auto", Env({{"SLURM_ARRAY_TASK_ID", "35"}, {"SLURM_ARRAY_TASK_MIN", "10"},
                                       {"SLURM_ARRAY_TASK_STEP", "10"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})));
}

TEST(ParseShard, AutoFromAKubernetesIndexedJobNeedsTheCount) {
  const Result<Shard> shard = ParseShard("auto/6", Env({{"JOB_COMPLETION_INDEX", "5"}}));
  ASSERT_TRUE(shard) << shard.error().ToString();
  EXPECT_EQ(shard->ToString(), "5/6");
  EXPECT_EQ(ParseShard("auto", Env({{"JOB_COMPLETION_INDEX", "5"}})).error().message,
            "--shard auto: the shard count is not known (set GRASPKIT_SHARDS, or give it: --shard auto/N)");
  EXPECT_FALSE(ParseShard("auto/6", Env({{"JOB_COMPLETION_INDEX", "6"}})));
  EXPECT_EQ(ParseShard("auto", Env({})).error().message,
            "--shard auto: none of GRASPKIT_SHARD, SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX is set");
  EXPECT_EQ(ParseShard("auto/2", Env({{"JOB_COMPLETION_INDEX", "x1"}})).error().message,
            "--shard auto: JOB_COMPLETION_INDEX=x1 is not a whole number");
}

TEST(RunHash, IgnoresWhatDiffersBetweenShardsOfOneRun) {
  nlohmann::ordered_json a = {{"command", "augment"}, {"seed", 1}, {"threads", 2}};
  nlohmann::ordered_json b = {{"command", "augment"}, {"seed", 1}, {"threads", 1}, {"shard", {{"index", 1}}}};
  EXPECT_EQ(RunHash(a), RunHash(b));
  b["seed"] = 2;
  EXPECT_NE(RunHash(a), RunHash(b));
  EXPECT_EQ(RunHash(a).size(), 16u);
}

}  // namespace
}  // namespace graspkit
