// SPDX-License-Identifier: MIT
// How each geometry kind of an Object follows one matrix (augment/warp.h).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "augment/warp.h"
#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::augment {
namespace {

constexpr double kPi = std::numbers::pi;
const cv::Size kCanvas(200, 100);

Object Labelled(Geometry geometry) {
  Object o;
  o.geometry = std::move(geometry);
  return o;
}

WarpedObject Move(const Object& object, const Homography& h, BoxRule rule = BoxRule::kCorners) {
  Report report;
  return WarpObject(object, Warp::Make(h, kCanvas), ObjectWarpOptions{rule}, report);
}

TEST(WarpObject, GraspTurnsWithTheObjectAndKeepsItsSize) {
  const Grasp g{100, 50, 30, 10, 0.2};
  const Grasp turned = WarpGrasp(g, Rotation(0.3, {100, 50}));
  EXPECT_NEAR(turned.cx, 100, 1e-9);
  EXPECT_NEAR(turned.angle_rad, 0.5, 1e-9);
  EXPECT_NEAR(turned.opening, 30, 1e-9);
  EXPECT_NEAR(turned.jaw, 10, 1e-9);
  // Past +90 degrees the 180-degree symmetry wraps the angle back into [-pi/2, pi/2).
  EXPECT_NEAR(WarpGrasp(g, Rotation(1.5, {100, 50})).angle_rad, 0.2 + 1.5 - kPi, 1e-9);
}

TEST(WarpObject, GraspMirrorsUnderFlipAndScalesWithTheImage) {
  const Grasp g{40, 30, 30, 10, 0.2};
  const Grasp mirrored = WarpGrasp(g, HorizontalFlip(200));
  EXPECT_NEAR(mirrored.cx, 160, 1e-9);
  EXPECT_NEAR(mirrored.cy, 30, 1e-9);
  EXPECT_NEAR(mirrored.angle_rad, -0.2, 1e-9);
  const Grasp doubled = WarpGrasp(g, Scaling(2, 2, {0, 0}));
  EXPECT_NEAR(doubled.opening, 60, 1e-9);
  EXPECT_NEAR(doubled.jaw, 20, 1e-9);
  EXPECT_NEAR(doubled.angle_rad, 0.2, 1e-9);
}

TEST(WarpObject, DotaQuadrilateralStaysClockwiseAndHeadFirstUnderFlip) {
  // DOTA: clockwise on screen, head edge p0 -> p1 first.
  const std::vector<Point> quad = {{20, 20}, {80, 25}, {75, 60}, {15, 55}};
  ASSERT_GT(SignedArea(quad), 0);
  const WarpedObject out = Move(Labelled(Polygon{{quad}}), HorizontalFlip(200));
  const auto& ring = std::get<Polygon>(out.object.geometry).rings.at(0);
  ASSERT_EQ(ring.size(), 4u);
  EXPECT_GT(SignedArea(ring), 0);
  // The head edge is the mirrored p0 p1, walked clockwise: p1' then p0'.
  EXPECT_EQ(ring[0], Point(120, 25));
  EXPECT_EQ(ring[1], Point(180, 20));
  EXPECT_EQ(ring[2], Point(185, 55));
  EXPECT_EQ(ring[3], Point(125, 60));
  EXPECT_EQ(out.visibility, 1.0);
}

TEST(WarpObject, RotatedBoxMirrorsItsAngle) {
  const WarpedObject out = Move(Labelled(RotatedBox{50, 50, 40, 20, 0.3}), HorizontalFlip(200));
  const RotatedBox& box = std::get<RotatedBox>(out.object.geometry);
  EXPECT_NEAR(box.cx, 150, 1e-9);
  EXPECT_NEAR(box.w, 40, 1e-9);
  EXPECT_NEAR(box.h, 20, 1e-9);
  EXPECT_NEAR(box.angle_rad, -0.3, 1e-9);
}

TEST(WarpObject, RotatedBoxUnderShearBecomesItsExactQuadrilateral) {
  Report report;
  const RotatedBox box{100, 50, 40, 20, 0.3};
  const Homography shear = Shear(0.2, 0, {100, 50});
  const WarpedObject out = WarpObject(Labelled(box), Warp::Make(shear, kCanvas), {}, report);
  const auto& ring = std::get<Polygon>(out.object.geometry).rings.at(0);
  const auto corners = Corners(box);
  ASSERT_EQ(ring.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(ring[i].x, Apply(shear, corners[i]).x, 1e-9);
    EXPECT_NEAR(ring[i].y, Apply(shear, corners[i]).y, 1e-9);
  }
  EXPECT_EQ(report.CountOf("rotated boxes became quadrilaterals (shear, perspective or uneven scale)"), 1);
}

TEST(WarpObject, PlainBoxFollowsCornersOrInscribedEllipse) {
  const Object square = Labelled(Box{80, 30, 120, 70});
  const Homography turn = Rotation(kPi / 4, {100, 50});
  const Box corners = std::get<Box>(Move(square, turn, BoxRule::kCorners).object.geometry);
  const Box ellipse = std::get<Box>(Move(square, turn, BoxRule::kEllipse).object.geometry);
  EXPECT_NEAR(corners.Width(), 40 * std::sqrt(2.0), 1e-9);  // the enlargement problem
  EXPECT_NEAR(ellipse.Width(), 40, 1e-9);                   // a circle turns into itself
  EXPECT_NEAR(ellipse.x0, 80, 1e-9);
}

TEST(WarpObject, KeypointsLeavingTheImageBecomeUnlabelled) {
  Object o = Labelled(Box{10, 10, 50, 50});
  o.keypoints = PointSet{{{20, 20}, {5, 40}, {0, 0}}, {2, 1, 0}};
  const WarpedObject out = Move(o, Translation(-10, 0));
  ASSERT_TRUE(out.object.keypoints);
  EXPECT_EQ(out.object.keypoints->points[0], Point(10, 20));
  EXPECT_EQ(out.object.keypoints->visibility, (std::vector<int>{2, 0, 0}));
  EXPECT_EQ(out.object.keypoints->points[1], Point(0, 0));
}

TEST(WarpObject, StoredBoxAndAreaAreRederivedFromTheNewGeometry) {
  Object o = Labelled(Polygon{{{{10, 10}, {60, 10}, {60, 40}, {10, 40}}}});
  o.bbox = Box{10, 10, 60, 40};
  o.area = 1500;
  const WarpedObject out = Move(o, Scaling(2, 2, {0, 0}));
  EXPECT_EQ(*out.object.bbox, (Box{20, 20, 120, 80}));
  EXPECT_DOUBLE_EQ(*out.object.area, 6000);
}

TEST(WarpObject, VisibilityIsTheShareOfAreaKept) {
  const WarpedObject polygon = Move(Labelled(Polygon{{{{180, 10}, {220, 10}, {220, 30}, {180, 30}}}}), Identity());
  EXPECT_NEAR(polygon.visibility, 0.5, 1e-12);
  EXPECT_EQ(std::get<Polygon>(polygon.object.geometry).rings.at(0).size(), 4u);

  cv::Mat bits = cv::Mat::zeros(kCanvas, CV_8U);
  bits(cv::Rect(10, 10, 40, 20)).setTo(1);
  const WarpedObject mask = Move(Labelled(rle::Encode(bits)), Translation(-30, 0));
  EXPECT_DOUBLE_EQ(mask.visibility, 0.5);  // 20 of 40 columns stay
  EXPECT_EQ(rle::Area(std::get<Mask>(mask.object.geometry)), 400);

  const WarpedObject gone = Move(Labelled(Box{10, 10, 20, 20}), Translation(-50, 0));
  EXPECT_EQ(gone.visibility, 0.0);
}

TEST(WarpObject, CutPolylineKeepsItsLongestPiece) {
  Report report;
  // In, out across the right border, back in.
  const Polyline line{{{150, 20}, {250, 20}, {250, 60}, {170, 60}}};
  const WarpedObject out = WarpObject(Labelled(line), Warp::Make(Identity(), kCanvas), {}, report);
  const auto& points = std::get<Polyline>(out.object.geometry).points;
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0], Point(150, 20));
  EXPECT_EQ(points[1], Point(200, 20));
  EXPECT_NEAR(out.visibility, 80.0 / 220.0, 1e-12);
  EXPECT_EQ(report.CountOf("polylines cut into pieces (longest kept)"), 1);
}

TEST(WarpObject, CircleStaysACircleUnderSimilaritiesOnly) {
  const Object c = Labelled(Circle{{100, 50}, 20});
  const WarpedObject turned = Move(c, Rotation(0.7, {100, 50}) * Scaling(1.5, 1.5, {100, 50}));
  ASSERT_EQ(KindOf(turned.object.geometry), GeometryKind::kCircle);
  EXPECT_NEAR(std::get<Circle>(turned.object.geometry).radius, 30, 1e-9);
  const WarpedObject sheared = Move(c, Shear(0.3, 0, {100, 50}));
  EXPECT_EQ(KindOf(sheared.object.geometry), GeometryKind::kPolygon);
}

TEST(WarpObject, GraspsWhoseCentreLeavesAreDroppedAndCounted) {
  Report report;
  Object o = Labelled(Box{0, 0, 100, 100});
  o.grasps = {Grasp{20, 50, 10, 4, 0}, Grasp{190, 50, 10, 4, 0}};
  const WarpedObject out = WarpObject(o, Warp::Make(Translation(20, 0), kCanvas), {}, report);
  ASSERT_EQ(out.object.grasps.size(), 1u);
  EXPECT_NEAR(out.object.grasps[0].cx, 40, 1e-12);
  EXPECT_EQ(report.CountOf("grasps dropped (centre left the image)"), 1);
}

}  // namespace
}  // namespace graspkit::augment
