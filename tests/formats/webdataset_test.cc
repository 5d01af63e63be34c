// SPDX-License-Identifier: MIT
// webdataset shards (formats/webdataset.h) and the tar files under them (formats/tar.h):
// write -> read gives the dataset back exactly, keys follow the documented rule, shards
// split by size and count, the sample source gives Read's samples, bad tars and bad
// JSON fail naming the tar and the member.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include "core/files.h"
#include "formats/format.h"
#include "formats/io.h"
#include "formats/sample_source.h"
#include "formats/stream_writer.h"
#include "formats/tar.h"
#include "formats/webdataset.h"
#include "tests/formats/generated_datasets.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

using testing::TempDir;

std::vector<std::string> MemberNames(const fs::path& tar) {
  Result<std::vector<tar::Member>> members = tar::ListMembers(tar);
  EXPECT_TRUE(members) << members.error().ToString();
  std::vector<std::string> names;
  if (members)
    for (const tar::Member& m : *members) names.push_back(m.name);
  return names;
}

std::vector<std::string> Shards(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".tar") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

Status WriteShards(const Dataset& dataset, const fs::path& out, uint64_t tar_bytes = 1'000'000'000,
                   uint64_t tar_samples = 0, ImageMode images = ImageMode::kCopy) {
  WriteOptions options;
  options.format = Format::kWebDataset;
  options.tar_bytes = tar_bytes;
  options.tar_samples = tar_samples;
  options.images = images;
  Report report;
  return Write(dataset, out, options, report);
}

// What reading gives back for `dataset` written with its images: the same, rooted at the
// shards, each image's bytes embedded.
Dataset AsRead(Dataset dataset, const fs::path& out) {
  for (Sample& s : dataset.samples)
    if (!s.image_path.empty()) s.embedded_image = *ReadFile(dataset.root / s.image_path);
  dataset.root = out;
  return dataset;
}

TEST(WebDataset, WriteThenReadGivesTheDatasetBackExactly) {
  TempDir tmp;
  Dataset dataset = testing::FormatsTestDataset();
  testing::WriteTestImages(dataset, tmp / "images");
  dataset.attributes["info"] = {{"year", 2026}, {"note", "ünïcödé"}};
  dataset.categories[0].attributes["colour"] = "green";
  dataset.categories.push_back({40, "unused", "", {}});
  dataset.samples[1].attributes["labelme:version"] = "5.5.0";  // other formats' hints are kept too
  ASSERT_TRUE(WriteShards(dataset, tmp / "wds"));
  EXPECT_EQ(Shards(tmp / "wds"), std::vector<std::string>{"shard-000000.tar"});
  EXPECT_EQ(MemberNames(tmp / "wds/shard-000000.tar"),
            (std::vector<std::string>{"a.jpg", "a.json", "a.cls", "b.png", "b.json", "b.cls", "c.jpg", "c.json"}))
      << "image, json, cls in dataset order; no .cls without objects";

  ReadOptions read;
  Report report;
  const Result<Dataset> back = Read(tmp / "wds", read, report);
  ASSERT_TRUE(back) << back.error().ToString();
  EXPECT_EQ(*Detect(tmp / "wds"), Format::kWebDataset);
  testing::ExpectIdenticalDatasets(*back, AsRead(dataset, tmp / "wds"));
  EXPECT_TRUE(report.counts().empty()) << report.ToText();
}

TEST(WebDataset, AnEmptyDatasetIsADescriptionWithoutShards) {
  TempDir tmp;
  Dataset dataset;
  dataset.categories = {{1, "cup", "", {}}};
  ASSERT_TRUE(WriteShards(dataset, tmp / "wds"));
  EXPECT_TRUE(Shards(tmp / "wds").empty());
  Report report;
  const Result<Dataset> back = Read(tmp / "wds", {}, report);
  ASSERT_TRUE(back) << back.error().ToString();
  EXPECT_TRUE(back->samples.empty());
  EXPECT_EQ(back->categories, dataset.categories);
}

TEST(WebDataset, TheClassMemberIsTheFirstObjectsIndexInTheCategoryList) {
  TempDir tmp;
  Dataset dataset = testing::FormatsTestDataset();
  testing::WriteTestImages(dataset, tmp / "images");
  ASSERT_TRUE(WriteShards(dataset, tmp / "wds"));
  const std::vector<tar::Member> members = *tar::ListMembers(tmp / "wds/shard-000000.tar");
  // Categories 3, 7, 12: the index in that list of each sample's first object's category.
  auto index_of = [&](const Sample& s) {
    for (size_t i = 0; i < dataset.categories.size(); ++i)
      if (dataset.categories[i].id == s.objects.front().category_id) return std::to_string(i);
    return std::string("none");
  };
  EXPECT_EQ(*tar::ReadMember(tmp / "wds/shard-000000.tar", members[2]), index_of(dataset.samples[0]));
  EXPECT_EQ(members[5].name, "b.cls");
  EXPECT_EQ(*tar::ReadMember(tmp / "wds/shard-000000.tar", members[5]), index_of(dataset.samples[1]));
  const nlohmann::json description = nlohmann::json::parse(*ReadFile(tmp / "wds/dataset.json"));
  EXPECT_EQ(description["schema"], "graspkit-webdataset/1");
  EXPECT_EQ(description["categories"][2]["name"], "mug");
  EXPECT_EQ(description["samples"], 3);
  EXPECT_EQ(description["shards"][0]["name"], "shard-000000.tar");
}

TEST(WebDataset, KeysHaveNoDotsAndAreUniqueInDatasetOrder) {
  const std::vector<std::string> keys =
      *WebDatasetKeys({"a/x.jpg", "b/x.png", "x_2.jpg", "a.b.c.jpg", "X.jpg", "", "C:\\data\\y.z.png"}, false, "out");
  EXPECT_EQ(keys, (std::vector<std::string>{"x", "x_3", "x_2", "a_b_c", "X_4", "000006", "y_z"}));
  EXPECT_EQ(*WebDatasetKeys({"a.jpg", "b.jpg"}, /*six_digit=*/true, "out"), (std::vector<std::string>{"000001", "000002"}));
}

TEST(WebDataset, TwoImagesOfOneStemLongAndUnicodeNamesComeBack) {
  TempDir tmp;
  Dataset dataset;
  dataset.root = tmp / "src";
  dataset.categories = {{1, "cup", "", {}}};
  const std::string long_stem(150, 'l');
  for (const std::string& path : std::vector<std::string>{"left/img.png", "right/img.png", "ünï/名前.v2.png", long_stem + ".png"}) {
    Sample s;
    s.image_path = path;
    s.width = 4;
    s.height = 3;
    Object o;
    o.category_id = 1;
    o.geometry = Box{0.5, 0.5, 2, 2};
    s.objects.push_back(o);
    dataset.samples.push_back(s);
    testing::WriteText(dataset.root / path, "image bytes of " + path);
  }
  ASSERT_TRUE(WriteShards(dataset, tmp / "wds"));
  const std::vector<std::string> names = MemberNames(tmp / "wds/shard-000000.tar");
  ASSERT_EQ(names.size(), 12u);
  EXPECT_EQ(names[0], "img.png");
  EXPECT_EQ(names[3], "img_2.png");
  EXPECT_EQ(names[6], "名前_v2.png");
  EXPECT_EQ(names[10], long_stem + ".json");
  Report report;
  const Result<Dataset> back = Read(tmp / "wds", {}, report);
  ASSERT_TRUE(back) << back.error().ToString();
  testing::ExpectIdenticalDatasets(*back, AsRead(dataset, tmp / "wds"));
}

TEST(WebDataset, ShardsSplitBySizeAndBySampleCount) {
  TempDir tmp;
  Dataset dataset;
  dataset.root = tmp / "src";
  for (int i = 0; i < 10; ++i) {
    Sample s;
    s.image_path = "img" + std::to_string(i) + ".jpg";
    dataset.samples.push_back(s);
    testing::WriteText(dataset.root / s.image_path, std::string(3000, static_cast<char>('a' + i)));
  }
  // A sample: image 512 + 3072, json 512 + 512: 4608 bytes; three fit in 16 KB with the end blocks.
  ASSERT_TRUE(WriteShards(dataset, tmp / "by_size", 16'000));
  EXPECT_EQ(Shards(tmp / "by_size"), (std::vector<std::string>{"shard-000000.tar", "shard-000001.tar",
                                                                "shard-000002.tar", "shard-000003.tar"}));
  for (const std::string& shard : Shards(tmp / "by_size")) EXPECT_LE(fs::file_size(tmp / "by_size" / shard), 16'000u);
  EXPECT_EQ(MemberNames(tmp / "by_size/shard-000001.tar").front(), "img3.jpg");
  ASSERT_TRUE(WriteShards(dataset, tmp / "by_count", 0, 4));
  EXPECT_EQ(Shards(tmp / "by_count").size(), 3u);
  EXPECT_EQ(MemberNames(tmp / "by_count/shard-000002.tar"),
            (std::vector<std::string>{"img8.jpg", "img8.json", "img9.jpg", "img9.json"}));
  ASSERT_TRUE(WriteShards(dataset, tmp / "tiny", 100)) << "a sample larger than the limit gets a shard of its own";
  EXPECT_EQ(Shards(tmp / "tiny").size(), 10u);
  Report report;
  const Result<Dataset> back = Read(tmp / "by_size", {}, report);
  ASSERT_TRUE(back);
  testing::ExpectIdenticalDatasets(*back, AsRead(dataset, tmp / "by_size"));
}

TEST(WebDataset, WithoutImagesTheShardsHoldLabelsOnly) {
  TempDir tmp;
  Dataset dataset = testing::FormatsTestDataset();
  testing::WriteTestImages(dataset, tmp / "images");
  ASSERT_TRUE(WriteShards(dataset, tmp / "wds", 1'000'000'000, 0, ImageMode::kNone));
  EXPECT_EQ(MemberNames(tmp / "wds/shard-000000.tar"),
            (std::vector<std::string>{"a.json", "a.cls", "b.json", "b.cls", "c.json"}));
  Report report;
  const Result<Dataset> back = Read(tmp / "wds", {}, report);
  ASSERT_TRUE(back);
  Dataset expected = dataset;
  expected.root = tmp / "wds";
  testing::ExpectIdenticalDatasets(*back, expected);
}

TEST(WebDataset, StreamedSamplesGoInIndexOrderAndMovedImagesAreRemoved) {
  TempDir tmp;
  Dataset dataset = testing::FormatsTestDataset();
  testing::WriteTestImages(dataset, tmp / "scratch");
  WriteOptions options;
  options.format = Format::kWebDataset;
  options.images = ImageMode::kMove;
  options.tar_samples = 2;
  Dataset header = dataset;
  header.samples.clear();
  std::vector<std::string> paths;
  for (const Sample& s : dataset.samples) paths.push_back(s.image_path);
  paths.push_back("never_added.png");
  Result<std::unique_ptr<StreamWriter>> writer = StreamWriter::Open(header, paths, tmp / "wds", options, {});
  ASSERT_TRUE(writer) << writer.error().ToString();
  for (size_t i : {2, 0, 1}) ASSERT_TRUE((*writer)->Add(i, dataset.samples[i]));
  Report report;
  ASSERT_TRUE((*writer)->Finish(report));
  EXPECT_EQ(MemberNames(tmp / "wds/shard-000000.tar"),
            (std::vector<std::string>{"a.jpg", "a.json", "a.cls", "b.png", "b.json", "b.cls"}));
  EXPECT_EQ(MemberNames(tmp / "wds/shard-000001.tar"), (std::vector<std::string>{"c.jpg", "c.json"}));
  for (const Sample& s : dataset.samples) EXPECT_FALSE(fs::exists(tmp / "scratch" / s.image_path));
  EXPECT_EQ(report.CountOf("images written"), 3);
}

TEST(WebDataset, TheSampleSourceGivesReadsSamples) {
  TempDir tmp;
  Dataset dataset = testing::FormatsTestDataset();
  testing::WriteTestImages(dataset, tmp / "images");
  ASSERT_TRUE(WriteShards(dataset, tmp / "wds", 0, 1));
  Report read_report, source_report;
  const Result<Dataset> read = Read(tmp / "wds", {}, read_report);
  ASSERT_TRUE(read);
  Result<std::unique_ptr<SampleSource>> source = SampleSource::Open(tmp / "wds", {}, source_report);
  ASSERT_TRUE(source) << source.error().ToString();
  EXPECT_TRUE((*source)->streams());
  EXPECT_EQ((*source)->header().categories, read->categories);
  Dataset taken = (*source)->header();
  taken.samples.resize((*source)->size());
  tbb::parallel_for(size_t{0}, (*source)->size(), [&](size_t i) { taken.samples[i] = *(*source)->Take(i); });
  testing::ExpectIdenticalDatasets(taken, *read);
}

TEST(WebDataset, OneTarWithoutDatasetJsonGetsItsCategoriesFromTheSamples) {
  TempDir tmp;
  Dataset dataset = testing::FormatsTestDataset();
  testing::WriteTestImages(dataset, tmp / "images");
  ASSERT_TRUE(WriteShards(dataset, tmp / "wds"));
  Report report;
  const Result<Dataset> back = Read(tmp / "wds/shard-000000.tar", {}, report);
  ASSERT_TRUE(back) << back.error().ToString();
  EXPECT_EQ(*Detect(tmp / "wds/shard-000000.tar"), Format::kWebDataset);
  ASSERT_EQ(back->samples.size(), 3u);
  std::vector<std::pair<int, std::string>> categories;
  for (const Category& c : back->categories) categories.emplace_back(c.id, c.name);
  EXPECT_EQ(categories, (std::vector<std::pair<int, std::string>>{{3, "bottle"}, {7, "cup"}, {12, "mug"}}));
}

// ---------------------------------------------------------------------------------------
// Bad input.

// A shard written by hand: `members` as (name, bytes).
std::string Archive(const std::vector<std::pair<std::string, std::string>>& members, const fs::path& file) {
  {
    fs::create_directories(file.parent_path());
    Result<tar::Writer> created = tar::Writer::Create(file);
    if (!created) {
      ADD_FAILURE() << created.error().ToString();
      return "";
    }
    tar::Writer& w = *created;
    for (const auto& [name, bytes] : members) EXPECT_TRUE(w.Add(name, bytes));
    EXPECT_TRUE(w.Close());
  }
  return *ReadFile(file);
}

std::string GoodJson(const std::string& key, const std::string& image) {
  return nlohmann::json{{"schema", "graspkit-sample/1"}, {"key", key}, {"image_path", image}, {"image", image},
                        {"objects", nlohmann::json::array()}}
      .dump();
}

std::string ReadError(const fs::path& path, bool lenient = false) {
  ReadOptions options;
  options.format = Format::kWebDataset;
  options.lenient = lenient;
  Report report;
  const Result<Dataset> read = Read(path, options, report);
  return read ? std::string() : read.error().ToString();
}

TEST(WebDatasetBadInput, ATruncatedTarNamesTheTarAndTheMember) {
  TempDir tmp;
  const std::string bytes = Archive({{"a.jpg", std::string(2000, 'x')}, {"a.json", GoodJson("a", "a.jpg")}}, tmp / "t.tar");
  testing::WriteText(tmp / "cut/shard-000000.tar", bytes.substr(0, 1500));
  const std::string error = ReadError(tmp / "cut");
  EXPECT_NE(error.find("shard-000000.tar:byte 0: the archive is truncated: member 'a.jpg' needs 2000 bytes"),
            std::string::npos)
      << error;
  testing::WriteText(tmp / "no_end/shard-000000.tar", bytes.substr(0, bytes.size() - 1024));
  EXPECT_NE(ReadError(tmp / "no_end").find("without its end-of-archive blocks"), std::string::npos)
      << ReadError(tmp / "no_end");
}

TEST(WebDatasetBadInput, AGarbageSizeFieldOrChecksumIsRefused) {
  TempDir tmp;
  std::string bytes = Archive({{"a.json", GoodJson("a", "")}}, tmp / "t.tar");
  std::string garbage = bytes;
  garbage.replace(124, 11, "12z45678901");
  // The checksum is made right again, so that the size field is what is wrong.
  garbage.replace(148, 8, "        ");
  unsigned sum = 0;
  for (size_t i = 0; i < 512; ++i) sum += static_cast<unsigned char>(garbage[i]);
  char chk[8];
  std::snprintf(chk, sizeof chk, "%06o", sum);
  garbage.replace(148, 7, std::string(chk, 6) + '\0');
  testing::WriteText(tmp / "size.tar", garbage);
  EXPECT_NE(ReadError(tmp / "size.tar").find("size.tar:byte 0: member 'a.json': the size field '12z45678901' is not an "
                                             "octal number"),
            std::string::npos)
      << ReadError(tmp / "size.tar");
  std::string bad_sum = bytes;
  bad_sum[10] = 'q';
  testing::WriteText(tmp / "sum.tar", bad_sum);
  EXPECT_NE(ReadError(tmp / "sum.tar").find("not a tar header (checksum"), std::string::npos) << ReadError(tmp / "sum.tar");
}

TEST(WebDatasetBadInput, AnImageWithoutItsJsonFailsOrIsSkippedWhenLenient) {
  TempDir tmp;
  Archive({{"a.jpg", "A"}, {"a.json", GoodJson("a", "a.jpg")}, {"b.jpg", "B"}}, tmp / "in/s.tar");
  EXPECT_NE(ReadError(tmp / "in").find("s.tar:member b.jpg: sample 'b' has no b.json (its members: b.jpg)"),
            std::string::npos)
      << ReadError(tmp / "in");
  ReadOptions lenient;
  lenient.lenient = true;
  Report report;
  const Result<Dataset> read = Read(tmp / "in", lenient, report);
  ASSERT_TRUE(read);
  EXPECT_EQ(read->samples.size(), 1u);
  EXPECT_EQ(read->samples[0].embedded_image, "A");
  EXPECT_EQ(report.CountOf("webdataset samples without their .json skipped"), 1);
}

TEST(WebDatasetBadInput, BadJsonNamesTheTarTheMemberAndThePlace) {
  TempDir tmp;
  Archive({{"a.json", "{\"schema\": \"graspkit-sample/1\", "}}, tmp / "syntax/s.tar");
  EXPECT_NE(ReadError(tmp / "syntax").find("s.tar:member a.json"), std::string::npos) << ReadError(tmp / "syntax");
  nlohmann::json doc = nlohmann::json::parse(GoodJson("a", ""));
  doc["objects"] = {{{"category_id", 1}, {"category", "cup"}, {"geometry", {{"type", "box"}, {"x0", 1}, {"y0", "2"}}}}};
  Archive({{"a.json", doc.dump()}}, tmp / "typed/s.tar");
  EXPECT_NE(ReadError(tmp / "typed").find("s.tar:member a.json, $.objects[0].geometry.y0: expected a number"),
            std::string::npos)
      << ReadError(tmp / "typed");
  Archive({{"a.json", GoodJson("other", "")}}, tmp / "key/s.tar");
  EXPECT_NE(ReadError(tmp / "key").find("the key 'other' is not the member's ('a')"), std::string::npos)
      << ReadError(tmp / "key");
  Archive({{"a.json", GoodJson("a", "a.png")}}, tmp / "image/s.tar");
  EXPECT_NE(ReadError(tmp / "image").find("names its image 'a.png', which is not among the sample's members"),
            std::string::npos)
      << ReadError(tmp / "image");
}

// ---------------------------------------------------------------------------------------
// Tar.

TEST(Tar, LongAndUnicodeNamesGetAPaxHeaderOthersAreUstar) {
  TempDir tmp;
  const std::string long_name = std::string(120, 'n') + ".json";
  const std::string bytes = Archive({{"short.json", "{}"}, {long_name, "x"}, {"ü.txt", "y"}}, tmp / "t.tar");
  EXPECT_EQ(bytes.size(), 512u * 2 + 512u * 4 + 512u * 4 + 1024u);
  EXPECT_EQ(bytes.substr(257, 8), std::string("ustar\0" "00", 8));
  EXPECT_EQ(bytes[1024 + 156], 'x') << "a pax header before the long name";
  const std::vector<tar::Member> members = *tar::ListMembers(bytes, "t.tar");
  ASSERT_EQ(members.size(), 3u);
  EXPECT_EQ(members[1].name, long_name);
  EXPECT_EQ(members[2].name, "ü.txt");
  EXPECT_EQ(tar::MemberBytes(long_name, 1), 2048u);
  EXPECT_EQ(*tar::ReadMember(tmp / "t.tar", members[1]), "x");
}

TEST(Tar, ReadsWhatPythonsTarfileWritesInPaxAndGnuFormats) {
  // Fuzz seeds made by tests/fuzz/webdataset's Python lines: a 111-character non-ASCII key
  // (pax path records / GNU 'L' long names), a PNG, its JSON and .cls.
  TempDir tmp;
  for (const char* seed : {"seed-python-pax", "seed-python-gnu"}) {
    SCOPED_TRACE(seed);
    const std::string bytes = *ReadFile(testing::SourceDir() / "tests/fuzz/webdataset" / seed);
    testing::WriteText(tmp / "shard.tar", bytes.substr(1));  // the fuzz choice byte first
    Report report;
    const Result<Dataset> read = Read(tmp / "shard.tar", {}, report);
    ASSERT_TRUE(read) << read.error().ToString();
    ASSERT_EQ(read->samples.size(), 1u);
    const Sample& s = read->samples[0];
    EXPECT_EQ(s.image_path, "x/ü" + std::string(110, 'l') + ".png");
    EXPECT_EQ(s.embedded_image.substr(1, 3), "PNG");
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].geometry, Geometry(Mask{1, 1, {0, 1}}));
    EXPECT_EQ(read->CategoryName(s.objects[0].category_id), "cup");
  }
}

TEST(Tar, TheSameMembersGiveTheSameBytes) {
  TempDir tmp;
  EXPECT_EQ(Archive({{"a.json", "{}"}}, tmp / "1.tar"), Archive({{"a.json", "{}"}}, tmp / "2.tar"));
}

TEST(WebDataset, ByteSizesTakeDecimalAndBinaryUnits) {
  EXPECT_EQ(*ParseByteSize("512MB"), 512'000'000u);
  EXPECT_EQ(*ParseByteSize("2GiB"), 2ull << 30);
  EXPECT_EQ(*ParseByteSize("1.5k"), 1500u);
  EXPECT_EQ(*ParseByteSize("4096"), 4096u);
  EXPECT_FALSE(ParseByteSize("lots"));
  EXPECT_FALSE(ParseByteSize("0"));
  EXPECT_FALSE(ParseByteSize("3XB"));
}

}  // namespace
}  // namespace graspkit::formats
