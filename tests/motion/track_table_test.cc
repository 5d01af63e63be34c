// SPDX-License-Identifier: MIT
#include "motion/track_table.h"

#include <gtest/gtest.h>

namespace graspkit::motion {
namespace {

TEST(TrackTable, ReadsTruthAndResults) {
  auto truth = ParseMot("2,1,10,20,30,40,1,1,0.5\n1,2,0,0,5,5,0,3,1\n\n", "gt.txt", MotRole::kTruth);
  ASSERT_TRUE(truth) << truth.error().ToString();
  ASSERT_EQ(truth->rows.size(), 2u);
  EXPECT_EQ(truth->frames, 2);
  EXPECT_EQ(truth->rows[0].frame, 1);  // sorted by frame
  EXPECT_EQ(truth->rows[0].score, 0);
  EXPECT_EQ(truth->rows[1].box, (Box{10, 20, 40, 60}));
  EXPECT_EQ(truth->rows[1].visibility, 0.5);
  EXPECT_EQ(truth->FrameRows(2), (std::pair<size_t, size_t>{1, 2}));
  auto det = ParseMot("1 -1 1.5 2 3 4 0.9\r\n", "det.txt", MotRole::kResults);  // blanks, CRLF, 7 columns
  ASSERT_TRUE(det) << det.error().ToString();
  EXPECT_EQ(det->rows[0].id, -1);
  EXPECT_EQ(det->rows[0].score, 0.9);
}

TEST(TrackTable, WritesWhatItReads) {
  auto tracks = ParseMot("1,3,10.25,20,30,40,0.75,-1,-1,-1\n2,3,11,20,30,40.125,1,-1,-1,-1\n", "r.txt", MotRole::kResults);
  ASSERT_TRUE(tracks);
  const std::string text = FormatMot(*tracks);
  EXPECT_EQ(text, "1,3,10.25,20,30,40,0.75,-1,-1,-1\n2,3,11,20,30,40.125,1,-1,-1,-1\n");
}

TEST(TrackTable, BadRowsNameTheLine) {
  auto check = [](const char* text, MotRole role, const char* message) {
    auto result = ParseMot(text, "x.txt", role);
    ASSERT_FALSE(result) << text;
    EXPECT_EQ(result.error().ToString(), message);
  };
  check("1,1,0,0,5\n", MotRole::kResults,
        "x.txt:line 1: expected at least 6 values (frame, id, left, top, width, height), got 5");
  check("1,1,0,0,5,5\n1,1,nan,0,5,5\n", MotRole::kResults, "x.txt:line 2: not a finite number: 'nan'");
  check("0,1,0,0,5,5\n", MotRole::kResults, "x.txt:line 1: frame must be a whole number from 1 to 10000000, got 0");
  // Found by fuzz/mot_text: a frame of 777777770 asked for 6 GB of index.
  check("\n\n\n777777770,000.000,565,460.,01,1\n", MotRole::kResults,
        "x.txt:line 4: frame must be a whole number from 1 to 10000000, got 777777770");
  check("1,1,0,0,-5,5\n", MotRole::kResults, "x.txt:line 1: negative box size -5 x 5");
  check("1,-1,0,0,5,5,1,1,1\n", MotRole::kTruth, "x.txt:line 1: a truth row needs an id, got -1");
  check("1,4,0,0,5,5\n2,4,0,0,5,5\n1,4,3,3,5,5\n", MotRole::kResults, "x.txt:line 3: id 4 appears twice in frame 1");
  check("1,x,0,0,5,5\n", MotRole::kResults, "x.txt:line 1: expected a number, got 'x'");
  // Found by fuzz/mot_text: a class beyond int was converted anyway (undefined behaviour).
  check("1,1,0,0,5,5,1,-1.66667e+59,1\n", MotRole::kTruth,
        "x.txt:line 1: class must be a whole number (-1 for none), got -1.66667e+59");
  check("1,1,0,0,5,5,1,2.5,1\n", MotRole::kTruth, "x.txt:line 1: class must be a whole number (-1 for none), got 2.5");
}

}  // namespace
}  // namespace graspkit::motion
