// SPDX-License-Identifier: MIT
// Bad COCO, YOLO, DOTA and grasp-list input through `graspkit convert`: the exact message
// with file and place, exit code 1, nothing written.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

namespace fs = std::filesystem;
using testing::RunGraspkit;
using testing::TempDir;
using testing::WriteText;

// Converts `in` to VOC in `tmp`/out and expects the failure `message` (after "graspkit:
// error: ") with nothing written.
void ExpectRefused(const TempDir& tmp, const fs::path& in, const std::string& message,
                   const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"convert", in.string(), (tmp / "out").string(), "--to", "voc", "--images", "none"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = RunGraspkit(args);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(r.err, "graspkit: error: " + message + "\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(tmp / "out"));
  EXPECT_FALSE(fs::exists(tmp / "out.graspkit.json"));
}

const char* const kHead = R"({"images": [{"id": 1, "file_name": "a.jpg", "width": 8, "height": 6}],
 "categories": [{"id": 1, "name": "cup"}],
 "annotations": [)";

TEST(ConvertBadInput, CocoWrongTypeNamesTheJsonPath) {
  TempDir tmp;
  WriteText(tmp / "in.json", std::string(kHead) + R"({"id": 1, "image_id": 1, "category_id": "1", "bbox": [0, 0, 1, 1]}]})");
  ExpectRefused(tmp, tmp / "in.json",
                (tmp / "in.json").string() + ":$.annotations[0].category_id: expected an integer, got a string");
}

TEST(ConvertBadInput, CocoNaNIsASyntaxErrorWithLineAndColumn) {
  TempDir tmp;
  WriteText(tmp / "in.json", std::string(kHead) + "\n{\"image_id\": 1, \"category_id\": 1, \"bbox\": [NaN, 0, 1, 1]}]}");
  ExpectRefused(tmp, tmp / "in.json",
                (tmp / "in.json").string() +
                    ":line 4, column 44: invalid JSON: syntax error while parsing value - invalid literal; last "
                    "read: '\"bbox\": [N'",
                {"--from", "coco"});
}

TEST(ConvertBadInput, CocoZeroSizeBoxAndUnknownImage) {
  TempDir tmp;
  WriteText(tmp / "in.json", std::string(kHead) + R"({"image_id": 1, "category_id": 1, "bbox": [2, 2, 0, 1]}]})");
  ExpectRefused(tmp, tmp / "in.json",
                (tmp / "in.json").string() + ":$.annotations[0].bbox: box has zero or negative size (width 0, height 1)");
  WriteText(tmp / "in.json", std::string(kHead) + R"({"image_id": 5, "category_id": 1, "bbox": [2, 2, 1, 1]}]})");
  ExpectRefused(tmp, tmp / "in.json",
                (tmp / "in.json").string() + ":$.annotations[0].image_id: image id 5 is not in $.images");
}

TEST(ConvertBadInput, CocoLenientSkipsAndSays) {
  TempDir tmp;
  WriteText(tmp / "in.json", std::string(kHead) +
                                 R"({"image_id": 5, "category_id": 1, "bbox": [2, 2, 1, 1]},
                                    {"image_id": 1, "category_id": 1, "bbox": [2, 2, 1, 1]}]})");
  const auto r = RunGraspkit({"convert", (tmp / "in.json").string(), (tmp / "out").string(), "--to", "dota",
                              "--images", "none", "--lenient"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n1 bad records skipped (--lenient)\n"), std::string::npos) << r.out;
  EXPECT_EQ(testing::ReadText(tmp / "out/labelTxt/a.txt"), "2 2 3 2 3 3 2 3 cup 0\n");
}

TEST(ConvertBadInput, YoloValueOutsideTheUnitRangeNamesFileAndLine) {
  TempDir tmp;
  fs::create_directories(tmp / "in/images/train");
  cv::imwrite((tmp / "in/images/train/a.png").string(), cv::Mat(10, 20, CV_8UC3, cv::Scalar(0, 0, 0)));
  WriteText(tmp / "in/labels/train/a.txt", "0 0.5 0.5 0.2 0.2\n0 1.5 0.5 0.2 0.2\n");
  WriteText(tmp / "in/data.yaml", "train: images/train\nval: images/train\nnames: [cup]\n");
  ExpectRefused(tmp, tmp / "in",
                (tmp / "in/labels/train/a.txt").string() +
                    ":line 2: YOLO coordinates are normalised to [0, 1], got 1.5 (centre x)");
}

TEST(ConvertBadInput, DotaShortLineNamesTheLine) {
  TempDir tmp;
  WriteText(tmp / "in/labelTxt/P1.txt", "imagesource:GoogleEarth\ngsd:0.2\n1 2 3 4 5 6 7 8 plane 0\n1 2 3 4 plane\n");
  ExpectRefused(tmp, tmp / "in",
                (tmp / "in/labelTxt/P1.txt").string() +
                    ":line 4: expected 8 coordinates, a class and a difficulty (0, 1 or 2), got 5 fields");
}

TEST(ConvertBadInput, GraspListLines) {
  TempDir tmp;
  WriteText(tmp / "in/0_a_grasps.txt", "1;2;3;4;5\n1;2;3\n");
  ExpectRefused(tmp, tmp / "in", (tmp / "in/0_a_grasps.txt").string() + ":line 2: expected x;y;theta;opening;jaw, got 3 fields");
  TempDir tmp2;
  WriteText(tmp2 / "in/list.txt", "a.jpg Torch 304 81 360 180 Pill 411 182 464\n");
  ExpectRefused(tmp2, tmp2 / "in/list.txt",
                (tmp2 / "in/list.txt").string() +
                    ":line 1: expected the image, then groups of class x1 y1 x2 y2; got 9 fields after the image",
                {"--from", "boxlist"});
}

TEST(ConvertCornell, NaNBlocksAreSkippedAndCounted) {
  TempDir tmp;
  WriteText(tmp / "in/pcd0132cpos.txt", "1 1\n5 1\n5 3\n1 3\nNaN NaN\nNaN NaN\nNaN NaN\nNaN NaN\n");
  const auto r = RunGraspkit({"convert", (tmp / "in").string(), (tmp / "out").string(), "--to", "jacquard",
                              "--images", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n1 Cornell rectangles with a NaN corner skipped (whole 4-line blocks)\n"), std::string::npos)
      << r.out;
  EXPECT_EQ(testing::ReadText(tmp / "out/pcd0132r_grasps.txt"), "3;2;0;4;2\n");
}

}  // namespace
}  // namespace graspkit::formats
