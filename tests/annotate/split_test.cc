// SPDX-License-Identifier: MIT
// split written the way each format expects, read back by the formats readers.
#include "annotate/split.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/annotate/fixture_images.h"
#include "tests/kit/test_kit.h"

namespace graspkit::annotate {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

// A dataset of `n` images (scene<k>_frame<f>.jpg, 5 frames per scene) with one or two
// objects each, written in `format` to `out`.
fs::path WriteDataset(const fs::path& dir, formats::Format format, int n) {
  Dataset d;
  d.root = dir / "source";
  const int cup = d.AddCategory("cup"), bowl = d.AddCategory("bowl");
  for (int i = 0; i < n; ++i) {
    Sample s;
    s.image_path = fmt::format("scene{}_frame{}.jpg", i / 5, i % 5);
    s.width = 64;
    s.height = 48;
    WriteText(d.root / s.image_path, test::EncodedImage(".jpg", 64, 48, 3, i));
    Object o;
    o.category_id = i % 4 == 0 ? bowl : cup;
    o.geometry = Box{5, 5, 20.0 + i % 7, 30};
    s.objects.push_back(o);
    d.samples.push_back(s);
  }
  formats::WriteOptions write;
  write.format = format;
  Report report;
  const fs::path out = dir / "set";
  EXPECT_TRUE(formats::Write(d, out, write, report));
  return out;
}

SplitOptions Ratios(std::vector<double> ratios, uint64_t seed) {
  SplitOptions o;
  o.ratios = std::move(ratios);
  o.seed = seed;
  return o;
}

std::map<std::string, std::string> SplitsRead(const fs::path& path) {
  Report report;
  auto d = formats::Read(path, formats::ReadOptions{}, report);
  EXPECT_TRUE(d) << d.error().ToString();
  std::map<std::string, std::string> out;
  for (const Sample& s : d->samples) out[s.Stem()] = s.split;
  return out;
}

TEST(Split, VocInPlaceWritesImageSetsTheReaderReadsBack) {
  TempDir dir;
  const fs::path set = WriteDataset(dir.path(), formats::Format::kVoc, 20);
  Report report;
  SplitOptions options = Ratios({0.7, 0.2, 0.1}, 4);
  auto plan = Split(set, formats::ReadOptions{}, options, SplitOutput{}, report);
  ASSERT_TRUE(plan) << plan.error().ToString();
  EXPECT_EQ(plan->samples, (std::vector<int64_t>{14, 4, 2}));
  const fs::path main = set / "ImageSets" / "Main";
  for (const char* name : {"train.txt", "val.txt", "test.txt", "trainval.txt", "cup_train.txt", "bowl_test.txt"})
    EXPECT_TRUE(fs::exists(main / name)) << name;
  const auto splits = SplitsRead(set);
  int train = 0;
  for (const auto& [stem, split] : splits) train += split == "train";
  EXPECT_EQ(train, 14);
  // Flags follow the VOC devkit: 1 = has the class, -1 = has not.
  const std::string bowl_train = ReadText(main / "bowl_train.txt");
  EXPECT_NE(bowl_train.find(" 1\n"), std::string::npos);
  EXPECT_NE(bowl_train.find("-1\n"), std::string::npos);

  // Split files are not replaced without overwrite.
  Report again;
  auto refused = Split(set, formats::ReadOptions{}, options, SplitOutput{}, again);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().ToString(), (main / "train.txt").string() + ": output exists (use --overwrite to replace it)");
}

TEST(Split, SameSeedSameFilesDifferentSeedDifferent) {
  TempDir dir;
  const fs::path set = WriteDataset(dir.path(), formats::Format::kVoc, 30);
  fs::copy(set, dir / "copy", fs::copy_options::recursive);
  Report r1, r2;
  ASSERT_TRUE(Split(set, formats::ReadOptions{}, Ratios({0.8, 0.2}, 11), SplitOutput{}, r1));
  ASSERT_TRUE(Split(dir / "copy", formats::ReadOptions{}, Ratios({0.8, 0.2}, 11), SplitOutput{}, r2));
  EXPECT_EQ(ReadText(set / "ImageSets/Main/test.txt"), ReadText(dir / "copy/ImageSets/Main/test.txt"));
  SplitOutput overwrite;
  overwrite.overwrite = Overwrite::kYes;
  ASSERT_TRUE(Split(dir / "copy", formats::ReadOptions{}, Ratios({0.8, 0.2}, 12), overwrite, r2));
  EXPECT_NE(ReadText(set / "ImageSets/Main/test.txt"), ReadText(dir / "copy/ImageSets/Main/test.txt"));
}

TEST(Split, GroupedScenesStayOnOneSideInTheWrittenOutput) {
  TempDir dir;
  const fs::path set = WriteDataset(dir.path(), formats::Format::kLabelMe, 40);
  SplitOptions options = Ratios({0.75, 0.25}, 2);
  options.group_by = "^(scene\\d+)_";
  SplitOutput output;
  output.out = dir / "split";
  Report report;
  auto plan = Split(set, formats::ReadOptions{}, options, output, report);
  ASSERT_TRUE(plan) << plan.error().ToString();
  EXPECT_EQ(plan->samples, (std::vector<int64_t>{30, 10}));
  std::map<std::string, std::set<std::string>> sides;
  for (const auto& [stem, split] : SplitsRead(output.out)) sides[stem.substr(0, stem.find('_'))].insert(split);
  EXPECT_EQ(sides.size(), 8u);
  for (const auto& [scene, splits] : sides) EXPECT_EQ(splits.size(), 1u) << scene;
}

TEST(Split, OtherFormatsInPlaceGetImageLists) {
  TempDir dir;
  const fs::path set = WriteDataset(dir.path(), formats::Format::kLabelMe, 10);
  Report report;
  ASSERT_TRUE(Split(set, formats::ReadOptions{}, Ratios({0.5, 0.5}, 0), SplitOutput{}, report));
  const std::string train = ReadText(set / "splits" / "train.txt");
  const std::string test = ReadText(set / "splits" / "test.txt");
  EXPECT_EQ(std::count(train.begin(), train.end(), '\n'), 5);
  EXPECT_EQ(std::count(test.begin(), test.end(), '\n'), 5);
  EXPECT_NE(train.find(".jpg\n"), std::string::npos);
}

}  // namespace
}  // namespace graspkit::annotate
