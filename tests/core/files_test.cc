// SPDX-License-Identifier: MIT
#include "core/files.h"

#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

using testing::TempDir;

TEST(ReadFile, MissingFileNamesThePath) {
  TempDir tmp;
  auto r = ReadFile(tmp / "nope.txt");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().ToString(), (tmp / "nope.txt").string() + ": file not found");
}

TEST(ListFiles, FiltersByLowerCaseExtensionAndSorts) {
  TempDir tmp;
  testing::WriteText(tmp / "b.XML", "x");
  testing::WriteText(tmp / "a.xml", "x");
  testing::WriteText(tmp / "c.json", "x");
  auto files = ListFiles(tmp.path(), {".xml"});
  ASSERT_TRUE(files);
  ASSERT_EQ(files->size(), 2u);
  EXPECT_EQ((*files)[0].filename(), "a.xml");
  EXPECT_EQ((*files)[1].filename(), "b.XML");
}

TEST(AtomicOutput, TargetAppearsOnlyOnCommit) {
  TempDir tmp;
  const auto target = tmp / "out";
  auto out = AtomicOutput::Create(target, Overwrite::kNo);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->MakeDirectory());
  testing::WriteText(out->staging() / "a.txt", "hello");
  EXPECT_FALSE(fs::exists(target));
  ASSERT_TRUE(out->Commit());
  EXPECT_EQ(testing::ReadText(target / "a.txt"), "hello");
}

TEST(AtomicOutput, UncommittedOutputLeavesNothing) {
  TempDir tmp;
  {
    auto out = AtomicOutput::Create(tmp / "out", Overwrite::kNo);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->MakeDirectory());
    testing::WriteText(out->staging() / "a.txt", "half");
  }
  EXPECT_TRUE(fs::is_empty(tmp.path()));
}

TEST(AtomicOutput, RefusesExistingTargetWithoutOverwrite) {
  TempDir tmp;
  testing::WriteText(tmp / "out.json", "old");
  auto refused = AtomicOutput::Create(tmp / "out.json", Overwrite::kNo);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("--overwrite"), std::string::npos);

  auto out = AtomicOutput::Create(tmp / "out.json", Overwrite::kYes);
  ASSERT_TRUE(out);
  ASSERT_TRUE(WriteFile(out->staging(), "new"));
  EXPECT_EQ(testing::ReadText(tmp / "out.json"), "old");
  ASSERT_TRUE(out->Commit());
  EXPECT_EQ(testing::ReadText(tmp / "out.json"), "new");
}

}  // namespace
}  // namespace graspkit
