// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "formats/dota.h"
#include "tests/formats/generated_datasets.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

Dataset Truth() {
  Dataset truth;
  truth.categories = {{1, "plane", "", {}}, {2, "small-vehicle", "", {}}};
  for (const char* name : {"images/P0001.png", "images/P0002.png"}) {
    Sample sample;
    sample.image_path = name;
    truth.samples.push_back(sample);
  }
  return truth;
}

std::string ReadError(const fs::path& path) {
  Report report;
  Result<DetectionTable> table = ReadDotaTask1(path, Truth(), {}, report);
  EXPECT_FALSE(table);
  return table ? "" : table.error().ToString();
}

TEST(DotaTask1, ReadsEveryClassFileIntoTheTable) {
  testing::TempDir dir;
  testing::WriteText(dir / "Task1_plane.txt", "P0002 0.9 1 2 10 2 10 8 1 8\nP0001 0.5 0 0 4 0 4 4 0 4.5\n");
  testing::WriteText(dir / "Task1_small-vehicle.txt", "P0001 0.25 3 3 4 3 4 4 3 4\r\n");
  testing::WriteText(dir / "other.txt", "ignored\n");
  Report report;
  Result<DetectionTable> table = ReadDotaTask1(dir.path(), Truth(), {}, report);
  ASSERT_TRUE(table) << table.error().ToString();
  ASSERT_EQ(table->size(), 3u);
  EXPECT_EQ(table->sample, (std::vector<uint32_t>{1, 0, 0}));
  EXPECT_EQ(table->category_id, (std::vector<int>{1, 1, 2}));
  EXPECT_EQ(table->score, (std::vector<double>{0.9, 0.5, 0.25}));
  EXPECT_EQ(table->box[1], (Box{0, 0, 4, 4.5}));
  EXPECT_EQ(table->shape[0], Geometry(Polygon{{{{1, 2}, {10, 2}, {10, 8}, {1, 8}}}}));  // vertex order kept
}

TEST(DotaTask1, WriteThenReadIsEqual) {
  testing::TempDir dir;
  testing::WriteText(dir / "in" / "Task1_plane.txt", "P0002 0.9 1 2 10 2 10 8 1 8\nP0001 0.5 0 0 4 0 4 4 0 4.5\n");
  Report report;
  Result<Dataset> detections = ReadDotaTask1Dataset(dir / "in", Truth(), {}, report);
  ASSERT_TRUE(detections);
  ASSERT_TRUE(WriteDotaTask1(*detections, dir / "out", report));
  EXPECT_FALSE(fs::exists(dir / "out" / "Task1_small-vehicle.txt"));  // no empty files
  EXPECT_EQ(testing::ReadText(dir / "out" / "Task1_plane.txt"),
            "P0001 0.5 0 0 4 0 4 4 0 4.5\nP0002 0.9 1 2 10 2 10 8 1 8\n");
  Result<Dataset> back = ReadDotaTask1Dataset(dir / "out", Truth(), {}, report);
  ASSERT_TRUE(back);
  testing::ExpectIdenticalDatasets(*back, *detections);
}

TEST(DotaTask1Errors, BadLinesUnknownImagesAndClasses) {
  testing::TempDir dir;
  testing::WriteText(dir / "a" / "Task1_plane.txt", "P0001 0.5 0 0 4 0 4 4\n");
  EXPECT_EQ(ReadError(dir / "a"), (dir / "a" / "Task1_plane.txt").string() +
                                      ":line 1: expected an image id, a score and 8 coordinates, got 8 fields");
  testing::WriteText(dir / "b" / "Task1_plane.txt", "P0001 0.5 0 0 4 0 4 4 0 4\nP0009 0.5 0 0 4 0 4 4 0 4\n");
  EXPECT_EQ(ReadError(dir / "b"),
            (dir / "b" / "Task1_plane.txt").string() + ":line 2: image id 'P0009' is not in the ground truth");
  testing::WriteText(dir / "c" / "Task1_ship.txt", "P0001 0.5 0 0 4 0 4 4 0 4\n");
  EXPECT_EQ(ReadError(dir / "c"),
            (dir / "c" / "Task1_ship.txt").string() + ": class 'ship' (from the file name) is not in the ground truth");
  testing::WriteText(dir / "d" / "Task1_plane.txt", "P0001 nan 0 0 4 0 4 4 0 4\n");
  EXPECT_EQ(ReadError(dir / "d"), (dir / "d" / "Task1_plane.txt").string() + ":line 1: not a finite number: 'nan'");
  fs::create_directories(dir / "e");
  EXPECT_EQ(ReadError(dir / "e"), (dir / "e").string() + ": no Task1_<class>.txt files");
}

}  // namespace
}  // namespace graspkit::formats
