// SPDX-License-Identifier: MIT
#include "annotate/render.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "annotate/contact_sheet.h"
#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::annotate {
namespace {

Object With(Geometry g) {
  Object o;
  o.geometry = std::move(g);
  return o;
}

cv::Scalar At(const cv::Mat& image, double x, double y) {
  const cv::Vec3b v = image.at<cv::Vec3b>(static_cast<int>(std::floor(y)), static_cast<int>(std::floor(x)));
  return cv::Scalar(v[0], v[1], v[2]);
}

// The pixel holding continuous point (x, y) carries `colour`.
#define EXPECT_COLOUR_AT(image, x, y, colour) EXPECT_EQ(At(image, x, y), colour) << "at (" << (x) << ", " << (y) << ")"

RenderStyle Thin(RenderStyle::Line line = RenderStyle::Line::kSolid) {
  RenderStyle s;
  s.thickness = 2;
  s.line = line;
  return s;
}

TEST(ClassColour, FixedPerClassAndDistinctForTwentyClasses) {
  EXPECT_EQ(ClassColour(0), cv::Scalar(180, 119, 31));  // tab20 blue, as BGR
  EXPECT_EQ(ClassColour(20), ClassColour(0));
  for (int i = 0; i < 20; ++i)
    for (int j = i + 1; j < 20; ++j) EXPECT_NE(ClassColour(i), ClassColour(j)) << i << " " << j;
}

TEST(RenderObject, BoxEdgePixelsCarryTheClassColour) {
  cv::Mat image(100, 120, CV_8UC3, cv::Scalar(0, 0, 0));
  const cv::Scalar colour = ClassColour(3);
  RenderObject(image, With(Box{20, 30, 80, 70}), colour, Thin(), "");
  // Midpoints of the four edges: the pixels just inside the box's boundary.
  EXPECT_COLOUR_AT(image, 20.5, 50, colour);
  EXPECT_COLOUR_AT(image, 79.5, 50, colour);
  EXPECT_COLOUR_AT(image, 50, 30.5, colour);
  EXPECT_COLOUR_AT(image, 50, 69.5, colour);
  EXPECT_COLOUR_AT(image, 50, 50, cv::Scalar(0, 0, 0));  // not filled
  EXPECT_COLOUR_AT(image, 15, 50, cv::Scalar(0, 0, 0));
}

TEST(RenderObject, RotatedBoxOutlineAndHeadTick) {
  cv::Mat image(200, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  const cv::Scalar colour = ClassColour(1);
  const RotatedBox box{100, 100, 120, 40, 0.5};
  RenderObject(image, With(box), colour, Thin(), "");
  const auto c = Corners(box);
  for (int e = 0; e < 4; ++e) {
    const Point mid = (c[e] + c[(e + 1) % 4]) * 0.5;
    EXPECT_COLOUR_AT(image, mid.x, mid.y, colour);
  }
  // The tick leaves the head edge (p0 -> p1) outwards, away from the centre.
  const Point head = (c[0] + c[1]) * 0.5;
  const Point out = (head - Point(box.cx, box.cy)) * (1.0 / 20);  // unit normal (h/2 = 20)
  EXPECT_COLOUR_AT(image, head.x + 4 * out.x, head.y + 4 * out.y, colour);
  const Point tail = (c[2] + c[3]) * 0.5;
  EXPECT_COLOUR_AT(image, tail.x - 4 * out.x, tail.y - 4 * out.y, cv::Scalar(0, 0, 0));  // no tick there
}

TEST(RenderObject, PolygonVerticesAndMaskFill) {
  cv::Mat image(100, 100, CV_8UC3, cv::Scalar(0, 0, 0));
  const cv::Scalar colour = ClassColour(2);
  RenderObject(image, With(Polygon{{{{10, 10}, {60, 15}, {30, 50}, {12, 40}, {8, 25}}}}), colour, Thin(), "");
  EXPECT_COLOUR_AT(image, 35, 12.5, colour);   // on edge (10,10)-(60,15)
  EXPECT_COLOUR_AT(image, 45, 32.5, colour);   // on edge (60,15)-(30,50)

  cv::Mat pixels = cv::Mat::zeros(100, 100, CV_8U);
  cv::rectangle(pixels, cv::Rect(60, 60, 30, 30), 1, cv::FILLED);
  cv::Mat masked(100, 100, CV_8UC3, cv::Scalar(0, 0, 0));
  RenderStyle fill = Thin();
  fill.fill_alpha = 0.5;
  RenderObject(masked, With(rle::Encode(pixels)), colour, fill, "");
  const cv::Scalar half = colour * 0.5;
  const cv::Scalar inside = At(masked, 75, 75);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(inside[ch], half[ch], 1.0);  // translucent
  EXPECT_COLOUR_AT(masked, 60.5, 75, colour);                            // outline
  EXPECT_COLOUR_AT(masked, 50, 50, cv::Scalar(0, 0, 0));
}

TEST(RenderObject, GraspFingerPlatesAndDashedDetections) {
  cv::Mat image(100, 100, CV_8UC3, cv::Scalar(0, 0, 0));
  const cv::Scalar colour = ClassColour(4);
  Object o = With(Box{20, 40, 80, 60});
  o.grasps.push_back(Grasp{50, 50, 40, 10, 0});  // fingers at x = 30 and x = 70, closing along x
  RenderObject(image, o, colour, Thin(), "");
  EXPECT_COLOUR_AT(image, 30, 52, colour);
  EXPECT_COLOUR_AT(image, 70, 48, colour);
  EXPECT_COLOUR_AT(image, 40, 50, colour);  // the closing arrow through the centre

  cv::Mat dashed(100, 100, CV_8UC3, cv::Scalar(0, 0, 0));
  RenderObject(dashed, With(Box{10, 10, 90, 90}), colour, Thin(RenderStyle::Line::kDashed), "");
  int on = 0, off = 0;
  for (int x = 12; x < 88; ++x) (At(dashed, x + 0.5, 10.5) == colour ? on : off)++;
  EXPECT_GT(on, 30);
  EXPECT_GT(off, 10);  // gaps
}

TEST(RenderObject, LabelTagSitsAboveTheObject) {
  cv::Mat image(100, 200, CV_8UC3, cv::Scalar(0, 0, 0));
  Object o = With(Box{50, 50, 150, 90});
  o.track_id = 7;
  RenderObject(image, o, ClassColour(0), Thin(), "cup 0.93");
  EXPECT_COLOUR_AT(image, 51, 48, ClassColour(0));  // tag background just above the box corner
}

TEST(ContactSheet, TilesAndCaptions) {
  std::vector<cv::Mat> images;
  for (int i = 0; i < 5; ++i) images.emplace_back(60 + 10 * i, 80, CV_8UC3, ClassColour(i));
  const cv::Mat sheet = ContactSheet(images, {"a", "b", "c", "d", "e"}, 64);
  // 3 columns x 2 rows of (64 + 4) x (64 + 22 + 4) cells plus the outer gap.
  EXPECT_EQ(sheet.cols, 3 * 68 + 4);
  EXPECT_EQ(sheet.rows, 2 * 90 + 4);
  EXPECT_COLOUR_AT(sheet, 4 + 32, 4 + 32, ClassColour(0));
  EXPECT_COLOUR_AT(sheet, 4 + 68 + 32, 4 + 90 + 32, ClassColour(4));
}

}  // namespace
}  // namespace graspkit::annotate
