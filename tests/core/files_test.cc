// SPDX-License-Identifier: MIT
#include "core/files.h"

#include <algorithm>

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

TEST(ListFiles, FollowsLinksAndSkipsFoldersAndNamesWithoutExtension) {
  TempDir tmp;
  testing::WriteText(tmp / "a.xml", "x");
  fs::create_directories(tmp / "folder.xml");
  testing::WriteText(tmp / ".xml", "x");  // a hidden file, not an extension
  testing::WriteText(tmp / "noext", "x");
  fs::create_symlink(tmp / "a.xml", tmp / "link.xml");
  fs::create_symlink(tmp / "gone.xml", tmp / "dangling.xml");
  auto files = ListFiles(tmp.path(), {".xml"});
  ASSERT_TRUE(files);
  ASSERT_EQ(files->size(), 2u);
  EXPECT_EQ((*files)[0], tmp / "a.xml");
  EXPECT_EQ((*files)[1], tmp / "link.xml");
  auto all = ListFiles(tmp.path(), {});
  ASSERT_TRUE(all);
  EXPECT_EQ(all->size(), 4u);  // a.xml, .xml, noext, link.xml
}

TEST(ListFiles, RecursesInPathOrderWhenAsked) {
  TempDir tmp;
  testing::WriteText(tmp / "b" / "x.txt", "x");
  testing::WriteText(tmp / "a.txt", "x");
  testing::WriteText(tmp / "b.txt", "x");
  auto flat = ListFiles(tmp.path(), {".txt"});
  ASSERT_TRUE(flat);
  EXPECT_EQ(flat->size(), 2u);
  auto deep = ListFiles(tmp.path(), {".txt"}, Recurse::kYes);
  ASSERT_TRUE(deep);
  ASSERT_EQ(deep->size(), 3u);
  EXPECT_EQ((*deep)[0], tmp / "a.txt");
  EXPECT_EQ((*deep)[1], tmp / "b" / "x.txt");  // path order: "b" before "b.txt"
  EXPECT_EQ((*deep)[2], tmp / "b.txt");
}

TEST(WalkFiles, VisitsFilesBelowWithoutFollowingFolderLinksAndStopsWhenAsked) {
  TempDir tmp;
  testing::WriteText(tmp / "a" / "b" / "deep.txt", "x");
  testing::WriteText(tmp / "top.txt", "x");
  fs::create_directories(tmp / "empty");
  fs::create_directory_symlink(tmp / "a", tmp / "link-to-a");
  fs::create_symlink(tmp / "top.txt", tmp / "link-to-top.txt");
  std::vector<std::string> seen;
  ASSERT_TRUE(WalkFiles(tmp.path(), [&](const std::string& folder, std::string_view name) {
    seen.push_back(fs::path(folder + std::string(name)).lexically_relative(tmp.path()).string());
    return true;
  }));
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<std::string>{"a/b/deep.txt", "link-to-top.txt", "top.txt"}));
  int visits = 0;
  ASSERT_TRUE(WalkFiles(tmp.path(), [&](const std::string&, std::string_view) { return ++visits < 1; }));
  EXPECT_EQ(visits, 1);
  EXPECT_FALSE(WalkFiles(tmp / "top.txt", [](const std::string&, std::string_view) { return true; }));
}

TEST(ListFiles, NamesAMissingFolder) {
  TempDir tmp;
  auto r = ListFiles(tmp / "nope", {".xml"});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().ToString(), (tmp / "nope").string() + ": not a folder");
}

TEST(AtomicOutput, StagesBesideTheTargetUnderAHiddenName) {
  TempDir tmp;
  auto out = AtomicOutput::Create(tmp / "out.json", Overwrite::kNo);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->staging().parent_path(), tmp.path());
  EXPECT_EQ(out->staging().filename().string().rfind(".out.json.partial-", 0), 0u);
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
