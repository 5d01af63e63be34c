// SPDX-License-Identifier: MIT
// Malformed input of every kind: an exact message naming the file and the place in it;
// with --lenient the bad record is skipped and counted instead.
#include <gtest/gtest.h>

#include "formats/format.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

using testing::TempDir;
using testing::WriteText;

struct BadInput {
  const char* name;
  const char* file;  // written under the dataset folder
  std::string content;
  const char* message;  // after "<dataset>/<file>:"
  std::vector<std::string> classes = {};
  bool lenient_reads = true;  // with --lenient, reading succeeds with one record skipped
};

std::string Voc(const std::string& object) {
  return "<annotation>\n<filename>a.jpg</filename>\n<size><width>64</width><height>48</height></size>\n" + object +
         "\n<object><name>cup</name><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>5</xmax><ymax>5</ymax></bndbox>"
         "</object>\n</annotation>\n";
}

std::string LabelMe(const std::string& shape) {
  return R"({"version": "5.4.1", "flags": {}, "imagePath": "a.jpg", "imageData": null,
"imageHeight": 48, "imageWidth": 64, "shapes": [)" +
         shape + R"(, {"label": "cup", "shape_type": "rectangle", "points": [[1, 1], [5, 5]]}]})";
}

const std::vector<BadInput>& Cases() {
  static const std::vector<BadInput> cases = {
      {"TruncatedXml", "Annotations/a.xml",
       "<annotation>\n  <filename>a.jpg</filename>\n  <object>\n    <name>cup</name>\n    <bndbox><xmin>1",
       "line 5: malformed XML: the file ends before </annotation> (truncated?)", {}, false},
      {"MismatchedXml", "Annotations/a.xml", "<annotation>\n<object><name>cup</name></objekt>\n</annotation>",
       "line 2: malformed XML: closing tag does not match the open element", {}, false},
      {"WrongRootElement", "Annotations/a.xml", "<doc><object/></doc>",
       "doc (line 1): expected the root element <annotation>, found <doc>", {}, false},
      {"NanCoordinateInXml", "Annotations/a.xml",
       Voc("<object><name>cup</name><bndbox><xmin>nan</xmin><ymin>1</ymin><xmax>3</xmax><ymax>4</ymax></bndbox>"
           "</object>"),
       "annotation/object[1]/bndbox/xmin (line 4): not a finite number: 'nan'"},
      {"TextCoordinateInXml", "Annotations/a.xml",
       Voc("<object><name>cup</name><bndbox><xmin>1</xmin><ymin>one</ymin><xmax>3</xmax><ymax>4</ymax></bndbox>"
           "</object>"),
       "annotation/object[1]/bndbox/ymin (line 4): expected a number, got 'one'"},
      {"ZeroSizeVocBox", "Annotations/a.xml",
       Voc("<object><name>cup</name><bndbox><xmin>12</xmin><ymin>1</ymin><xmax>11</xmax><ymax>4</ymax></bndbox>"
           "</object>"),
       "annotation/object[1]/bndbox (line 4): box has no area (xmin 12, ymin 1, xmax 11, ymax 4, 1-based VOC "
       "coordinates)"},
      {"ZeroSizeRotatedBox", "Annotations/a.xml",
       Voc("<object><type>robndbox</type><name>cup</name><robndbox><cx>5</cx><cy>5</cy><w>0</w><h>3</h>"
           "<angle>0.1</angle></robndbox></object>"),
       "annotation/object[1]/robndbox (line 4): rotated box has no area (w 0, h 3)"},
      {"MissingBndBoxField", "Annotations/a.xml",
       Voc("<object><name>cup</name><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>3</xmax></bndbox></object>"),
       "annotation/object[1]/bndbox (line 4): missing <ymax>"},
      {"ObjectWithoutName", "Annotations/a.xml",
       Voc("<object><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>3</xmax><ymax>3</ymax></bndbox></object>"),
       "annotation/object[1] (line 4): object has no <name>"},
      {"BadFlag", "Annotations/a.xml",
       Voc("<object><name>cup</name><difficult>maybe</difficult><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>3</xmax>"
           "<ymax>3</ymax></bndbox></object>"),
       "annotation/object[1]/difficult (line 4): expected 0 or 1, got 'maybe'"},
      {"UnknownVocClass", "Annotations/a.xml",
       Voc("<object><name>cat</name><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>3</xmax><ymax>3</ymax></bndbox>"
           "</object>"),
       "annotation/object[1] (line 4): unknown class 'cat' (not in the class list)", {"cup", "mug"}},
      {"MalformedJson", "a.json", "{\"shapes\": [{\"label\": \"cup\", \"points\": [[1, 2], [3,\n",
       "line 2, column 1: malformed JSON: syntax error while parsing value - unexpected end of input; expected '[', "
       "'{', or a literal",
       {}, false},
      {"NanInJson", "a.json", LabelMe(R"({"label": "cup", "shape_type": "rectangle", "points": [[1, NaN], [3, 4]]})"),
       "line 2, column 108: not a finite number: NaN and Infinity are not JSON", {}, false},
      {"WrongJsonType", "a.json", LabelMe(R"({"label": "cup", "shape_type": "rectangle", "points": [[1, "2"], [3, 4]]})"),
       "$.shapes[0].points[0][1]: expected a number, got the string \"2\""},
      {"LabelNotAString", "a.json", LabelMe(R"({"label": 7, "shape_type": "polygon", "points": [[1, 2], [3, 4], [5, 1]]})"),
       "$.shapes[0].label: expected a string, got a number (7)"},
      {"ShapesNotAList", "a.json", R"({"imagePath": "a.jpg", "shapes": {"label": "cup"}})",
       "$.shapes: expected an array, got an object", {}, false},
      {"HugeNumberInJson", "a.json", LabelMe(R"({"label": "cup", "shape_type": "rectangle", "points": [[1, 1e999], [3, 4]]})"),
       "line 2, column 108: not a finite number: 1e999 is out of range", {}, false},
      {"ZeroSizeRectangle", "a.json", LabelMe(R"({"label": "cup", "shape_type": "rectangle", "points": [[3, 1], [3, 4]]})"),
       "$.shapes[0].points: rectangle has no area (0 x 3 pixels)"},
      {"TooFewPolygonPoints", "a.json", LabelMe(R"({"label": "cup", "shape_type": "polygon", "points": [[1, 2], [3, 4]]})"),
       "$.shapes[0].points: polygon needs at least 3 points, got 2"},
      {"UnknownShapeType", "a.json", LabelMe(R"({"label": "cup", "shape_type": "ellipse", "points": [[1, 2], [3, 4]]})"),
       "$.shapes[0].shape_type: unknown shape_type 'ellipse' (expected polygon, rectangle, oriented_rectangle, "
       "circle, line, linestrip, point, points or mask)"},
      {"UnknownLabelMeClass", "a.json", LabelMe(R"({"label": "cat", "shape_type": "rectangle", "points": [[1, 2], [3, 4]]})"),
       "$.shapes[0]: unknown class 'cat' (not in the class list)", {"cup"}},
  };
  return cases;
}

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, FailsNamingFileAndPlace) {
  const BadInput& c = GetParam();
  TempDir tmp;
  WriteText(tmp / "data" / c.file, c.content);
  ReadOptions options;
  options.class_names = c.classes;
  options.format = std::string(c.file).find(".json") != std::string::npos ? Format::kLabelMe : Format::kVoc;
  Report report;
  const Result<Dataset> d = Read(tmp / "data", options, report);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().ToString(), (tmp / "data" / c.file).string() + ":" + c.message);

  options.lenient = true;
  Report lenient;
  const Result<Dataset> skipped = Read(tmp / "data", options, lenient);
  if (!c.lenient_reads) return;  // the whole file is unreadable: nothing is left to read
  ASSERT_TRUE(skipped) << skipped.error().ToString();
  EXPECT_EQ(skipped->ObjectCount(), 1u) << "the good object survives";
  EXPECT_EQ(lenient.CountOf("bad records skipped (--lenient)"), 1);
  ASSERT_EQ(lenient.warnings().size(), 1u);
  EXPECT_EQ(lenient.warnings()[0], "skipped: " + (tmp / "data" / c.file).string() + ":" + c.message);
}

INSTANTIATE_TEST_SUITE_P(Kinds, BadInputTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

TEST(BadInput, LenientSkipsUnreadableFilesAndKeepsTheRest) {
  TempDir tmp;
  WriteText(tmp / "data/Annotations/a.xml", "<annotation><object>");
  WriteText(tmp / "data/Annotations/b.xml",
            "<annotation><object><name>cup</name><bndbox><xmin>1</xmin><ymin>1</ymin><xmax>5</xmax><ymax>5</ymax>"
            "</bndbox></object></annotation>");
  ReadOptions options;
  options.lenient = true;
  Report report;
  const Result<Dataset> d = Read(tmp / "data", options, report);
  ASSERT_TRUE(d) << d.error().ToString();
  EXPECT_EQ(d->samples.size(), 1u);
  EXPECT_EQ(report.CountOf("bad records skipped (--lenient)"), 1);
}

}  // namespace
}  // namespace graspkit::formats
