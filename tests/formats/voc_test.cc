// SPDX-License-Identifier: MIT
// Pascal VOC: every element kept, encodings accepted, ImageSets, renaming.
#include <gtest/gtest.h>

#include "formats/format.h"
#include "formats/voc.h"
#include "tests/formats/fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

const char* const kAnnotation =
    "<annotation>\n"
    "  <folder>VOC2007</folder>\n"
    "  <filename>000005.jpg</filename>\n"
    "  <source><database>The VOC2007 Database</database><flickrid>325991873</flickrid></source>\n"
    "  <owner><flickrid>archintent louisville</flickrid></owner>\n"
    "  <size><width>500</width><height>375</height><depth>3</depth></size>\n"
    "  <segmented>0</segmented>\n"
    "  <object>\n"
    "    <name>person</name><pose>Right</pose><truncated>1</truncated><difficult>0</difficult>\n"
    "    <occluded>1</occluded>\n"
    "    <bndbox><xmin>263</xmin><ymin>211</ymin><xmax>324</xmax><ymax>339</ymax></bndbox>\n"
    "    <part><name>head</name><bndbox><xmin>270</xmin><ymin>212</ymin><xmax>290</xmax><ymax>230</ymax>"
    "</bndbox></part>\n"
    "    <part><name>hand</name><bndbox><xmin>300</xmin><ymin>300</ymin><xmax>310</xmax><ymax>310</ymax>"
    "</bndbox></part>\n"
    "    <actions><jumping>0</jumping><phoning>1</phoning></actions>\n"
    "    <grip quality=\"good\">pinch</grip>\n"
    "  </object>\n"
    "</annotation>\n";

Result<ParsedXml> Parse(const std::string& xml) { return ParseVocXml(xml, "a.xml", VocOffset::kOneBased, false); }

TEST(Voc, ReadsDeclarationBomAndWindowsLineEndsAlike) {
  std::string crlf;
  for (char c : std::string(kAnnotation)) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const Result<ParsedXml> plain = Parse(kAnnotation);
  ASSERT_TRUE(plain) << plain.error().ToString();
  for (const std::string& variant :
       {std::string("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n") + kAnnotation,
        std::string("\xEF\xBB\xBF") + kAnnotation, crlf, std::string("\xEF\xBB\xBF<?xml version=\"1.0\"?>\r\n") + crlf}) {
    const Result<ParsedXml> other = Parse(variant);
    ASSERT_TRUE(other) << other.error().ToString();
    EXPECT_EQ(other->sample, plain->sample);
    ASSERT_EQ(other->sample.objects.size(), 1u);
    EXPECT_EQ(other->sample.objects[0], plain->sample.objects[0]);
  }
}

TEST(Voc, KeepsEveryElement) {
  const Result<ParsedXml> parsed = Parse(kAnnotation);
  ASSERT_TRUE(parsed);
  const Sample& s = parsed->sample;
  EXPECT_EQ(parsed->filename, "000005.jpg");
  EXPECT_EQ(s.width, 500);
  EXPECT_EQ(s.height, 375);
  EXPECT_EQ(s.channels, 3);
  EXPECT_EQ(s.attributes.at("folder"), "VOC2007");
  EXPECT_EQ(s.attributes.at("source"),
            nlohmann::json({{"database", "The VOC2007 Database"}, {"flickrid", "325991873"}}));
  EXPECT_EQ(s.attributes.at("owner"), nlohmann::json({{"flickrid", "archintent louisville"}}));
  EXPECT_EQ(s.attributes.at("segmented"), "0");
  const Object& o = parsed->sample.objects[0];
  EXPECT_EQ(parsed->class_names[0], "person");
  EXPECT_EQ(std::get<Box>(o.geometry), (Box{262, 210, 324, 339}));
  EXPECT_TRUE(o.truncated);
  EXPECT_FALSE(o.difficult);
  EXPECT_TRUE(o.occluded);
  EXPECT_EQ(o.attributes.at("pose"), "Right");
  EXPECT_EQ(o.attributes.at("part").size(), 2u);
  EXPECT_EQ(o.attributes.at("part")[1]["name"], "hand");
  EXPECT_EQ(o.attributes.at("actions"), nlohmann::json({{"jumping", "0"}, {"phoning", "1"}}));
  EXPECT_EQ(o.attributes.at("grip"), nlohmann::json({{"@quality", "good"}, {"#text", "pinch"}}));
}

TEST(Voc, WritesEveryElementBack) {
  const Result<ParsedXml> parsed = Parse(kAnnotation);
  ASSERT_TRUE(parsed);
  Dataset dataset;
  Sample sample = parsed->sample;
  Object object = parsed->sample.objects[0];
  object.category_id = dataset.AddCategory("person");
  sample.objects = {object};
  Report report;
  const std::string xml = FormatVocXml(sample, dataset, "000005.jpg", XmlDialect::kVoc, VocOffset::kOneBased, report);
  const Result<ParsedXml> again = Parse(xml);
  ASSERT_TRUE(again) << again.error().ToString() << "\n" << xml;
  EXPECT_EQ(again->sample, parsed->sample);
  EXPECT_EQ(again->sample.objects[0], parsed->sample.objects[0]);
  EXPECT_TRUE(report.counts().empty());
  EXPECT_NE(xml.find("<xmin>263</xmin>"), std::string::npos);
  EXPECT_NE(xml.find("<grip quality=\"good\">pinch</grip>"), std::string::npos) << xml;
}

TEST(Voc, ReadsDecimalCoordinates) {
  const Result<ParsedXml> parsed = ParseVocXml(
      "<annotation><object><name>person</name><bndbox><xmin>191.0</xmin><ymin>107.369</ymin>"
      "<xmax>313.0</xmax><ymax>329.5</ymax></bndbox></object></annotation>",
      "a.xml", VocOffset::kZeroBased, false);
  ASSERT_TRUE(parsed);
  EXPECT_EQ(std::get<Box>(parsed->sample.objects[0].geometry), (Box{191.0, 107.369, 313.0, 329.5}));
}

// A VOC tree with train/val splits and per-class flags.
Dataset TwoClassDataset() {
  Dataset d;
  const int cup = d.AddCategory("cup");
  const int mug = d.AddCategory("mug");
  auto sample = [](const std::string& name, const std::string& split) {
    Sample s;
    s.image_path = "img/" + name + ".jpg";
    s.width = 10;
    s.height = 10;
    s.split = split;
    return s;
  };
  auto object = [](int category, bool difficult) {
    Object o;
    o.category_id = category;
    o.geometry = Box{1, 1, 5, 5};
    o.difficult = difficult;
    return o;
  };
  Sample a = sample("a", "train"), b = sample("b", "val"), c = sample("c", "train"), e = sample("e", "test");
  a.objects = {object(cup, false), object(mug, true)};
  b.objects = {object(mug, false)};
  c.objects = {object(cup, true)};
  d.samples = {a, b, c, e};
  return d;
}

TEST(Voc, WritesImageSetsWithPerClassFlags) {
  TempDir tmp;
  WriteOptions options;
  options.format = Format::kVoc;
  options.images = ImageMode::kNone;
  Report report;
  ASSERT_TRUE(Write(TwoClassDataset(), tmp / "voc", options, report));
  const auto main = tmp / "voc/ImageSets/Main";
  EXPECT_EQ(ReadText(main / "train.txt"), "a\nc\n");
  EXPECT_EQ(ReadText(main / "val.txt"), "b\n");
  EXPECT_EQ(ReadText(main / "trainval.txt"), "a\nb\nc\n");
  EXPECT_EQ(ReadText(main / "test.txt"), "e\n");
  // 1 = has the class, -1 = has not, 0 = only difficult objects of it (VOC devkit).
  EXPECT_EQ(ReadText(main / "cup_trainval.txt"), "a  1\nb -1\nc  0\n");
  EXPECT_EQ(ReadText(main / "mug_trainval.txt"), "a  0\nb  1\nc -1\n");
  EXPECT_EQ(ReadText(main / "mug_test.txt"), "e -1\n");

  Report read_report;
  const Result<Dataset> back = Read(tmp / "voc", ReadOptions{}, read_report);
  ASSERT_TRUE(back) << back.error().ToString();
  std::vector<std::string> splits;
  for (const Sample& s : back->samples) splits.push_back(s.split);
  EXPECT_EQ(splits, (std::vector<std::string>{"train", "val", "train", "test"}));
  EXPECT_TRUE(read_report.counts().empty()) << read_report.ToText();
}

TEST(Voc, CountsPerClassFlagsThatDisagree) {
  TempDir tmp;
  WriteOptions options;
  options.format = Format::kVoc;
  options.images = ImageMode::kNone;
  Report report;
  ASSERT_TRUE(Write(TwoClassDataset(), tmp / "voc", options, report));
  WriteText(tmp / "voc/ImageSets/Main/cup_train.txt", "a  1\nc  1\n");  // c has only a difficult cup
  Report read_report;
  ASSERT_TRUE(Read(tmp / "voc", ReadOptions{}, read_report));
  EXPECT_EQ(read_report.CountOf("per-class split flags that disagree with the annotations (ImageSets/Main)"), 1);
}

TEST(Voc, RenamesToSixDigits) {
  TempDir tmp;
  WriteOptions options;
  options.format = Format::kVoc;
  options.images = ImageMode::kNone;
  options.six_digit_names = true;
  Report report;
  ASSERT_TRUE(Write(TwoClassDataset(), tmp / "voc", options, report));
  EXPECT_TRUE(std::filesystem::exists(tmp / "voc/Annotations/000004.xml"));
  EXPECT_NE(ReadText(tmp / "voc/Annotations/000002.xml").find("<filename>000002.jpg</filename>"), std::string::npos);
  EXPECT_EQ(ReadText(tmp / "voc/ImageSets/Main/train.txt"), "000001\n000003\n");
  EXPECT_EQ(report.CountOf("images renamed to six-digit names"), 4);
}

TEST(Voc, TwoImagesWithOneStemNeedRenaming) {
  TempDir tmp;
  Dataset d = TwoClassDataset();
  d.samples[1].image_path = "other/a.png";
  WriteOptions options;
  options.format = Format::kVoc;
  options.images = ImageMode::kNone;
  Report report;
  const Status status = Write(d, tmp / "voc", options, report);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().ToString(), (tmp / "voc").string() +
                                           ": samples 'img/a.jpg' and 'other/a.png' would both be written as 'a' "
                                           "(use --six-digit-names)");
  EXPECT_FALSE(std::filesystem::exists(tmp / "voc"));
}

TEST(Voc, FindsImagesNamedWithoutExtensionAndFillsMissingSizes) {
  TempDir tmp;
  testing::MakeEveryKindDataset(tmp / "src");
  std::filesystem::create_directories(tmp / "flat");
  std::filesystem::copy_file(tmp / "src/images/a.png", tmp / "flat/shot.png");
  WriteText(tmp / "flat/shot.xml",
            "<annotation><filename>shot</filename><object><name>cup</name><bndbox><xmin>1</xmin>"
            "<ymin>1</ymin><xmax>5</xmax><ymax>5</ymax></bndbox></object></annotation>");
  Report report;
  const Result<Dataset> d = Read(tmp / "flat", ReadOptions{}, report);
  ASSERT_TRUE(d) << d.error().ToString();
  EXPECT_EQ(d->root, tmp / "flat");
  EXPECT_EQ(d->samples[0].image_path, "shot.png");
  EXPECT_EQ(d->samples[0].width, 64);
  EXPECT_EQ(d->samples[0].height, 48);
  EXPECT_EQ(report.CountOf("image sizes read from the image files (no <size> in the annotation)"), 1);
}

// What the fast scanner (formats/xml_scan.h) gives up on goes through tinyxml2: the same
// sample either way, and the same messages with the same lines.
TEST(Voc, ReadsUnusualXmlThroughTinyXmlToTheSameSample) {
  const Result<ParsedXml> plain = Parse(kAnnotation);
  ASSERT_TRUE(plain);
  std::string doctype = kAnnotation, vertical_tab = kAnnotation;
  doctype.insert(0, "<!DOCTYPE annotation>");
  vertical_tab.insert(vertical_tab.find("<segmented>"), "\v");
  for (const std::string& xml : {doctype, vertical_tab, kAnnotation + std::string("<second/>\n")}) {
    const Result<ParsedXml> other = Parse(xml);
    ASSERT_TRUE(other) << other.error().ToString();
    EXPECT_EQ(other->sample, plain->sample);
    EXPECT_EQ(other->class_names, plain->class_names);
    EXPECT_EQ(other->object_lines, plain->object_lines);
    EXPECT_EQ(other->size_line, plain->size_line);
  }
}

TEST(Voc, ReadsEntitiesCdataAndCommentsInText) {
  const Result<ParsedXml> parsed = Parse(
      "<annotation><filename>a&amp;b.jpg</filename><object><name><!-- label --><![CDATA[cup <large>]]></name>"
      "<note lang=\"en\">&lt;fragile&gt;</note>"
      "<bndbox><xmin>&#49;</xmin><ymin> 2 </ymin><xmax>30</xmax><ymax>40</ymax></bndbox></object></annotation>");
  ASSERT_TRUE(parsed) << parsed.error().ToString();
  EXPECT_EQ(parsed->filename, "a&b.jpg");
  EXPECT_EQ(parsed->class_names[0], "cup <large>");
  EXPECT_EQ(parsed->sample.objects[0].attributes.at("note"),
            nlohmann::json({{"@lang", "en"}, {"#text", "<fragile>"}}));
  EXPECT_EQ(std::get<Box>(parsed->sample.objects[0].geometry), (Box{0, 1, 30, 40}));
}

TEST(Voc, NonFiniteCoordinatesFailWithTheirPlaceEitherWay) {
  for (const char* value : {"nan", "inf", "-inf", "NaN"}) {
    const std::string xml = std::string("<annotation>\n<object><name>cup</name>\n<bndbox><xmin>1</xmin>\n<ymin>") +
                            value + "</ymin><xmax>5</xmax><ymax>5</ymax></bndbox></object>\n</annotation>\n";
    const std::string expected = std::string("a.xml:annotation/object[1]/bndbox/ymin (line 4): not a finite number: '") +
                                 value + "'";
    for (const std::string& variant : {xml, "<!DOCTYPE annotation>" + xml}) {
      const Result<ParsedXml> parsed = Parse(variant);
      ASSERT_FALSE(parsed) << variant;
      EXPECT_EQ(parsed.error().ToString(), expected);
    }
  }
}

TEST(Voc, MalformedXmlFailsWithTinyXmlsMessage) {
  const Result<ParsedXml> truncated = Parse("<annotation>\n<object><name>cup</name>\n<bndbox><xmin>1");
  ASSERT_FALSE(truncated);
  EXPECT_EQ(truncated.error().ToString(), "a.xml:line 3: malformed XML: the file ends before </annotation> (truncated?)");
  const Result<ParsedXml> comment_only = Parse("<!-- nothing here -->\n");
  ASSERT_FALSE(comment_only);
  EXPECT_EQ(comment_only.error().ToString(), "a.xml: malformed XML: no XML element in the file");
  const Result<ParsedXml> duplicate = Parse("<annotation a=\"1\" a=\"2\"></annotation>");
  ASSERT_FALSE(duplicate);
  EXPECT_EQ(duplicate.error().ToString(), "a.xml:line 1: malformed XML: malformed attribute");
}

}  // namespace
}  // namespace graspkit::formats
