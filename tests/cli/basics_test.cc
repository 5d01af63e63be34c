// SPDX-License-Identifier: MIT
// The behaviour every invocation shares: help, version, usage errors.
#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

using testing::RunGraspkit;

TEST(Cli, VersionPrintsTheVersion) {
  auto r = RunGraspkit({"version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("graspkit ", 0), 0u);
}

TEST(Cli, HelpListsCommands) {
  auto r = RunGraspkit({"help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("version"), std::string::npos);
}

TEST(Cli, UnknownCommandIsAUsageError) {
  auto r = RunGraspkit({"frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("graspkit: error:"), std::string::npos);
  EXPECT_NE(r.err.find("graspkit help"), std::string::npos);
}

TEST(Cli, HelpOfUnknownTopicFails) {
  auto r = RunGraspkit({"help", "frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "graspkit: error: unknown command 'frobnicate' (see 'graspkit help')\n");
}

}  // namespace
}  // namespace graspkit
