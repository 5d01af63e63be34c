// SPDX-License-Identifier: MIT
// Real VOC and roLabelImg files (../shared/data, samples/, graspkit's own writers): the
// fast scanner takes every one, builds tinyxml2's tree, and ParseVocXml reads the same
// sample whichever of the two reads the file.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "formats/format.h"
#include "formats/voc.h"
#include "formats/xml_scan.h"
#include "tests/formats/fixtures.h"
#include "tests/formats/xml_trees.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::TempDir;
using testing::TinyXmlElements;

std::vector<fs::path> XmlFilesUnder(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().extension() == ".xml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The same file with a DOCTYPE before the root on the root's line: the scanner gives up
// on it, so ParseVocXml reads it with tinyxml2, and every line stays where it was.
std::string ForcedThroughTinyXml(const std::string& xml) {
  std::string forced = xml;
  forced.insert(forced.find("<annotation"), "<!DOCTYPE annotation>");
  return forced;
}

void ExpectSameReading(const fs::path& file) {
  SCOPED_TRACE(file.string());
  const std::string xml = ReadText(file);
  const std::optional<XmlElements> scanned = ScanXml(xml);
  ASSERT_TRUE(scanned) << "the scanner gave up";
  const std::unique_ptr<TinyXmlElements> tiny = TinyXmlElements::Parse(xml);
  ASSERT_TRUE(tiny);
  EXPECT_EQ(*scanned, tiny->elements);

  const std::string forced = ForcedThroughTinyXml(xml);
  ASSERT_FALSE(ScanXml(forced));
  for (VocOffset offset : {VocOffset::kOneBased, VocOffset::kZeroBased}) {
    const Result<ParsedXml> fast = ParseVocXml(xml, file.string(), offset, /*lenient=*/true);
    const Result<ParsedXml> full = ParseVocXml(forced, file.string(), offset, /*lenient=*/true);
    ASSERT_EQ(fast.has_value(), full.has_value());
    if (!fast) {
      EXPECT_EQ(fast.error().ToString(), full.error().ToString());
      continue;
    }
    EXPECT_EQ(fast->sample, full->sample);
    EXPECT_EQ(fast->class_names, full->class_names);
    EXPECT_EQ(fast->object_numbers, full->object_numbers);
    EXPECT_EQ(fast->object_lines, full->object_lines);
    EXPECT_EQ(fast->filename, full->filename);
    EXPECT_EQ(fast->size_line, full->size_line);
    ASSERT_EQ(fast->skipped.size(), full->skipped.size());
    for (size_t k = 0; k < fast->skipped.size(); ++k)
      EXPECT_EQ(fast->skipped[k].ToString(), full->skipped[k].ToString());
  }
}

TEST(XmlScanInterop, ReadsOtherToolsFilesAsTinyXmlDoes) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  const std::vector<fs::path> files = XmlFilesUnder(data);
  ASSERT_GE(files.size(), 7u);  // roLabelImg's demos, labelme2voc's output
  for (const fs::path& file : files) ExpectSameReading(file);
}

TEST(XmlScanInterop, ReadsTheSamplesAsTinyXmlDoes) {
  const std::vector<fs::path> files = XmlFilesUnder(testing::SourceDir() / "samples");
  ASSERT_GE(files.size(), 20u);
  for (const fs::path& file : files) ExpectSameReading(file);
}

TEST(XmlScanInterop, ReadsGraspkitsOwnFilesAsTinyXmlDoes) {
  TempDir tmp;
  const Dataset dataset = testing::MakeEveryKindDataset(tmp / "src");
  for (Format format : {Format::kVoc, Format::kRoLabelImg}) {
    WriteOptions options;
    options.format = format;
    options.images = ImageMode::kNone;
    Report report;
    const fs::path out = tmp / FormatName(format);
    ASSERT_TRUE(Write(dataset, out, options, report));
    const std::vector<fs::path> files = XmlFilesUnder(out);
    ASSERT_EQ(files.size(), dataset.samples.size());
    for (const fs::path& file : files) ExpectSameReading(file);
  }
}

}  // namespace
}  // namespace graspkit::formats
