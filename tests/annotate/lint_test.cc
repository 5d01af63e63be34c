// SPDX-License-Identifier: MIT
// lint on the fixtures: every planted problem found in its file and place, nothing else.
#include "annotate/lint.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "formats/read_support.h"
#include "tests/annotate/lint_fixture.h"
#include "tests/kit/test_kit.h"

namespace graspkit::annotate {
namespace {

using testing::TempDir;

// "severity code file | where" per finding: what the tests compare.
std::vector<std::string> Summary(const LintResult& result) {
  std::vector<std::string> out;
  for (const Finding& f : result.findings)
    out.push_back(fmt::format("{} {} {} | {}", SeverityName(f.severity), f.code, f.file, f.where));
  return out;
}

std::string AllText(const LintResult& result) {
  std::string out;
  for (const Finding& f : result.findings) out += ToText(f) + "\n";
  return out;
}

LintOptions WithClasses(const fs::path& list) {
  LintOptions options;
  options.class_names = *formats::ReadClassNames(list);
  return options;
}

TEST(Lint, FindsEveryPlantedProblemInItsPlaceAndNothingElse) {
  TempDir dir;
  const test::XmlFixture f = test::WriteXmlFixture(dir / "set");
  auto result = Lint(f.root, WithClasses(test::WriteClassList(dir / "classes.txt")));
  ASSERT_TRUE(result) << result.error().ToString();
  EXPECT_EQ(result->format, formats::Format::kRoLabelImg);
  auto object = [&](const std::string& stem, int n, const std::string& tail = "") {
    return fmt::format("annotation/object[{}]{} (line {})", n, tail,
                       f.Line(stem, tail.empty() ? "<object>" : std::string("<").append(tail.substr(tail.rfind('/') + 1)).append(">"), n));
  };
  const std::vector<std::string> expected = {
      "warning rare-class " + f.root.generic_string() + " | class 'spoon'",
      "error image-missing Annotations/000002.xml | annotation/filename",
      "error image-unreadable Annotations/000003.xml | annotation/filename",
      "error image-size-mismatch Annotations/000004.xml | annotation/filename",
      "warning exif-rotated Annotations/000005.xml | annotation/filename",
      fmt::format("error degenerate-shape Annotations/000006.xml | annotation/object[2]/bndbox (line {})",
                  f.Line("000006", "<bndbox>", 2)),
      "error outside-image Annotations/000007.xml | " + object("000007", 2),
      fmt::format("error not-finite Annotations/000008.xml | annotation/object[1]/bndbox/xmin (line {})",
                  f.Line("000008", "<xmin>")),
      "error unknown-class Annotations/000009.xml | " + object("000009", 1),
      "warning duplicate-object Annotations/000011.xml | " + object("000011", 2),
      "warning no-objects Annotations/000012.xml | ",
      "error duplicate-image Annotations/000013.xml | annotation/filename",
      "warning xml-bom Annotations/000015.xml | byte 1",
      "error xml-declaration Annotations/000016.xml | line 2",
      "warning voc-zero-based Annotations/000017.xml | " + object("000017", 1),
      "error thin-rotated-box Annotations/000018.xml | " + object("000018", 1),
      "warning xml-declaration Annotations/000019.xml | line 1",
      "error sample-in-two-splits ImageSets/Main/test.txt | line 2",
  };
  EXPECT_EQ(Summary(*result), expected) << AllText(*result);
  EXPECT_EQ(result->errors, 11);
  EXPECT_EQ(result->warnings, 7);
  EXPECT_EQ(result->samples, 19);
}

TEST(Lint, MessagesSayWhatAndHowFar) {
  TempDir dir;
  const test::XmlFixture f = test::WriteXmlFixture(dir / "set");
  auto result = Lint(f.root, WithClasses(test::WriteClassList(dir / "classes.txt")));
  ASSERT_TRUE(result);
  std::map<std::string, std::string> by_file;
  for (const Finding& finding : result->findings) by_file[finding.file + " " + finding.code] = finding.message;
  EXPECT_EQ(by_file["Annotations/000007.xml outside-image"],
            "box extends beyond the image: 6 px past the right edge (x = 70, width 64)");
  EXPECT_EQ(by_file["Annotations/000009.xml unknown-class"], "class 'cupp' is not in the class list (did you mean 'cup'?)");
  EXPECT_EQ(by_file["Annotations/000004.xml image-size-mismatch"], "the label says 640x480 but image 'JPEGImages/000004.jpg' is 64x48");
  EXPECT_EQ(by_file["Annotations/000005.xml exif-rotated"],
            "image 'JPEGImages/000005.jpg' is stored 64x48 but its EXIF orientation 6 displays it 48x64: the labels match "
            "the stored pixels, so readers that apply EXIF (OpenCV imread, LabelMe) see the objects turned");
  EXPECT_EQ(by_file["Annotations/000013.xml duplicate-image"],
            "image 'JPEGImages/000013.jpg' (test) has the same content as 'JPEGImages/000001.jpg' (train): one picture on "
            "both sides of the split");
  EXPECT_EQ(by_file["ImageSets/Main/test.txt sample-in-two-splits"], "'000014' is also in train (ImageSets/Main/train.txt line 13)");
  EXPECT_EQ(by_file["Annotations/000006.xml degenerate-shape"],
            "the reader rejects this record: box has no area (xmin 30, ymin 5, xmax 28, ymax 20, 1-based VOC coordinates)");
}

TEST(Lint, LabelMePolygonsAndGroups) {
  TempDir dir;
  const fs::path root = test::WriteLabelMeFixture(dir / "labelme");
  LintOptions options;
  options.min_instances = 0;
  auto result = Lint(root, options);
  ASSERT_TRUE(result) << result.error().ToString();
  EXPECT_EQ(Summary(*result), (std::vector<std::string>{
                                  "error too-few-points a02.json | $.shapes[1].points",
                                  "error self-intersecting a03.json | $.shapes[0]",
                                  "warning repeated-vertex a04.json | $.shapes[0]",
                                  "warning group-mixes-labels a05.json | $.shapes[1]",
                                  "error outside-image a06.json | $.shapes[0]",
                              }))
      << AllText(*result);
}

TEST(Lint, DotaOrderAndYoloRange) {
  TempDir dir;
  LintOptions options;
  options.min_instances = 0;
  auto dota = Lint(test::WriteDotaFixture(dir / "dota"), options);
  ASSERT_TRUE(dota) << dota.error().ToString();
  EXPECT_EQ(dota->format, formats::Format::kDota);
  EXPECT_EQ(Summary(*dota), (std::vector<std::string>{"warning counter-clockwise labelTxt/b.txt | object[1]",
                                                      "error not-finite labelTxt/c.txt | line 2"}))
      << AllText(*dota);
  auto yolo = Lint(test::WriteYoloFixture(dir / "yolo"), options);
  ASSERT_TRUE(yolo) << yolo.error().ToString();
  EXPECT_EQ(Summary(*yolo), std::vector<std::string>{"error yolo-out-of-range labels/train/b.txt | line 2"})
      << AllText(*yolo);

  // --fix reorders the quadrilateral with its head first, and drops what the readers reject.
  FixOptions fix;
  fix.out = dir / "dota_fixed";
  Report report;
  auto fixed = LintAndFix(dir / "dota", options, fix, report);
  ASSERT_TRUE(fixed) << fixed.error().ToString();
  EXPECT_EQ(Summary(fixed->after), std::vector<std::string>{}) << AllText(fixed->after);
  EXPECT_EQ(testing::ReadText(dir / "dota_fixed" / "labelTxt" / "b.txt"), "5 5 30 5 30 20 5 20 ship 0\n");
}

TEST(Lint, FixRepairsAndTheOutputLintsClean) {
  TempDir dir;
  const test::XmlFixture f = test::WriteXmlFixture(dir / "set", /*only_fixable=*/true);
  LintOptions options = WithClasses(test::WriteClassList(dir / "classes.txt"));
  options.min_instances = 0;  // the fixable half has too few objects per class
  auto before = Lint(f.root, options);
  ASSERT_TRUE(before);
  EXPECT_EQ(before->fixable, before->errors + before->warnings) << AllText(*before);
  FixOptions fix;
  fix.out = dir / "fixed";
  Report report;
  auto result = LintAndFix(f.root, options, fix, report);
  ASSERT_TRUE(result) << result.error().ToString();
  EXPECT_EQ(Summary(result->after), std::vector<std::string>{}) << AllText(result->after);
  EXPECT_EQ(result->changes.size(), 9u) << fmt::format("{}", fmt::join(result->changes, "\n"));

  // The repaired dataset converts to LabelMe and back without losing anything.
  formats::ReadOptions read;
  Report ignored;
  auto fixed = formats::Read(fix.out, read, ignored);
  ASSERT_TRUE(fixed) << fixed.error().ToString();
  formats::WriteOptions write;
  write.format = formats::Format::kLabelMe;
  write.images = formats::ImageMode::kCopy;
  Report converted;
  ASSERT_TRUE(formats::Write(*fixed, dir / "labelme", write, converted));
  auto back = formats::Read(dir / "labelme", read, ignored);
  ASSERT_TRUE(back) << back.error().ToString();
  ASSERT_EQ(back->samples.size(), fixed->samples.size());
  for (size_t i = 0; i < fixed->samples.size(); ++i) {
    ASSERT_EQ(back->samples[i].objects.size(), fixed->samples[i].objects.size());
    for (size_t k = 0; k < fixed->samples[i].objects.size(); ++k) {
      EXPECT_EQ(back->samples[i].objects[k].geometry, fixed->samples[i].objects[k].geometry);
      EXPECT_EQ(back->CategoryName(back->samples[i].objects[k].category_id),
                fixed->CategoryName(fixed->samples[i].objects[k].category_id));
    }
  }
  EXPECT_EQ(converted.ToText().find("dropped"), std::string::npos) << converted.ToText();
}

TEST(LintOptions, ValidateNamesFieldValueAndRule) {
  LintOptions o;
  o.min_instances = -2;
  EXPECT_EQ(o.Validate().error().message, "lint options: min_instances = -2 must be >= 0 (0 = off)");
  o = LintOptions{};
  o.duplicate_iou = 1.5;
  EXPECT_EQ(o.Validate().error().message, "lint options: duplicate_iou = 1.5 must be in (0, 1]");
  o = LintOptions{};
  o.class_names = {"cup", "cup"};
  EXPECT_EQ(o.Validate().error().message, "lint options: class_names lists 'cup' twice");
}

}  // namespace
}  // namespace graspkit::annotate
