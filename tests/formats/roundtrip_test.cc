// SPDX-License-Identifier: MIT
// Every format: write -> read gives back everything the format can hold (geometry to
// 1e-9, integers exact), on a dataset with every geometry kind, flag and attribute.
#include <gtest/gtest.h>

#include "formats/derive.h"
#include "formats/format.h"
#include "formats/registry.h"
#include "tests/formats/fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

using testing::ExpectSameDataset;
using testing::MakeEveryKindDataset;
using testing::TempDir;

struct Case {
  Format format;
  size_t objects_held;  // of the 9 in sample a (lines and points have no VOC form)
  ImageMode images = ImageMode::kCopy;
  VocOffset offset = VocOffset::kOneBased;
  bool embed = false;
  const char* name;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class RoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(RoundTrip, ReadingBackGivesWhatTheFormatHolds) {
  const Case& c = GetParam();
  TempDir tmp;
  const Dataset dataset = MakeEveryKindDataset(tmp.path());
  Report derived;
  const Dataset expected = PrepareForWrite(dataset, FindFormat(c.format)->capabilities(), c.format, derived);

  WriteOptions write;
  write.format = c.format;
  write.images = c.images;
  write.voc_offset = c.offset;
  write.embed_image_data = c.embed;
  Report written;
  const Status status = Write(dataset, tmp / "out", write, written);
  ASSERT_TRUE(status) << status.error().ToString();
  EXPECT_EQ(written.counts(), [&] {
    Report both = derived;
    for (const auto& [what, n] : written.counts())
      if (!derived.counts().count(what)) both.Count(what, n);
    return both.counts();
  }()) << "the writer counts what PrepareForWrite counted, plus its own";

  ReadOptions read;
  read.format = c.format;
  read.voc_offset = c.offset;
  Report report;
  const Result<Dataset> back = Read(tmp / "out", read, report);
  ASSERT_TRUE(back) << back.error().ToString();
  ASSERT_EQ(back->samples.size(), 3u);
  EXPECT_EQ(back->samples[0].objects.size(), c.objects_held);
  ExpectSameDataset(expected, *back);
  EXPECT_TRUE(report.warnings().empty());
}

INSTANTIATE_TEST_SUITE_P(
    Formats, RoundTrip,
    ::testing::Values(Case{Format::kVoc, 7, ImageMode::kCopy, VocOffset::kOneBased, false, "VocOneBased"},
                      Case{Format::kVoc, 7, ImageMode::kNone, VocOffset::kZeroBased, false, "VocZeroBasedNoImages"},
                      Case{Format::kRoLabelImg, 7, ImageMode::kLink, VocOffset::kOneBased, false, "RoLabelImgLinked"},
                      Case{Format::kLabelMe, 9, ImageMode::kCopy, VocOffset::kOneBased, false, "LabelMe"},
                      Case{Format::kLabelMe, 9, ImageMode::kNone, VocOffset::kOneBased, true, "LabelMeEmbedded"}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(RoundTrip, VocIntegersComeBackTheSame) {
  TempDir tmp;
  testing::WriteText(tmp / "in/Annotations/x.xml",
                     "<annotation><filename>x.jpg</filename><size><width>100</width><height>80</height>"
                     "<depth>3</depth></size><object><name>cup</name><bndbox><xmin>1</xmin><ymin>1</ymin>"
                     "<xmax>100</xmax><ymax>80</ymax></bndbox></object></annotation>");
  for (VocOffset offset : {VocOffset::kOneBased, VocOffset::kZeroBased}) {
    ReadOptions read;
    read.voc_offset = offset;
    Report report;
    Result<Dataset> d = Read(tmp / "in", read, report);
    ASSERT_TRUE(d) << d.error().ToString();
    const Box box = std::get<Box>(d->samples[0].objects[0].geometry);
    EXPECT_EQ(box, offset == VocOffset::kOneBased ? (Box{0, 0, 100, 80}) : (Box{1, 1, 100, 80}));
    WriteOptions write;
    write.format = Format::kVoc;
    write.images = ImageMode::kNone;
    write.voc_offset = offset;
    write.overwrite = Overwrite::kYes;
    ASSERT_TRUE(Write(*d, tmp / "out", write, report));
    const std::string xml = testing::ReadText(tmp / "out/Annotations/x.xml");
    EXPECT_NE(xml.find("<xmin>1</xmin>"), std::string::npos) << xml;
    EXPECT_NE(xml.find("<xmax>100</xmax>"), std::string::npos) << xml;
    EXPECT_NE(xml.find("<ymax>80</ymax>"), std::string::npos) << xml;
  }
}

}  // namespace
}  // namespace graspkit::formats

namespace graspkit::formats {
namespace {

// X -> Y -> X keeps everything Y can hold: the result equals the dataset brought down to
// Y and then to X, and the first write's report names what Y could not hold.
class CrossFormat : public ::testing::TestWithParam<std::pair<Format, Format>> {};

TEST_P(CrossFormat, KeepsWhatTheMiddleFormatHolds) {
  const auto [outer, middle] = GetParam();
  testing::TempDir tmp;
  Dataset dataset = testing::MakeEveryKindDataset(tmp.path());
  WriteOptions to_outer;
  to_outer.format = outer;
  Report report;
  ASSERT_TRUE(Write(dataset, tmp / "x", to_outer, report));
  ReadOptions read;
  read.format = outer;
  Result<Dataset> x = Read(tmp / "x", read, report);
  ASSERT_TRUE(x) << x.error().ToString();

  WriteOptions to_middle;
  to_middle.format = middle;
  Report lost;
  ASSERT_TRUE(Write(*x, tmp / "y", to_middle, lost));
  read.format = middle;
  Result<Dataset> y = Read(tmp / "y", read, report);
  ASSERT_TRUE(y) << y.error().ToString();
  WriteOptions back = to_outer;
  ASSERT_TRUE(Write(*y, tmp / "x2", back, report));
  read.format = outer;
  Result<Dataset> x2 = Read(tmp / "x2", read, report);
  ASSERT_TRUE(x2) << x2.error().ToString();

  Report ignored;
  const Dataset expected = PrepareForWrite(
      PrepareForWrite(*x, FindFormat(middle)->capabilities(), middle, ignored), FindFormat(outer)->capabilities(),
      outer, ignored);
  testing::ExpectSameDataset(expected, *x2);
  if (!FitsAlready(*x, FindFormat(middle)->capabilities(), middle)) {
    EXPECT_FALSE(lost.counts().empty()) << "what the middle format could not hold is named";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Pairs, CrossFormat,
    ::testing::Values(std::pair{Format::kLabelMe, Format::kVoc}, std::pair{Format::kLabelMe, Format::kRoLabelImg},
                      std::pair{Format::kVoc, Format::kLabelMe}, std::pair{Format::kRoLabelImg, Format::kLabelMe},
                      std::pair{Format::kRoLabelImg, Format::kVoc}, std::pair{Format::kVoc, Format::kRoLabelImg}),
    [](const ::testing::TestParamInfo<std::pair<Format, Format>>& info) {
      std::string name = std::string(FormatName(info.param.first)) + "Via" + FormatName(info.param.second);
      return name;
    });

}  // namespace
}  // namespace graspkit::formats
