// SPDX-License-Identifier: MIT
// DOTA_devkit's example label files (../shared/data/dota: 7 files with imagesource/gsd
// headers, CRLF line ends, one image).
#include <gtest/gtest.h>

#include "formats/format.h"
#include "formats/text_lines.h"
#include "formats/text_numbers.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

// The lines of a label file as token lists, numbers normalised (so 2753 == 2753.0).
std::vector<std::vector<std::string>> Tokens(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::vector<std::string_view> tokens;
  (void)ForEachLine(text, [&](std::string_view line, int) -> Status {
    SplitTokens(line, tokens);
    std::vector<std::string> normalised;
    for (std::string_view t : tokens) {
      const std::optional<double> number = ParseDouble(t);
      normalised.push_back(number ? FormatNumber(*number) : std::string(t));
    }
    lines.push_back(normalised);
    return {};
  });
  return lines;
}

TEST(DotaInterop, DevkitLabelFilesWriteBackUnchangedApartFromNumberFormatting) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  Report report;
  ReadOptions read;
  read.format = Format::kDota;
  Result<Dataset> dataset = Read(data / "dota", read, report);
  ASSERT_TRUE(dataset) << dataset.error().ToString();
  EXPECT_EQ(dataset->samples.size(), 7u);
  EXPECT_EQ(dataset->ObjectCount(), 984u);
  for (const Sample& sample : dataset->samples)
    if (sample.Stem() == "P1888") {
      EXPECT_EQ(sample.width, 712) << "size from images/P1888.png";
    }

  testing::TempDir dir;
  WriteOptions write;
  write.format = Format::kDota;
  write.images = ImageMode::kNone;
  ASSERT_TRUE(Write(*dataset, dir / "out", write, report)) << report.ToText();
  for (const char* id : {"P0706", "P0770", "P1088", "P1234", "P1888", "P2598", "P2709"}) {
    const std::string name = std::string(id) + ".txt";
    EXPECT_EQ(Tokens(testing::ReadText(dir / "out" / "labelTxt" / name)),
              Tokens(testing::ReadText(data / "dota" / "labelTxt" / name)))
        << name;
  }
}

}  // namespace
}  // namespace graspkit::formats
