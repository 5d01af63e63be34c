// SPDX-License-Identifier: MIT
// The entry point: detection, atomic outputs, images, the configuration beside outputs.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "formats/convert.h"
#include "formats/format.h"
#include "formats/io.h"
#include "tests/formats/fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

TEST(Formats, NamesRoundTrip) {
  for (Format f : AllFormats()) EXPECT_EQ(ParseFormat(FormatName(f)), f);
  EXPECT_EQ(ParseFormat("pascal").error().ToString(),
            "unknown format 'pascal' (known: voc, rolabelimg, labelme, dota, coco, yolo, yolo-seg, yolo-obb, "
            "cornell, jacquard, boxlist, webdataset)");
}

TEST(Detect, SaysWhenItCannotTell) {
  TempDir tmp;
  fs::create_directories(tmp / "empty");
  EXPECT_EQ(Detect(tmp / "empty").error().ToString(),
            (tmp / "empty").string() + ": cannot tell the format: no known label layout here (name it with --from FORMAT)");
  EXPECT_EQ(Detect(tmp / "missing").error().ToString(), (tmp / "missing").string() + ": no such file or folder");
}

TEST(Detect, FindsVocTreesAndFlatFolders) {
  TempDir tmp;
  const std::string xml = "<annotation><filename>a.jpg</filename></annotation>";
  WriteText(tmp / "tree/Annotations/a.xml", xml);
  WriteText(tmp / "flat/a.xml", xml);
  EXPECT_EQ(Detect(tmp / "tree"), Format::kVoc);
  EXPECT_EQ(Detect(tmp / "flat"), Format::kVoc);
  EXPECT_EQ(Detect(tmp / "flat/a.xml"), Format::kVoc);
}

// The configuration files graspkit writes beside its outputs ("images": "copy") are not
// COCO files: a folder holding outputs and their configurations is not a COCO folder.
TEST(Detect, IgnoresGraspkitsOwnConfigurationFiles) {
  TempDir tmp;
  WriteText(tmp / "runs/out.graspkit.json", R"({"format": "labelme", "images": "copy", "overwrite": false})");
  fs::create_directories(tmp / "runs/out");
  EXPECT_EQ(Detect(tmp / "runs").error().ToString(),
            (tmp / "runs").string() + ": cannot tell the format: no known label layout here (name it with --from FORMAT)");
  WriteText(tmp / "runs/instances.json", R"({"images": [], "annotations": [], "categories": []})");
  EXPECT_EQ(Detect(tmp / "runs"), Format::kCoco);
}

WriteOptions To(Format format, ImageMode images = ImageMode::kCopy) {
  WriteOptions w;
  w.format = format;
  w.images = images;
  return w;
}

TEST(Write, RefusesAnExistingOutputUnlessOverwriting) {
  TempDir tmp;
  const Dataset d = testing::MakeEveryKindDataset(tmp / "src");
  fs::create_directories(tmp / "out");
  WriteText(tmp / "out/keep.txt", "mine");
  Report report;
  const Status refused = Write(d, tmp / "out", To(Format::kVoc), report);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().ToString(), (tmp / "out").string() + ": output exists (use --overwrite to replace it)");
  EXPECT_EQ(ReadText(tmp / "out/keep.txt"), "mine");
  WriteOptions replace = To(Format::kVoc);
  replace.overwrite = Overwrite::kYes;
  ASSERT_TRUE(Write(d, tmp / "out", replace, report));
  EXPECT_FALSE(fs::exists(tmp / "out/keep.txt"));
  EXPECT_TRUE(fs::exists(tmp / "out/Annotations/a.xml"));
}

TEST(Write, RecordsTheOptionsBesideTheOutput) {
  TempDir tmp;
  const Dataset d = testing::MakeEveryKindDataset(tmp / "src");
  Report report;
  ASSERT_TRUE(Write(d, tmp / "out", To(Format::kLabelMe, ImageMode::kNone), report));
  const nlohmann::json config = nlohmann::json::parse(ReadText(tmp / "out.graspkit.json"));
  EXPECT_EQ(config["format"], "labelme");
  EXPECT_EQ(config["images"], "none");
  EXPECT_EQ(config["voc_offset"], "one");
}

TEST(Write, PlacesImagesByCopyLinkOrNotAtAll) {
  TempDir tmp;
  const Dataset d = testing::MakeEveryKindDataset(tmp / "src");
  Report copied, linked, none;
  ASSERT_TRUE(Write(d, tmp / "copy", To(Format::kVoc, ImageMode::kCopy), copied));
  ASSERT_TRUE(Write(d, tmp / "link", To(Format::kVoc, ImageMode::kLink), linked));
  ASSERT_TRUE(Write(d, tmp / "none", To(Format::kVoc, ImageMode::kNone), none));
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(tmp / "copy/JPEGImages/a.png")));
  EXPECT_TRUE(fs::is_symlink(tmp / "link/JPEGImages/a.png"));
  EXPECT_EQ(fs::read_symlink(tmp / "link/JPEGImages/c.jpg"), tmp / "src/images/c.jpg");
  EXPECT_FALSE(fs::exists(tmp / "none/JPEGImages"));
  EXPECT_EQ(copied.CountOf("images copied"), 3);
  EXPECT_EQ(linked.CountOf("images linked"), 3);
}

TEST(Write, AMissingImageStopsBeforeAnythingIsWritten) {
  TempDir tmp;
  const Dataset d = testing::MakeEveryKindDataset(tmp / "src");
  fs::remove(tmp / "src/images/b.png");
  Report report;
  const Status status = Write(d, tmp / "out", To(Format::kVoc), report);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().ToString(),
            (tmp / "src/images/b.png").string() + ": image not found (use --images none to convert the labels only)");
  EXPECT_FALSE(fs::exists(tmp / "out"));
  EXPECT_FALSE(fs::exists(tmp / "out.graspkit.json"));
  EXPECT_TRUE(Write(d, tmp / "out", To(Format::kVoc, ImageMode::kNone), report));
}

TEST(Write, EmbeddedImagesAreWrittenAsFiles) {
  TempDir tmp;
  Dataset d = testing::MakeEveryKindDataset(tmp / "src");
  d.samples[0].embedded_image = ReadText(tmp / "src/images/a.png");
  fs::remove(tmp / "src/images/a.png");
  Report report;
  ASSERT_TRUE(Write(d, tmp / "out", To(Format::kLabelMe), report));
  EXPECT_EQ(ReadText(tmp / "out/a.png"), d.samples[0].embedded_image);
  EXPECT_EQ(report.CountOf("images written from the data embedded in their labels"), 1);
}

TEST(Convert, OptionsNameTheFieldValueAndRule) {
  ConvertOptions options;
  options.write.format = Format::kVoc;
  options.write.embed_image_data = true;
  EXPECT_EQ(options.Validate().error().ToString(),
            "write.embed_image_data = true: only labelme outputs embed images (the output format is voc)");
  options.write.embed_image_data = false;
  options.read.class_names = {"cup", "mug", "cup"};
  EXPECT_EQ(options.Validate().error().ToString(), "read.class_names[2] = 'cup': class names must be distinct");
  options.read.class_names = {"cup", ""};
  EXPECT_EQ(options.Validate().error().ToString(), "read.class_names[1] = '': class names must not be empty");
}

TEST(Convert, ReportsWhatWasReadAndWritten) {
  TempDir tmp;
  const Dataset d = testing::MakeEveryKindDataset(tmp / "src");
  Report report;
  ASSERT_TRUE(Write(d, tmp / "lm", To(Format::kLabelMe), report));
  ConvertOptions options;
  options.write.format = Format::kVoc;
  Report converted;
  const Status status = Convert(tmp / "lm", tmp / "voc", options, converted);
  ASSERT_TRUE(status) << status.error().ToString();
  EXPECT_EQ(converted.figures()["from"], "labelme");
  EXPECT_EQ(converted.figures()["samples_read"], 3);
  EXPECT_EQ(converted.figures()["objects_read"], 10);
  EXPECT_EQ(converted.figures()["objects_written"], 8);
  EXPECT_EQ(converted.CountOf("polylines not representable in VOC: dropped"), 1);
  const nlohmann::json config = nlohmann::json::parse(ReadText(tmp / "voc.graspkit.json"));
  EXPECT_EQ(config["command"], "convert");
  EXPECT_EQ(config["read"]["format"], "labelme");
  EXPECT_EQ(config["write"]["format"], "voc");
}

}  // namespace
}  // namespace graspkit::formats
