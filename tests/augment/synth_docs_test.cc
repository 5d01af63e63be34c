// SPDX-License-Identifier: MIT
// docs/synthesis.md documents every key the two configurations have.
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "augment/composite_config.h"
#include "augment/sequence_config.h"
#include "tests/kit/test_kit.h"

namespace graspkit::augment {
namespace {

// Key paths of an effective configuration: "seed", "noise.p", ... (nested maps are
// written in block style, two spaces deep).
std::vector<std::string> KeyPaths(const std::string& yaml) {
  std::vector<std::string> keys;
  std::string parent;
  std::istringstream lines(yaml);
  static const std::regex kKey(R"(^( *)([A-Za-z_]+):)");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, kKey)) continue;
    if (m[1].length() == 0) {
      parent = m[2];
      keys.push_back(parent);
    } else {
      keys.push_back(parent + "." + m[2].str());
    }
  }
  return keys;
}

void ExpectDocumented(const std::string& yaml) {
  const std::string docs = graspkit::testing::ReadText(graspkit::testing::SourceDir() / "docs" / "synthesis.md");
  const std::vector<std::string> keys = KeyPaths(yaml);
  EXPECT_GT(keys.size(), 15u);
  for (const std::string& key : keys) {
    const bool nested_parent = yaml.find(key + ":\n") != std::string::npos;  // a map of keys, documented by them
    if (nested_parent) continue;
    EXPECT_NE(docs.find("`" + key + "`"), std::string::npos) << key << " is not in docs/synthesis.md";
  }
}

TEST(SynthesisDocs, EveryCompositeKeyIsDocumented) { ExpectDocumented(WriteCompositeConfig(CompositeConfig{})); }
TEST(SynthesisDocs, EverySequenceKeyIsDocumented) { ExpectDocumented(WriteSequenceConfig(SequenceConfig{})); }

}  // namespace
}  // namespace graspkit::augment
