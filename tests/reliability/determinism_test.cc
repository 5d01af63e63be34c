// SPDX-License-Identifier: MIT
// Every command that writes data makes the same bytes with --threads 1, 2 and 8, and on
// two runs with the same seed (DESIGN.md: random streams seeded by seed, item and copy).
#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"
#include "tests/reliability/commands.h"

namespace graspkit::testing {
namespace {

class SameBytes : public ::testing::TestWithParam<WritingCommand> {};

TEST_P(SameBytes, WhateverTheThreadsAndOnEveryRun) {
  const WritingCommand& command = GetParam();
  TempDir tmp;
  std::vector<std::string> seed;
  if (command.has_seed) seed = {"--seed", "7"};
  std::map<std::string, std::map<std::string, std::string>> outputs;
  for (const std::string threads : {"1", "2", "8", "2 again"}) {
    const fs::path out = tmp / ("threads-" + std::to_string(outputs.size()));
    std::vector<std::string> args = command.args(out.string());
    args.insert(args.end(), seed.begin(), seed.end());
    if (command.has_threads) {
      args.push_back("--threads");
      args.push_back(threads.substr(0, 1));
    }
    const FaultResult run = RunGraspkitWithFault(args, {});
    ASSERT_EQ(run.exit_code, command.exit_code) << run.err;
    outputs[threads] = TreeOf(out);
    ASSERT_FALSE(outputs[threads].empty());
  }
  for (const auto& [threads, tree] : outputs) {
    EXPECT_EQ(tree.size(), outputs["1"].size()) << "--threads " << threads;
    for (const auto& [file, bytes] : outputs["1"]) {
      const auto it = tree.find(file);
      ASSERT_NE(it, tree.end()) << file << " missing with --threads " << threads;
      EXPECT_TRUE(it->second == bytes) << file << " differs with --threads " << threads;
    }
  }
}

std::string NameOf(const ::testing::TestParamInfo<WritingCommand>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Commands, SameBytes, ::testing::ValuesIn(WritingCommands()), NameOf);

}  // namespace
}  // namespace graspkit::testing
