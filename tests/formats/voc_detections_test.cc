// SPDX-License-Identifier: MIT
#include "formats/voc_detections.h"

#include <gtest/gtest.h>

#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

Dataset Truth() {
  Dataset truth;
  truth.categories = {{1, "plant", "", {}}, {2, "pottedplant", "", {}}, {3, "cup", "", {}}};
  for (const char* name : {"JPEGImages/000001.jpg", "JPEGImages/000002.jpg"}) {
    Sample sample;
    sample.image_path = name;
    truth.samples.push_back(sample);
  }
  return truth;
}

std::string ReadError(const fs::path& path, ReadOptions options = {}) {
  Report report;
  Result<DetectionTable> table = ReadVocDetections(path, Truth(), options, report);
  EXPECT_FALSE(table);
  return table ? "" : table.error().ToString();
}

TEST(VocDetections, ClassFromTheFileNameLongestMatchAfterAnUnderscore) {
  const Dataset truth = Truth();
  EXPECT_EQ(VocDetectionClass("comp4_det_test_pottedplant.txt", truth)->id, 2);
  EXPECT_EQ(VocDetectionClass("det_plant.txt", truth)->id, 1);
  EXPECT_EQ(VocDetectionClass("cup.txt", truth)->id, 3);
  EXPECT_EQ(VocDetectionClass("teacup.txt", truth), nullptr);  // not after '_'
  EXPECT_EQ(VocDetectionClass("comp4_det_test_bottle.txt", truth), nullptr);
}

TEST(VocDetections, ReadsEveryClassFileShiftedIntoThePixelFrame) {
  testing::TempDir dir;
  testing::WriteText(dir / "comp4_det_test_cup.txt", "000002 0.9 1 2 10 20\n000001 0.5 11.5 1 11.5 4\n");
  testing::WriteText(dir / "comp4_det_test_pottedplant.txt", "\xEF\xBB\xBF" "000001 0.25 3 3 4 4\r\n");
  Report report;
  Result<DetectionTable> table = ReadVocDetections(dir.path(), Truth(), {}, report);
  ASSERT_TRUE(table) << table.error().ToString();
  ASSERT_EQ(table->size(), 3u);
  EXPECT_EQ(table->sample, (std::vector<uint32_t>{1, 0, 0}));
  EXPECT_EQ(table->category_id, (std::vector<int>{3, 3, 2}));
  EXPECT_EQ(table->score, (std::vector<double>{0.9, 0.5, 0.25}));
  EXPECT_EQ(table->box[0], (Box{0, 1, 10, 20}));     // pixels 1..10 -> [0, 10]
  EXPECT_EQ(table->box[1], (Box{10.5, 0, 11.5, 4}));  // one pixel wide: sound
  EXPECT_TRUE(table->shape.empty());
  ReadOptions zero_based;
  zero_based.voc_offset = VocOffset::kZeroBased;
  table = ReadVocDetections(dir / "comp4_det_test_cup.txt", Truth(), zero_based, report);
  ASSERT_TRUE(table);
  EXPECT_EQ(table->box[0], (Box{1, 2, 10, 20}));
}

TEST(VocDetections, LooksLikeNamesClassesNotImages) {
  testing::TempDir dir;
  testing::WriteText(dir / "a" / "comp4_det_test_cup.txt", "000001 0.5 1 1 4 4\n");
  EXPECT_TRUE(LooksLikeVocDetections(dir / "a", Truth()));
  EXPECT_TRUE(LooksLikeVocDetections(dir / "a" / "comp4_det_test_cup.txt", Truth()));
  testing::WriteText(dir / "b" / "000001.txt", "0 0.5 0.5 0.1 0.1 0.9\n");  // YOLO labels name images
  EXPECT_FALSE(LooksLikeVocDetections(dir / "b", Truth()));
  testing::WriteText(dir / "c" / "cup.txt", "000001 0.5 1 1 4 4\n");
  testing::WriteText(dir / "c" / "notes.txt", "\n");
  EXPECT_FALSE(LooksLikeVocDetections(dir / "c", Truth()));
}

TEST(VocDetectionsErrors, BadLinesUnknownImagesAndClassesNameFileAndLine) {
  testing::TempDir dir;
  testing::WriteText(dir / "a" / "cup.txt", "000001 0.5 1 1 4\n");
  EXPECT_EQ(ReadError(dir / "a"), (dir / "a" / "cup.txt").string() +
                                      ":line 1: expected an image id, a score and xmin ymin xmax ymax, got 5 fields");
  testing::WriteText(dir / "b" / "cup.txt", "000001 0.5 1 1 4 4\n\n000009 0.5 1 1 4 4\n");
  EXPECT_EQ(ReadError(dir / "b"), (dir / "b" / "cup.txt").string() + ":line 3: image id '000009' is not in the ground truth");
  testing::WriteText(dir / "c" / "det_bottle.txt", "000001 0.5 1 1 4 4\n");
  EXPECT_EQ(ReadError(dir / "c"), (dir / "c" / "det_bottle.txt").string() +
                                      ": the file name names no class of the ground truth (expected <class>.txt or "
                                      "..._<class>.txt)");
  testing::WriteText(dir / "d" / "cup.txt", "000001 0.5 1 nan 4 4\n");
  EXPECT_EQ(ReadError(dir / "d"), (dir / "d" / "cup.txt").string() + ":line 1: not a finite number: 'nan'");
  testing::WriteText(dir / "e" / "cup.txt", "000001 0.5 5 1 3 4\n");
  EXPECT_EQ(ReadError(dir / "e"),
            (dir / "e" / "cup.txt").string() + ":line 1: box has a negative size (xmin 5, ymin 1, xmax 3, ymax 4)");
  fs::create_directories(dir / "f");
  EXPECT_EQ(ReadError(dir / "f"), (dir / "f").string() + ": no per-class detection files (<class>.txt)");
  EXPECT_EQ(ReadError(dir / "g.txt"), (dir / "g.txt").string() + ": no such file or folder");
}

TEST(VocDetectionsErrors, LenientSkipsAndCountsBadLines) {
  testing::TempDir dir;
  testing::WriteText(dir / "cup.txt", "000001 0.5 1 1 4 4\n000009 0.5 1 1 4 4\n000002 0.5 5 1 3 4\n");
  ReadOptions lenient;
  lenient.lenient = true;
  Report report;
  Result<DetectionTable> table = ReadVocDetections(dir.path(), Truth(), lenient, report);
  ASSERT_TRUE(table);
  EXPECT_EQ(table->size(), 1u);
  EXPECT_EQ(report.CountOf("bad records skipped (--lenient)"), 2);
}

}  // namespace
}  // namespace graspkit::formats
