// SPDX-License-Identifier: MIT
#include "depth/grasp_rule.h"

#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit::depth {
namespace {

TEST(GraspRules, ReadTheSampleAndWriteWhatTheyRead) {
  const auto rules = ReadRules(testing::SourceDir() / "samples/depth/rules.yaml");
  ASSERT_TRUE(rules) << rules.error().ToString();
  EXPECT_EQ(rules->For("mug").rule, GraspRuleKind::kHandle);
  EXPECT_EQ(rules->For("bowl").rule, GraspRuleKind::kRim);
  EXPECT_EQ(rules->For("anything else").rule, GraspRuleKind::kTop);
  const auto again = ParseRules(RulesYaml(*rules), "again.yaml");
  ASSERT_TRUE(again) << again.error().ToString();
  EXPECT_EQ(RulesYaml(*again), RulesYaml(*rules));
}

TEST(GraspRules, ErrorsNameTheKeyAndTheLine) {
  auto unknown = ParseRules("band: 0.01\n", "r.yaml");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("band: unknown key"), std::string::npos) << unknown.error().message;
  auto rule = ParseRules("classes:\n  mug: {rule: pinch}\n", "r.yaml");
  ASSERT_FALSE(rule);
  EXPECT_NE(rule.error().message.find("classes.mug.rule"), std::string::npos) << rule.error().message;
  EXPECT_EQ(rule.error().where, "line 2");
  // YAML allows a list or a map as a key; found by fuzz/depth_yaml (it threw).
  auto key = ParseRules("classes:\n  ? [mug, cup]\n  : {rule: top}\n", "r.yaml");
  ASSERT_FALSE(key);
  EXPECT_NE(key.error().message.find("classes: a key must be plain text"), std::string::npos) << key.error().message;
  EXPECT_EQ(key.error().where, "line 2");
}

}  // namespace
}  // namespace graspkit::depth
