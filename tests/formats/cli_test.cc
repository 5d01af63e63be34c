// SPDX-License-Identifier: MIT
// `graspkit convert` and `graspkit info` end to end, through the real binary.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "formats/format.h"
#include "tests/formats/fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

namespace fs = std::filesystem;
using testing::RunGraspkit;
using testing::TempDir;
using testing::WriteText;

// The every-kind dataset written as LabelMe, as a user would have it.
fs::path MakeLabelMe(const TempDir& tmp) {
  const Dataset d = testing::MakeEveryKindDataset(tmp / "src");
  WriteOptions options;
  options.format = Format::kLabelMe;
  Report report;
  EXPECT_TRUE(Write(d, tmp / "labelme", options, report));
  return tmp / "labelme";
}

TEST(ConvertCommand, ConvertsAndSaysWhatItDerived) {
  TempDir tmp;
  const fs::path labelme = MakeLabelMe(tmp);
  const auto r = RunGraspkit({"convert", labelme.string(), (tmp / "voc").string(), "--to", "voc"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("converted 3 samples (10 objects) from labelme to voc: " + (tmp / "voc").string()),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\n2 polygons rasterised to masks\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n1 circles rasterised to masks (as 32-gons)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n2 rotated boxes written as boxes (enclosing)\n"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(tmp / "voc/SegmentationObject/a.png"));
  EXPECT_NE(r.out.find("\n1 polylines not representable in VOC: dropped\n"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(tmp / "voc/Annotations/a.xml"));
  EXPECT_TRUE(fs::exists(tmp / "voc/JPEGImages/c.jpg"));
  EXPECT_TRUE(fs::exists(tmp / "voc.graspkit.json"));

  const auto back = RunGraspkit({"convert", (tmp / "voc").string(), (tmp / "lm2").string(), "--to", "labelme",
                                 "--images", "none", "--json"});
  ASSERT_EQ(back.exit_code, 0) << back.err;
  const nlohmann::json j = nlohmann::json::parse(back.out);
  EXPECT_EQ(j["result"]["from"], "voc");
  EXPECT_EQ(j["result"]["objects_written"], 8);
  EXPECT_FALSE(fs::exists(tmp / "lm2/a.png"));
}

// `graspkit convert tmp/in.json tmp/out.json --to coco` with `extra` flags, replacing any
// earlier output; what it wrote, parsed.
nlohmann::json CocoToCoco(const TempDir& tmp, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"convert", (tmp / "in.json").string(), (tmp / "out.json").string(), "--to",
                                   "coco", "--images", "none", "--overwrite"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = RunGraspkit(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(testing::ReadText(tmp / "out.json"));
}

// COCO areas are carried unless asked: --recompute-area writes the geometry's own.
TEST(ConvertCommand, RecomputeAreaOnlyWhenAsked) {
  TempDir tmp;
  WriteText(tmp / "in.json", R"({"images": [{"id": 1, "file_name": "a.jpg", "width": 20, "height": 10}],
    "categories": [{"id": 1, "name": "cup"}],
    "annotations": [{"id": 1, "image_id": 1, "category_id": 1, "bbox": [0, 0, 4, 2], "area": 123.5, "iscrowd": 0,
                     "segmentation": [[0, 0, 4, 0, 4, 2, 0, 2]]}]})");
  auto area_of = [&](const std::vector<std::string>& extra) {
    return CocoToCoco(tmp, extra)["annotations"][0]["area"].get<double>();
  };
  EXPECT_EQ(area_of({}), 123.5);
  EXPECT_EQ(area_of({"--recompute-area"}), 8.0);
  const auto wrong = RunGraspkit({"convert", (tmp / "in.json").string(), (tmp / "voc").string(), "--to", "voc",
                                  "--recompute-area"});
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("only coco outputs write areas (the output format is voc)"), std::string::npos) << wrong.err;
  EXPECT_FALSE(fs::exists(tmp / "voc"));
}

TEST(ConvertCommand, RleEncodingAsAsked) {
  TempDir tmp;
  WriteText(tmp / "in.json", R"({"images": [{"id": 1, "file_name": "a.jpg", "width": 20, "height": 10}],
    "categories": [{"id": 1, "name": "cup"}],
    "annotations": [
      {"id": 1, "image_id": 1, "category_id": 1, "bbox": [0, 5, 1, 3], "area": 3, "iscrowd": 1,
       "segmentation": {"counts": [5, 3, 192], "size": [10, 20]}},
      {"id": 2, "image_id": 1, "category_id": 1, "bbox": [5, 0, 1, 10], "area": 10, "iscrowd": 0,
       "segmentation": {"counts": [50, 10, 140], "size": [10, 20]}}]})");
  // Whether each annotation's counts are written as a string (compressed) or a list.
  auto compressed = [&](const std::vector<std::string>& extra) {
    const nlohmann::json out = CocoToCoco(tmp, extra);
    std::vector<bool> strings;
    for (const auto& a : out["annotations"]) strings.push_back(a["segmentation"]["counts"].is_string());
    return strings;
  };
  EXPECT_EQ(compressed({}), (std::vector<bool>{false, true}));  // as COCO's own ground truth
  EXPECT_EQ(compressed({"--rle", "compressed"}), (std::vector<bool>{true, true}));
  EXPECT_EQ(compressed({"--rle", "uncompressed"}), (std::vector<bool>{false, false}));
  EXPECT_EQ(nlohmann::json::parse(testing::ReadText(tmp / "out.json"))["annotations"][1]["segmentation"]["counts"],
            nlohmann::json::parse("[50, 10, 140]"));
  EXPECT_EQ(nlohmann::json::parse(testing::ReadText(tmp / "out.json.graspkit.json"))["write"]["coco_rle"],
            "uncompressed");
  const auto wrong = RunGraspkit({"convert", (tmp / "in.json").string(), (tmp / "voc").string(), "--to", "voc",
                                  "--rle", "compressed"});
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("write.coco_rle = compressed: only coco outputs write run lengths (the output format is "
                           "voc)"),
            std::string::npos)
      << wrong.err;
  EXPECT_FALSE(fs::exists(tmp / "voc"));
}

TEST(ConvertCommand, RefusesToReplaceWithoutOverwrite) {
  TempDir tmp;
  const fs::path labelme = MakeLabelMe(tmp);
  fs::create_directories(tmp / "out");
  const auto r = RunGraspkit({"convert", labelme.string(), (tmp / "out").string(), "--to", "voc"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (tmp / "out").string() + ": output exists (use --overwrite to replace it)\n");
  const auto o = RunGraspkit({"convert", labelme.string(), (tmp / "out").string(), "--to", "voc", "--overwrite"});
  EXPECT_EQ(o.exit_code, 0) << o.err;
}

TEST(ConvertCommand, BadInputExitsWithOneAndWritesNothing) {
  TempDir tmp;
  WriteText(tmp / "in/Annotations/a.xml", "<annotation>\n<object><name>cup</name>\n<bndbox><xmin>1");
  const auto r = RunGraspkit({"convert", (tmp / "in").string(), (tmp / "out").string(), "--to", "labelme"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (tmp / "in/Annotations/a.xml").string() +
                       ":line 3: malformed XML: the file ends before </annotation> (truncated?)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(tmp / "out"));
  EXPECT_FALSE(fs::exists(tmp / "out.graspkit.json"));
}

TEST(ConvertCommand, UnknownClassesAreErrorsWithAClassList) {
  TempDir tmp;
  const fs::path labelme = MakeLabelMe(tmp);
  WriteText(tmp / "classes.txt", "bottle\ncup\nmug\n");
  const auto r = RunGraspkit({"convert", labelme.string(), (tmp / "out").string(), "--to", "voc", "--classes",
                              (tmp / "classes.txt").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (labelme / "a.json").string() +
                       ":$.shapes[1]: unknown class 'flashlight' (not in the class list)\n");
  EXPECT_FALSE(fs::exists(tmp / "out"));
  const auto lenient = RunGraspkit({"convert", labelme.string(), (tmp / "out").string(), "--to", "voc", "--classes",
                                    (tmp / "classes.txt").string(), "--lenient"});
  EXPECT_EQ(lenient.exit_code, 0) << lenient.err;
  EXPECT_NE(lenient.out.find("\n4 bad records skipped (--lenient)\n"), std::string::npos) << lenient.out;
  EXPECT_NE(lenient.out.find("warning: skipped: " + (labelme / "a.json").string() +
                             ":$.shapes[1]: unknown class 'flashlight' (not in the class list)"),
            std::string::npos);
}

TEST(ConvertCommand, MissingImagesStopTheConversion) {
  TempDir tmp;
  const fs::path labelme = MakeLabelMe(tmp);
  fs::remove(labelme / "b.png");
  const auto r = RunGraspkit({"convert", labelme.string(), (tmp / "out").string(), "--to", "voc"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "graspkit: error: " + (labelme / "b.png").string() +
                       ": image not found (use --images none to convert the labels only)\n");
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

TEST(ConvertCommand, UnknownFormatIsAUsageError) {
  const auto r = RunGraspkit({"convert", "a", "b", "--to", "pascal"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--to"), std::string::npos) << r.err;
}

TEST(ConvertCommand, HelpStatesTheConventions) {
  const auto r = RunGraspkit({"convert", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("1-based"), std::string::npos);
  EXPECT_NE(r.out.find("radians in [0, pi), clockwise"), std::string::npos);
}

TEST(InfoCommand, DescribesTheDataset) {
  TempDir tmp;
  const fs::path labelme = MakeLabelMe(tmp);
  const auto r = RunGraspkit({"info", labelme.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("samples: 3  objects: 10  classes: 5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("splits: test 1, train 1, val 1"), std::string::npos) << r.out;
  const auto j = RunGraspkit({"info", labelme.string(), "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json info = nlohmann::json::parse(j.out)["result"];
  EXPECT_EQ(info["format"], "labelme");
  EXPECT_EQ(info["objects_per_image"], nlohmann::json({{"0", 1}, {"1", 1}, {"9", 1}}));
  EXPECT_EQ(info["geometry"]["rotated_box"], 2);  // the rotated box and the grasp's rectangle
  EXPECT_EQ(info["flags"]["difficult"], 1);
  EXPECT_EQ(info["image_sizes"], nlohmann::json({{"40x30", 1}, {"64x48", 2}}));
  EXPECT_EQ(info["classes"][0], nlohmann::json({{"id", 1}, {"name", "bottle"}, {"objects", 2}, {"images", 1}}));
}

}  // namespace
}  // namespace graspkit::formats
