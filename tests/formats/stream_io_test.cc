// SPDX-License-Identifier: MIT
// Writing sample by sample (formats/stream_writer.h) gives Write()'s output, byte for
// byte, whatever order and threads the samples come in; reading sample by sample
// (formats/sample_source.h) gives Read()'s samples.
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include "core/files.h"
#include "formats/format.h"
#include "formats/io.h"
#include "formats/sample_source.h"
#include "formats/stream_writer.h"
#include "tests/formats/fixtures.h"
#include "tests/formats/generated_datasets.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

using testing::TempDir;

// Every file below `root` (and the file itself when it is one) by relative path.
std::map<std::string, std::string> FilesOf(const fs::path& root) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  if (fs::is_regular_file(root, ec)) {
    files[root.filename().string()] = *ReadFile(root);
    return files;
  }
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files[entry.path().lexically_relative(root).generic_string()] = *ReadFile(entry.path());
  return files;
}

std::vector<std::string> ImagePaths(const Dataset& dataset) {
  std::vector<std::string> paths;
  for (const Sample& s : dataset.samples) paths.push_back(s.image_path);
  return paths;
}

class StreamWriterTest : public ::testing::TestWithParam<Format> {};

TEST_P(StreamWriterTest, SamplesAddedInAnyOrderGiveWhatWriteGives) {
  TempDir tmp;
  const Dataset dataset = testing::MakeEveryKindDataset(tmp.path());
  WriteOptions options;
  options.format = GetParam();
  Report whole_report;
  const fs::path whole = tmp / "whole", streamed = tmp / "streamed";
  ASSERT_TRUE(Write(dataset, whole, options, whole_report));

  Dataset header = dataset;
  header.samples.clear();
  Result<std::unique_ptr<StreamWriter>> writer =
      StreamWriter::Open(header, ImagePaths(dataset), streamed, options, ToJson(options));
  ASSERT_TRUE(writer) << writer.error().ToString();
  const size_t n = dataset.samples.size();
  std::vector<Status> added(n);
  tbb::parallel_for(size_t{0}, n, [&](size_t k) { added[n - 1 - k] = (*writer)->Add(n - 1 - k, dataset.samples[n - 1 - k]); });
  for (const Status& status : added) ASSERT_TRUE(status) << status.error().ToString();
  EXPECT_FALSE(fs::exists(streamed)) << "nothing appears before Finish";
  Report streamed_report;
  const Status finished = (*writer)->Finish(streamed_report);
  ASSERT_TRUE(finished) << finished.error().ToString();

  // webdataset: three samples in one shard, and dataset.json.
  ASSERT_GE(FilesOf(whole).size(), GetParam() == Format::kWebDataset ? 2u : 3u);
  EXPECT_EQ(FilesOf(streamed), FilesOf(whole));
  EXPECT_EQ(*ReadFile(ConfigPathFor(streamed)), *ReadFile(ConfigPathFor(whole)));
  EXPECT_EQ(streamed_report.counts(), whole_report.counts());
  EXPECT_EQ(streamed_report.figures()["samples_written"], whole_report.figures()["samples_written"]);
  EXPECT_EQ(streamed_report.figures()["objects_written"], whole_report.figures()["objects_written"]);
  const bool per_image_files = FindFormat(GetParam())->open_sink != nullptr;
  EXPECT_EQ((*writer)->streams(), per_image_files);
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, StreamWriterTest, ::testing::ValuesIn(AllFormats()),
                         [](const auto& info) {
                           std::string name = FormatName(info.param);
                           std::erase(name, '-');
                           return name;
                         });

TEST(StreamWriter, StreamsTheFormatsWithOneLabelFilePerImage) {
  for (Format f : {Format::kVoc, Format::kRoLabelImg, Format::kLabelMe, Format::kDota, Format::kYolo,
                   Format::kYoloSeg, Format::kYoloObb})
    EXPECT_NE(FindFormat(f)->open_sink, nullptr) << FormatName(f);
}

TEST(StreamWriter, LeavesNothingWhenNotFinished) {
  TempDir tmp;
  const Dataset dataset = testing::MakeEveryKindDataset(tmp.path());
  WriteOptions options;
  options.format = Format::kLabelMe;
  {
    Dataset header = dataset;
    header.samples.clear();
    Result<std::unique_ptr<StreamWriter>> writer =
        StreamWriter::Open(header, ImagePaths(dataset), tmp / "out", options, ToJson(options));
    ASSERT_TRUE(writer);
    ASSERT_TRUE((*writer)->Add(0, dataset.samples[0]));
  }
  EXPECT_FALSE(fs::exists(tmp / "out"));
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(tmp.path())) left.push_back(entry.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"images"}) << "the staging folder is removed";
}

TEST(StreamWriter, FailsOnAnExistingOutputAndOnTwoImagesOfOneName) {
  TempDir tmp;
  const Dataset dataset = testing::MakeEveryKindDataset(tmp.path());
  WriteOptions options;
  options.format = Format::kDota;
  fs::create_directories(tmp / "out");
  Result<std::unique_ptr<StreamWriter>> exists = StreamWriter::Open(dataset, ImagePaths(dataset), tmp / "out", options, {});
  ASSERT_FALSE(exists);
  EXPECT_NE(exists.error().ToString().find("the output exists"), std::string::npos);
  Result<std::unique_ptr<StreamWriter>> clash =
      StreamWriter::Open(dataset, {"images/a.png", "other/a.jpg"}, tmp / "out2", options, {});
  ASSERT_FALSE(clash);
  EXPECT_NE(clash.error().ToString().find("would both be written as 'a'"), std::string::npos);
  EXPECT_FALSE(fs::exists(tmp / "out2"));
}

Dataset TakeAll(SampleSource& source) {
  Dataset taken = source.header();
  taken.samples.resize(source.size());
  std::vector<Status> results(source.size());
  tbb::parallel_for(size_t{0}, source.size(), [&](size_t i) {
    Result<Sample> sample = source.Take(i);
    if (sample) taken.samples[i] = std::move(*sample);
    else results[i] = tl::unexpected(sample.error());
  });
  for (const Status& s : results) EXPECT_TRUE(s) << s.error().ToString();
  return taken;
}

// A folder of the generated dataset (every geometry kind) in `format`, optionally with a
// bad label file beside the good ones; returns the folder and where a bad file goes.
fs::path WriteFolder(const TempDir& tmp, Format format, bool with_bad_file) {
  Dataset dataset = testing::FormatsTestDataset();
  testing::WriteTestImages(dataset, tmp / "images");
  WriteOptions options;
  options.format = format;
  Report report;
  const fs::path out = tmp / FormatName(format);
  EXPECT_TRUE(Write(dataset, out, options, report));
  if (with_bad_file && format == Format::kLabelMe) std::ofstream(out / "broken.json") << "{\"shapes\": [ {\"label\": 3";
  if (with_bad_file && (format == Format::kVoc || format == Format::kRoLabelImg))
    std::ofstream(out / "Annotations" / "broken.xml") << "<annotation><filename>x.png</filename><object><name>cup";
  if (with_bad_file && format == Format::kDota) {
    fs::path labels = out / "labelTxt";
    if (!fs::exists(labels)) labels = out / "train" / "labelTxt";
    std::ofstream(labels / "broken.txt") << "1 2 3 4 5 6 7 8 cup 0\n1 2 nan\n";
  }
  if (with_bad_file && (format == Format::kYolo || format == Format::kYoloSeg || format == Format::kYoloObb)) {
    // An image whose label file has a bad line.
    fs::copy_file(tmp / "images" / dataset.samples[0].image_path, out / "images" / "train" / "broken.png");
    std::ofstream(out / "labels" / "train" / "broken.txt") << "0 0.5 nan 0.1\n";
  }
  return out;
}

class StreamingSource : public ::testing::TestWithParam<Format> {};

TEST_P(StreamingSource, SamplesTakenInAnyOrderAreReadsSamples) {
  TempDir tmp;
  const fs::path folder = WriteFolder(tmp, GetParam(), false);
  Report read_report, source_report;
  const Result<Dataset> read = Read(folder, {}, read_report);
  ASSERT_TRUE(read) << read.error().ToString();
  ASSERT_GE(read->samples.size(), 3u);
  Result<std::unique_ptr<SampleSource>> source = SampleSource::Open(folder, {}, source_report);
  ASSERT_TRUE(source) << source.error().ToString();
  EXPECT_TRUE((*source)->streams());
  EXPECT_EQ((*source)->format(), GetParam());
  EXPECT_EQ((*source)->image_paths(), ImagePaths(*read));
  testing::ExpectIdenticalDatasets(TakeAll(**source), *read);
  EXPECT_EQ(source_report.counts(), read_report.counts());
}

TEST_P(StreamingSource, BadFileFailsAtOpeningOrIsSkippedOnceWhenLenient) {
  TempDir tmp;
  const fs::path folder = WriteFolder(tmp, GetParam(), true);
  Report report;
  ReadOptions strict_options;
  strict_options.format = GetParam();  // a bad line can hide which YOLO variant it is
  Result<std::unique_ptr<SampleSource>> strict = SampleSource::Open(folder, strict_options, report);
  ASSERT_FALSE(strict);
  EXPECT_NE(strict.error().ToString().find("broken."), std::string::npos) << strict.error().ToString();

  ReadOptions lenient = strict_options;
  lenient.lenient = true;
  Report read_report, source_report;
  const Result<Dataset> read = Read(folder, lenient, read_report);
  ASSERT_TRUE(read);
  Result<std::unique_ptr<SampleSource>> source = SampleSource::Open(folder, lenient, source_report);
  ASSERT_TRUE(source) << source.error().ToString();
  EXPECT_EQ((*source)->size(), read->samples.size());
  testing::ExpectIdenticalDatasets(TakeAll(**source), *read);
  EXPECT_EQ(source_report.counts(), read_report.counts());
  EXPECT_EQ(source_report.warnings(), read_report.warnings());
  EXPECT_FALSE(source_report.counts().empty()) << "the skip is counted";
}

INSTANTIATE_TEST_SUITE_P(PerFileFormats, StreamingSource, ::testing::Values(Format::kVoc, Format::kRoLabelImg, Format::kLabelMe, Format::kDota,
                                                                            Format::kYolo, Format::kYoloSeg,
                                                                            Format::kYoloObb),
                         [](const auto& info) {
                           std::string name = FormatName(info.param);
                           std::erase(name, '-');
                           return name;
                         });

TEST(SampleSource, OtherFormatsAreReadWholeAndHandedOut) {
  TempDir tmp;
  Dataset dataset = testing::FormatsTestDataset();
  testing::WriteTestImages(dataset, tmp / "images");
  WriteOptions options;
  options.format = Format::kCoco;
  Report report;
  ASSERT_TRUE(Write(dataset, tmp / "coco", options, report));
  const Result<Dataset> read = Read(tmp / "coco", {}, report);
  ASSERT_TRUE(read);
  Result<std::unique_ptr<SampleSource>> source = SampleSource::Open(tmp / "coco", {}, report);
  ASSERT_TRUE(source);
  EXPECT_FALSE((*source)->streams());
  testing::ExpectIdenticalDatasets(TakeAll(**source), *read);
}

}  // namespace
}  // namespace graspkit::formats
