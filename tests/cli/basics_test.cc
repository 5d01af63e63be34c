// SPDX-License-Identifier: MIT
// The behaviour every invocation shares: help, version, usage errors.
#include <cstdlib>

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

// The binary opens OpenCV's imgcodecs (and its ~115 dependencies) only when it touches
// pixels (core/image_codecs.h): a command without images starts without them.
TEST(Cli, StartsWithoutTheImageCodecs) {
  setenv("LD_DEBUG", "libs", 1);  // the dynamic loader lists every library it opens on stderr
  auto r = RunGraspkit({"version"});
  unsetenv("LD_DEBUG");
  EXPECT_EQ(r.exit_code, 0);
  ASSERT_NE(r.err.find("libopencv_core"), std::string::npos) << "LD_DEBUG gave no library list";
  EXPECT_EQ(r.err.find("libopencv_imgcodecs"), std::string::npos);
  EXPECT_EQ(r.err.find("libgdal"), std::string::npos);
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
