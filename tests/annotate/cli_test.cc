// SPDX-License-Identifier: MIT
// The annotate commands run as a user runs them: exit codes, --json, usage errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/annotate/lint_fixture.h"
#include "tests/kit/test_kit.h"

namespace graspkit::annotate {
namespace {

using testing::RunGraspkit;
using testing::TempDir;

TEST(LintCommand, ExitCodeOneOnErrorsAndJsonListsFindings) {
  TempDir dir;
  const test::XmlFixture f = test::WriteXmlFixture(dir / "set");
  auto r = RunGraspkit({"lint", f.root.string(), "--classes", test::WriteClassList(dir / "c.txt").string(), "--json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["result"]["errors"], 11);
  EXPECT_EQ(j["result"]["warnings"], 7);
  EXPECT_EQ(j["result"]["findings"].size(), 18u);
  EXPECT_EQ(j["result"]["findings"][1]["code"], "image-missing");
  EXPECT_EQ(r.err, "");
}

TEST(LintCommand, CleanDatasetExitsZeroAndFixWritesTheRepair) {
  TempDir dir;
  const test::XmlFixture f = test::WriteXmlFixture(dir / "set", /*only_fixable=*/true);
  auto before = RunGraspkit({"lint", f.root.string(), "--min-instances", "0"});
  EXPECT_EQ(before.exit_code, 1);
  auto fixed = RunGraspkit({"lint", f.root.string(), "--min-instances", "0", "--fix", "--out", (dir / "fixed").string()});
  EXPECT_EQ(fixed.exit_code, 0) << fixed.out << fixed.err;
  EXPECT_NE(fixed.out.find("fixed: Annotations/000007.xml:annotation/object[2] (line 23): clipped the box to the image"),
            std::string::npos)
      << fixed.out;
  auto after = RunGraspkit({"lint", (dir / "fixed").string(), "--min-instances", "0"});
  EXPECT_EQ(after.exit_code, 0) << after.out;
  EXPECT_NE(after.out.find("0 errors, 0 warnings"), std::string::npos) << after.out;
}

TEST(LintCommand, FixWithoutOutIsAUsageError) {
  TempDir dir;
  const test::XmlFixture f = test::WriteXmlFixture(dir / "set", /*only_fixable=*/true);
  auto r = RunGraspkit({"lint", f.root.string(), "--fix"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "graspkit: error: --fix needs --out DIR (the repaired dataset is written there)\n");
}

TEST(SplitCommand, WritesListsAndReportsCounts) {
  TempDir dir;
  const test::XmlFixture f = test::WriteXmlFixture(dir / "set", /*only_fixable=*/true);
  auto r = RunGraspkit({"split", f.root.string(), "--ratios", "0.8,0.2", "--stratify", "--seed", "7", "--lenient",
                        "--overwrite", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["result"]["splits"][0]["samples"], 8);
  EXPECT_EQ(j["result"]["splits"][1]["samples"], 2);
  auto bad = RunGraspkit({"split", f.root.string(), "--ratios", "0.8,x"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "graspkit: error: --ratios: 'x' is not a number (give fractions like 0.8,0.2)\n");
  auto sum = RunGraspkit({"split", f.root.string(), "--ratios", "0.8,0.3"});
  EXPECT_EQ(sum.exit_code, 1);
  EXPECT_EQ(sum.err, "graspkit: error: split options: ratios add up to 1.1, must add up to 1\n");
}

TEST(DrawCommand, WritesOnePicturePerImage) {
  TempDir dir;
  const test::XmlFixture f = test::WriteXmlFixture(dir / "set", /*only_fixable=*/true);
  auto r = RunGraspkit({"draw", f.root.string(), (dir / "out").string(), "--lenient"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("10 pictures written"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "000018.png"));
}

TEST(GraspsCommand, UnknownRuleNamesTheKnownOnes) {
  TempDir dir;
  const test::XmlFixture f = test::WriteXmlFixture(dir / "set", /*only_fixable=*/true);
  auto r = RunGraspkit({"grasps", f.root.string(), (dir / "out").string(), "--rule", "pinch"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: unknown grasp rule 'pinch' (known: narrow-side, principal-axes)\n");
  // VOC has no place for grasps: refused before anything is read or written.
  auto voc = RunGraspkit({"grasps", f.root.string(), (dir / "out").string(), "--rule", "narrow-side", "--to", "voc"});
  EXPECT_EQ(voc.exit_code, 1);
  EXPECT_EQ(voc.err.rfind("graspkit: error: format voc cannot hold grasps; write one of: ", 0), 0u) << voc.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace graspkit::annotate
