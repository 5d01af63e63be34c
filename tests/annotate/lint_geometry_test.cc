// SPDX-License-Identifier: MIT
#include "annotate/lint_geometry.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/rle.h"

namespace graspkit::annotate {
namespace {

Object With(Geometry g) {
  Object o;
  o.geometry = std::move(g);
  return o;
}

ShapeContext Image(int w, int h, bool dota = false) {
  ShapeContext c;
  c.width = w;
  c.height = h;
  c.clockwise_quadrilaterals = dota;
  return c;
}

// "code: message" of every finding, in order.
std::vector<std::string> Check(const Object& o, const ShapeContext& c) {
  std::vector<Finding> found;
  CheckObject(o, c, Place{"a.xml", "object[1]"}, found);
  std::vector<std::string> out;
  for (const Finding& f : found) {
    EXPECT_EQ(f.file, "a.xml");
    out.push_back(f.code + ": " + f.message + (f.where == "object[1]" ? "" : " @" + f.where));
  }
  return out;
}

using Lines = std::vector<std::string>;

TEST(LintGeometry, CleanShapesHaveNoFindings) {
  const ShapeContext c = Image(640, 480);
  EXPECT_EQ(Check(With(Box{0, 0, 640, 480}), c), Lines{});
  EXPECT_EQ(Check(With(RotatedBox{100, 100, 50, 20, 0.3}), c), Lines{});
  EXPECT_EQ(Check(With(Polygon{{{{10, 10}, {50, 10}, {30, 40}}}}), c), Lines{});
  EXPECT_EQ(Check(With(Circle{{30, 30}, 5}), c), Lines{});
}

TEST(LintGeometry, BoxProblems) {
  const ShapeContext c = Image(640, 480);
  EXPECT_EQ(Check(With(Box{12, 30, 12, 50}), c), Lines{"degenerate-shape: box has no area (0 x 20 px: x0 12, y0 30, x1 12, y1 50)"});
  EXPECT_EQ(Check(With(Box{-3, 10, 652.5, 50}), c),
            Lines{"outside-image: box extends beyond the image: 3 px past the left edge (x = -3), 12.5 px past the right "
                  "edge (x = 652.5, width 640)"});
  EXPECT_EQ(Check(With(Box{std::nan(""), 10, 20, 50}), c), Lines{"not-finite: box has a non-finite number: x0 = nan"});
  EXPECT_EQ(Check(With(Box{0, 0, 700, 500}), ShapeContext{}), Lines{});  // no image size: no outside check
}

TEST(LintGeometry, RotatedBoxPolygonAndGraspProblems) {
  const ShapeContext c = Image(100, 100, /*dota=*/true);
  EXPECT_EQ(Check(With(RotatedBox{50, 50, 30, 0.5, 0}), c),
            Lines{"thin-rotated-box: rotated box has a side below one pixel (30 x 0.5 px)"});
  EXPECT_EQ(Check(With(RotatedBox{50, 50, 10, 30, 0}), c),
            Lines{"angle-not-normalised: rotated box is not canonical (w 10, h 30, angle 0 rad; expected w >= h and angle "
                  "in [-pi/2, pi/2))"});
  EXPECT_EQ(Check(With(Polygon{{{{10, 10}, {20, 10}}}}), c), Lines{"too-few-points: polygon has 2 distinct points (at least 3 needed)"});
  EXPECT_EQ(Check(With(Polygon{{{{10, 10}, {20, 10}, {20, 10}, {15, 20}}}}), c),
            Lines{"repeated-vertex: polygon repeats vertex 3 at (20, 10)"});
  EXPECT_EQ(Check(With(Polygon{{{{10, 10}, {20, 20}, {30, 30}}}}), c),
            Lines{"degenerate-shape: polygon has no area (its vertices are collinear)"});
  EXPECT_EQ(Check(With(Polygon{{{{10, 10}, {30, 30}, {30, 10}, {10, 30}}}}), c),
            Lines{"self-intersecting: polygon crosses itself (edges 1 and 3 meet)"});
  // Counter-clockwise on screen: top-left, bottom-left, bottom-right, top-right.
  EXPECT_EQ(Check(With(Polygon{{{{10, 10}, {10, 30}, {30, 30}, {30, 10}}}}), c),
            Lines{"counter-clockwise: polygon runs counter-clockwise; DOTA lists the vertices clockwise from the head"});
  Object grasped = With(Box{10, 10, 30, 30});
  grasped.grasps = {Grasp{20, 20, 10, 0, 0}, Grasp{200, 20, 10, 5, 0}};
  EXPECT_EQ(Check(grasped, c), (Lines{"degenerate-shape: grasp has no area (opening 10, jaw 0) @object[1] grasp[1]",
                                      "outside-image: grasp centre (200, 20) lies outside the 100x100 image @object[1] grasp[2]"}));
}

TEST(LintGeometry, MaskProblems) {
  cv::Mat pixels = cv::Mat::zeros(60, 80, CV_8U);
  cv::rectangle(pixels, cv::Rect(60, 10, 20, 10), 1, cv::FILLED);  // x 60..79, 10 columns beyond a 70-wide image
  EXPECT_EQ(Check(With(rle::Encode(pixels)), Image(70, 60)),
            Lines{"outside-image: mask is 80x60 px but the image is 70x60 (100 mask pixels outside the image)"});
  EXPECT_EQ(Check(With(rle::Encode(cv::Mat::zeros(60, 70, CV_8U))), Image(70, 60)), Lines{"degenerate-shape: mask has no pixels"});
}

TEST(LintGeometry, RepairsAndWhatTheyChanged) {
  const ShapeContext c = Image(100, 100, /*dota=*/true);
  std::vector<std::string> changes;
  Object box = With(Box{-5, 10, 120, 50});
  ASSERT_TRUE(RepairObject(box, c, changes));
  EXPECT_EQ(std::get<Box>(box.geometry), (Box{0, 10, 100, 50}));
  EXPECT_EQ(changes, Lines{"clipped the box to the image: it reached 5 px past the left edge (x = -5), 20 px past the right "
                           "edge (x = 120, width 100)"});

  changes.clear();
  Object quad = With(Polygon{{{{10, 10}, {10, 30}, {30, 30}, {30, 30}, {30, 10}}}});
  ASSERT_TRUE(RepairObject(quad, c, changes));
  EXPECT_EQ(std::get<Polygon>(quad.geometry).rings[0], (std::vector<Point>{{10, 10}, {30, 10}, {30, 30}, {10, 30}}));
  EXPECT_EQ(changes, (Lines{"removed 1 repeated vertices of ring 1",
                            "reordered the quadrilateral's vertices clockwise (head vertex kept first)"}));

  changes.clear();
  Object triangle = With(Polygon{{{{50, 50}, {150, 50}, {50, 90}}}});
  ASSERT_TRUE(RepairObject(triangle, c, changes));
  EXPECT_EQ(std::get<Polygon>(triangle.geometry).rings[0], (std::vector<Point>{{50, 50}, {100, 50}, {100, 70}, {50, 90}}));

  changes.clear();
  Object thin = With(RotatedBox{50, 50, 30, 0.5, 0});
  EXPECT_FALSE(RepairObject(thin, c, changes));
  Object tall = With(RotatedBox{50, 50, 10, 30, 0});
  ASSERT_TRUE(RepairObject(tall, c, changes));
  EXPECT_EQ(std::get<RotatedBox>(tall.geometry).w, 30);

  // After repair, the checks have nothing left to say.
  for (Object* o : {&box, &quad, &triangle, &tall}) EXPECT_EQ(Check(*o, c), Lines{});
}

TEST(RingSelfIntersects, BowTieYesSquareNo) {
  EXPECT_TRUE(RingSelfIntersects({{0, 0}, {10, 10}, {10, 0}, {0, 10}}));
  EXPECT_FALSE(RingSelfIntersects({{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  EXPECT_FALSE(RingSelfIntersects({{0, 0}, {10, 0}, {5, 8}}));
}

}  // namespace
}  // namespace graspkit::annotate
