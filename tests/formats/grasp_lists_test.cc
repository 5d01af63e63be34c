// SPDX-License-Identifier: MIT
#include "formats/grasp_lists.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/angle_conventions.h"
#include "tests/formats/generated_datasets.h"
#include "tests/kit/test_kit.h"

namespace graspkit::formats {
namespace {

TEST(Cornell, RectanglesWithWholeNaNBlocksSkipped) {
  const std::string text =
      "253 319.7\n309 324\n307 350\n251 345.7\n"  // a grasp
      "NaN NaN\n1 1\n2 2\n3 3\n"                  // a NaN block: skipped whole
      "10 10\n20 10\n20 14\n10 14\n";              // still in step
  int nan_blocks = 0;
  Result<std::vector<Grasp>> grasps = ParseCornellRectangles(text, "pcd0132cpos.txt", nan_blocks);
  ASSERT_TRUE(grasps) << grasps.error().ToString();
  EXPECT_EQ(nan_blocks, 1);
  ASSERT_EQ(grasps->size(), 2u);
  const Grasp& g = (*grasps)[1];
  EXPECT_DOUBLE_EQ(g.cx, 15);
  EXPECT_DOUBLE_EQ(g.cy, 12);
  EXPECT_DOUBLE_EQ(g.opening, 10);  // edge p0 -> p1
  EXPECT_DOUBLE_EQ(g.jaw, 4);
  EXPECT_DOUBLE_EQ(g.angle_rad, 0);
  int again = 0;
  Result<std::vector<Grasp>> back = ParseCornellRectangles(FormatCornellRectangles(*grasps), "x", again);
  ASSERT_TRUE(back);
  EXPECT_NEAR((*back)[1].cx, 15, 1e-12);
  EXPECT_NEAR((*back)[0].angle_rad, (*grasps)[0].angle_rad, 1e-12);
}

TEST(CornellErrors, NamesTheLine) {
  int n = 0;
  Result<std::vector<Grasp>> bad = ParseCornellRectangles("1 2\n3 4\n5 6\n", "pcd1cpos.txt", n);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(), "pcd1cpos.txt:line 3: the file ends inside a rectangle (3 of its 4 corner lines)");
  bad = ParseCornellRectangles("1 2\n3 x\n", "pcd1cpos.txt", n);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(), "pcd1cpos.txt:line 2: expected a number, got 'x'");
  bad = ParseCornellRectangles("1 2 3\n", "pcd1cpos.txt", n);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(), "pcd1cpos.txt:line 1: expected a corner \"x y\", got 3 fields");
}

TEST(Jacquard, LinesAreDegreesClockwiseAndRoundTrip) {
  Result<std::vector<Grasp>> grasps = ParseJacquardGrasps("512.5;400;30;60.25;20\n512.5;400;30;60.25;40\n", "0_a_grasps.txt");
  ASSERT_TRUE(grasps) << grasps.error().ToString();
  ASSERT_EQ(grasps->size(), 2u);  // repeated rows for jaw sizes stay separate
  EXPECT_NEAR((*grasps)[0].angle_rad, M_PI / 6, 1e-15);
  EXPECT_EQ((*grasps)[0].opening, 60.25);
  EXPECT_EQ((*grasps)[1].jaw, 40);
  Result<std::vector<Grasp>> back = ParseJacquardGrasps(FormatJacquardGrasps(*grasps), "x");
  ASSERT_TRUE(back);
  EXPECT_NEAR((*back)[0].angle_rad, (*grasps)[0].angle_rad, 1e-12);
}

TEST(JacquardErrors, NamesTheLine) {
  Result<std::vector<Grasp>> bad = ParseJacquardGrasps("1;2;3;4;5\n1;2;3;4\n", "a_grasps.txt");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(), "a_grasps.txt:line 2: expected x;y;theta;opening;jaw, got 4 fields");
  bad = ParseJacquardGrasps("1;2;3;0;5\n", "a_grasps.txt");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(), "a_grasps.txt:line 1: opening and jaw must be positive, got 0 and 5");
  bad = ParseJacquardGrasps("1;nan;3;4;5\n", "a_grasps.txt");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(), "a_grasps.txt:line 1: not a finite number: 'nan'");
}

TEST(BoxList, TheGraspingLabLine) {
  Result<std::vector<BoxListEntry>> entries =
      ParseBoxList("009979.jpg Torch 304 81 360 180 Pill 411 182 464 257\n009980.jpg\n", "list.txt");
  ASSERT_TRUE(entries) << entries.error().ToString();
  ASSERT_EQ(entries->size(), 2u);
  EXPECT_EQ((*entries)[0].image, "009979.jpg");
  ASSERT_EQ((*entries)[0].boxes.size(), 2u);
  EXPECT_EQ((*entries)[0].boxes[1].first, "Pill");
  EXPECT_EQ((*entries)[0].boxes[1].second, (Box{411, 182, 464, 257}));
  EXPECT_TRUE((*entries)[1].boxes.empty());
}

TEST(BoxListErrors, NamesTheLine) {
  Result<std::vector<BoxListEntry>> bad = ParseBoxList("a.jpg Torch 1 2 3\n", "list.txt");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(),
            "list.txt:line 1: expected the image, then groups of class x1 y1 x2 y2; got 4 fields after the image");
  bad = ParseBoxList("a.jpg Torch 10 2 10 8\n", "list.txt");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(), "list.txt:line 1: box of 'Torch' has zero or negative size (10 2 10 8)");
  bad = ParseBoxList("a.jpg Torch 1 2 nan 8\n", "list.txt");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().ToString(), "list.txt:line 1: not a finite number: 'nan'");
}

// A grasp dataset: pcd-named images, grasps as objects (positive and negative) and on a box.
Dataset GraspDataset(const fs::path& dir) {
  Dataset dataset;
  dataset.categories = {{1, "positive", "", {}}, {2, "negative", "", {}}, {3, "mug", "", {}}};
  Sample a;
  a.image_path = "01/pcd0100r.png";
  a.width = 64;
  a.height = 48;
  for (const Grasp& g : {Grasp{20.5, 10.25, 12.5, 4.0 / 3, 0.4}, Grasp{30, 20, 8, 3, -1.2}}) {
    Object o;
    o.category_id = 1;
    o.geometry = g;
    a.objects.push_back(o);
  }
  Object negative;
  negative.category_id = 2;
  negative.geometry = Grasp{40, 30, 10, 2, 1.0};
  a.objects.push_back(negative);
  Sample b;
  b.image_path = "01/pcd0101r.png";
  b.width = 32;
  b.height = 24;
  Object mug;
  mug.category_id = 3;
  mug.geometry = Box{1, 2, 10, 12};
  mug.grasps = {Grasp{5, 7, 6, 2, 0.25}};
  b.objects.push_back(mug);
  dataset.samples = {a, b};
  testing::WriteTestImages(dataset, dir);
  return dataset;
}

TEST(CornellLayout, WriteThenReadKeepsEveryGrasp) {
  testing::TempDir dir;
  const Dataset dataset = GraspDataset(dir / "source");
  WriteOptions write;
  write.format = Format::kCornell;
  Report report;
  ASSERT_TRUE(Write(dataset, dir / "cornell", write, report)) << report.ToText();
  EXPECT_TRUE(fs::exists(dir / "cornell" / "pcd0100cneg.txt"));
  EXPECT_TRUE(fs::exists(dir / "cornell" / "pcd0101r.png"));
  EXPECT_EQ(report.CountOf("box objects not representable in Cornell: dropped (their grasps are written)"), 1);
  EXPECT_EQ(report.CountOf("grasps on objects written as Cornell positive rectangles"), 1);
  ASSERT_EQ(Detect(dir / "cornell").value_or(Format::kVoc), Format::kCornell);
  Result<Dataset> back = Read(dir / "cornell", {}, report);
  ASSERT_TRUE(back) << back.error().ToString();
  ASSERT_EQ(back->samples.size(), 2u);
  EXPECT_EQ(back->samples[0].image_path, "pcd0100r.png");
  EXPECT_EQ(back->samples[0].width, 64);
  ASSERT_EQ(back->samples[0].objects.size(), 3u);
  EXPECT_EQ(back->CategoryName(back->samples[0].objects[2].category_id), "negative");
  for (int i = 0; i < 3; ++i) {
    const Grasp& got = std::get<Grasp>(back->samples[0].objects[i].geometry);
    const Grasp& want = std::get<Grasp>(dataset.samples[0].objects[i].geometry);
    EXPECT_NEAR(got.cx, want.cx, 1e-9);
    EXPECT_NEAR(got.cy, want.cy, 1e-9);
    EXPECT_NEAR(got.opening, want.opening, 1e-9);
    EXPECT_NEAR(got.jaw, want.jaw, 1e-9);
    EXPECT_NEAR(got.angle_rad, want.angle_rad, 1e-9);
  }
  ASSERT_EQ(back->samples[1].objects.size(), 1u);
  EXPECT_NEAR(std::get<Grasp>(back->samples[1].objects[0].geometry).angle_rad, 0.25, 1e-9);
}

TEST(JacquardLayout, WriteThenReadKeepsThePositiveGrasps) {
  testing::TempDir dir;
  const Dataset dataset = GraspDataset(dir / "source");
  WriteOptions write;
  write.format = Format::kJacquard;
  Report report;
  ASSERT_TRUE(Write(dataset, dir / "jacquard", write, report)) << report.ToText();
  EXPECT_TRUE(fs::exists(dir / "jacquard" / "pcd0100r_grasps.txt"));
  EXPECT_TRUE(fs::exists(dir / "jacquard" / "pcd0100r_RGB.png"));
  EXPECT_EQ(report.CountOf("negative grasps dropped (Jacquard lists good grasps only)"), 1);
  ASSERT_EQ(Detect(dir / "jacquard").value_or(Format::kVoc), Format::kJacquard);
  Result<Dataset> back = Read(dir / "jacquard", {}, report);
  ASSERT_TRUE(back) << back.error().ToString();
  ASSERT_EQ(back->samples.size(), 2u);
  ASSERT_EQ(back->samples[0].objects.size(), 2u);
  EXPECT_EQ(back->CategoryName(back->samples[0].objects[0].category_id), "grasp");
  const Grasp& got = std::get<Grasp>(back->samples[0].objects[1].geometry);
  EXPECT_NEAR(got.angle_rad, -1.2, 1e-9);
  EXPECT_NEAR(got.opening, 8, 1e-12);
  EXPECT_EQ(back->samples[1].width, 32);
}

TEST(BoxListLayout, FolderWithOneListPerSplitRoundTrips) {
  testing::TempDir dir;
  Dataset dataset;
  dataset.categories = {{1, "Torch", "", {}}, {2, "Pill", "", {}}};
  for (const char* name : {"009979.jpg", "009980.jpg", "009981.jpg"}) {
    Sample s;
    s.image_path = name;
    s.width = 640;
    s.height = 480;
    dataset.samples.push_back(s);
  }
  dataset.samples[0].split = "train";
  dataset.samples[1].split = "val";
  Object torch;
  torch.category_id = 1;
  torch.geometry = Box{304, 81, 360, 180};
  Object pill;
  pill.category_id = 2;
  pill.geometry = Box{411.5, 182, 464, 257.25};
  dataset.samples[0].objects = {torch, pill};
  dataset.samples[2].objects = {pill};
  testing::WriteTestImages(dataset, dir / "source");
  WriteOptions write;
  write.format = Format::kBoxList;
  Report report;
  ASSERT_TRUE(Write(dataset, dir / "lists", write, report)) << report.ToText();
  EXPECT_EQ(testing::ReadText(dir / "lists" / "train.txt"), "009979.jpg Torch 304 81 360 180 Pill 411.5 182 464 257.25\n");
  EXPECT_EQ(testing::ReadText(dir / "lists" / "boxes.txt"), "009981.jpg Pill 411.5 182 464 257.25\n");
  ASSERT_EQ(Detect(dir / "lists").value_or(Format::kVoc), Format::kBoxList);
  Result<Dataset> back = Read(dir / "lists", {}, report);
  ASSERT_TRUE(back) << back.error().ToString();
  Dataset expected = dataset;
  expected.root = dir / "lists";
  expected.categories = {{1, "Pill", "", {}}, {2, "Torch", "", {}}};  // first seen: boxes.txt, train.txt, val.txt
  for (Sample& s : expected.samples) {
    s.channels = 3;
    for (Object& o : s.objects) o.category_id = o.category_id == 1 ? 2 : 1;
  }
  testing::ExpectIdenticalDatasets(testing::SortedByImagePath(*back), expected);
}

}  // namespace
}  // namespace graspkit::formats
