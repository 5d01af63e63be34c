// SPDX-License-Identifier: MIT
#include "core/geometry_ops.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/random.h"
#include "core/rle.h"

namespace graspkit {
namespace {

constexpr double kPi = std::numbers::pi;

void ExpectPoint(const Point& p, double x, double y, double tol = 1e-12) {
  EXPECT_NEAR(p.x, x, tol);
  EXPECT_NEAR(p.y, y, tol);
}

void ExpectBox(const RotatedBox& b, const RotatedBox& want, double tol = 1e-9) {
  EXPECT_NEAR(b.cx, want.cx, tol);
  EXPECT_NEAR(b.cy, want.cy, tol);
  EXPECT_NEAR(b.w, want.w, tol);
  EXPECT_NEAR(b.h, want.h, tol);
  EXPECT_NEAR(b.angle_rad, want.angle_rad, tol);
}

TEST(Corners, RotatedBoxAtZeroRunsClockwiseFromTopLeft) {
  const auto c = Corners(RotatedBox{10, 20, 4, 2, 0});
  ExpectPoint(c[0], 8, 19);
  ExpectPoint(c[1], 12, 19);
  ExpectPoint(c[2], 12, 21);
  ExpectPoint(c[3], 8, 21);
}

TEST(Corners, PositiveAngleTurnsTheWidthClockwiseOnScreen) {
  // At +90 degrees the w side points down (+y): clockwise on screen.
  const auto c = Corners(RotatedBox{0, 0, 4, 2, kPi / 2});
  ExpectPoint(c[0], 1, -2);
  ExpectPoint(c[1], 1, 2);
  ExpectPoint(c[2], -1, 2);
  ExpectPoint(c[3], -1, -2);
  // 30 degrees, by hand: p1 = R(30)(2, -1) = (2 cos + sin, 2 sin - cos).
  const auto d = Corners(RotatedBox{0, 0, 4, 2, kPi / 6});
  ExpectPoint(d[1], 2 * std::cos(kPi / 6) + 0.5, 1 - std::cos(kPi / 6));
}

TEST(Corners, GraspOpeningRunsAlongTheClosingDirection) {
  const auto c = Corners(Grasp{5, 5, 6, 2, kPi / 2});
  EXPECT_NEAR(cv::norm(c[1] - c[0]), 6, 1e-12);  // p0 -> p1: the opening, pointing +y
  ExpectPoint(c[1] - c[0], 0, 6);
  EXPECT_NEAR(cv::norm(c[2] - c[1]), 2, 1e-12);
}

TEST(Corners, BoxRunsClockwiseFromTopLeft) {
  const auto c = Corners(Box{1, 2, 3, 5});
  ExpectPoint(c[0], 1, 2);
  ExpectPoint(c[1], 3, 2);
  ExpectPoint(c[2], 3, 5);
  ExpectPoint(c[3], 1, 5);
}

TEST(BoundingBox, EveryGeometryKind) {
  EXPECT_EQ(BoundingBox(Geometry(Box{1, 2, 3, 4})), (Box{1, 2, 3, 4}));
  const Box r = BoundingBox(Geometry(RotatedBox{0, 0, 4, 2, kPi / 2}));
  EXPECT_NEAR(r.x0, -1, 1e-12);
  EXPECT_NEAR(r.y1, 2, 1e-12);
  EXPECT_EQ(BoundingBox(Geometry(Polygon{{{{1, 1}, {4, 2}}, {{0, 5}, {2, 3}}}})),
            (Box{0, 1, 4, 5}));
  EXPECT_EQ(BoundingBox(Geometry(Circle{{10, 10}, 3})), (Box{7, 7, 13, 13}));
  EXPECT_EQ(BoundingBox(Geometry(Polyline{{{3, 4}, {1, 9}}})), (Box{1, 4, 3, 9}));
  EXPECT_EQ(BoundingBox(Geometry(PointSet{{{3, 4}}, {}})), (Box{3, 4, 3, 4}));
  // Mask 4 high, 3 wide: pixels (col 1, rows 1-2) and (col 2, row 0).
  const Mask m{4, 3, {5, 2, 1, 1, 3}};
  EXPECT_EQ(BoundingBox(Geometry(m)), (Box{1, 0, 3, 3}));
  const Box g = BoundingBox(Geometry(Grasp{0, 0, 4, 2, 0}));
  EXPECT_EQ(g, (Box{-2, -1, 2, 1}));
}

TEST(BoundingBox, EmptyGeometryGivesZeroBox) {
  EXPECT_EQ(BoundingBox(Geometry(Polygon{})), Box{});
  EXPECT_EQ(BoundingBox(Geometry(Polygon{{{}}})), Box{});
  EXPECT_EQ(BoundingBox(Geometry(Mask{3, 3, {9}})), Box{});
  EXPECT_EQ(BoundingBox(std::vector<Point>{}), Box{});
}

TEST(Area, EveryGeometryKind) {
  EXPECT_DOUBLE_EQ(Area(Geometry(Box{0, 0, 3, 2})), 6);
  EXPECT_DOUBLE_EQ(Area(Geometry(RotatedBox{5, 5, 3, 2, 0.3})), 6);
  // Two rings, one listed anticlockwise: both count positively.
  const Polygon p{{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{10, 10}, {10, 11}, {11, 11}, {11, 10}}}};
  EXPECT_DOUBLE_EQ(Area(Geometry(p)), 5);
  EXPECT_DOUBLE_EQ(Area(Geometry(Mask{4, 3, {5, 2, 1, 1, 3}})), 3);
  EXPECT_DOUBLE_EQ(Area(Geometry(Circle{{0, 0}, 2})), 4 * kPi);
  EXPECT_DOUBLE_EQ(Area(Geometry(Grasp{0, 0, 5, 2, 1})), 10);
  EXPECT_DOUBLE_EQ(Area(Geometry(Polyline{{{0, 0}, {5, 5}}})), 0);
  EXPECT_DOUBLE_EQ(Area(Geometry(PointSet{{{0, 0}}, {}})), 0);
}

TEST(SignedArea, ClockwiseOnScreenIsPositive) {
  const std::vector<Point> cw{{0, 0}, {4, 0}, {4, 3}, {0, 3}};  // right, then down
  EXPECT_DOUBLE_EQ(SignedArea(cw), 12);
  std::vector<Point> ccw(cw.rbegin(), cw.rend());
  EXPECT_DOUBLE_EQ(SignedArea(ccw), -12);
  EXPECT_DOUBLE_EQ(SignedArea({{0, 0}, {1, 1}}), 0);
  // Far from the origin, precision holds.
  const std::vector<Point> far{{1e9, 1e9}, {1e9 + 0.5, 1e9}, {1e9 + 0.5, 1e9 + 0.25}};
  EXPECT_DOUBLE_EQ(SignedArea(far), 0.0625);
}

TEST(PolygonOf, BoxAndRotatedBoxKeepCornerOrder) {
  EXPECT_EQ(PolygonOf(Box{1, 2, 3, 5}).rings[0],
            (std::vector<Point>{{1, 2}, {3, 2}, {3, 5}, {1, 5}}));
  const RotatedBox r{3, 4, 5, 2, 0.4};
  const auto corners = Corners(r);
  const Polygon p = PolygonOf(r);
  ASSERT_EQ(p.rings.size(), 1u);
  EXPECT_EQ(p.rings[0], std::vector<Point>(corners.begin(), corners.end()));
  EXPECT_NEAR(Area(Geometry(p)), 10, 1e-12);
}

TEST(PolygonOf, CircleIsAnInscribedClockwiseRegularPolygon) {
  const Polygon p = PolygonOf(Circle{{10, 20}, 2}, 4);
  ASSERT_EQ(p.rings[0].size(), 4u);
  ExpectPoint(p.rings[0][0], 12, 20);
  ExpectPoint(p.rings[0][1], 10, 22);  // clockwise on screen: next vertex below
  EXPECT_NEAR(SignedArea(p.rings[0]), 8, 1e-12);
  const Polygon fine = PolygonOf(Circle{{0, 0}, 1}, 32);
  EXPECT_NEAR(Area(Geometry(fine)), 16 * std::sin(2 * kPi / 32), 1e-12);
  EXPECT_THROW(PolygonOf(Circle{{0, 0}, 1}, 2), InvalidArgument);
}

TEST(AllPoints, ConcatenatesRings) {
  const Polygon p{{{{0, 0}, {1, 0}}, {{5, 5}}}};
  EXPECT_EQ(AllPoints(p), (std::vector<Point>{{0, 0}, {1, 0}, {5, 5}}));
}

TEST(ConvexHull, DropsInteriorRepeatedAndCollinearPoints) {
  const std::vector<Point> pts{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 2}, {4, 0}, {0, 2}};
  const auto hull = ConvexHull(pts);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_GT(SignedArea(hull), 0);  // clockwise on screen
  EXPECT_DOUBLE_EQ(SignedArea(hull), 16);
  for (const Point& corner : std::vector<Point>{{0, 0}, {4, 0}, {4, 4}, {0, 4}}) {
    EXPECT_NE(std::find(hull.begin(), hull.end(), corner), hull.end());
  }
}

TEST(ConvexHull, DegenerateInputs) {
  EXPECT_TRUE(ConvexHull({}).empty());
  EXPECT_EQ(ConvexHull({{1, 1}, {1, 1}}).size(), 1u);
  EXPECT_EQ(ConvexHull({{0, 0}, {1, 1}, {2, 2}, {3, 3}}),
            (std::vector<Point>{{0, 0}, {3, 3}}));
}

TEST(MinAreaRect, RecoversARotatedRectangleFromItsCorners) {
  for (double angle : {0.0, 0.3, -1.2, 1.0, kPi / 4}) {
    const RotatedBox truth{50, 40, 30, 10, angle};
    const auto c = Corners(truth);
    std::vector<Point> pts(c.begin(), c.end());
    pts.push_back({50, 40});  // interior point
    ExpectBox(MinAreaRect(pts), truth);
  }
}

TEST(MinAreaRect, TallRectangleComesBackCanonical) {
  // An upright 2 wide, 6 tall rectangle: canonical is w = 6 along the vertical.
  const RotatedBox r = MinAreaRect(std::vector<Point>{{0, 0}, {2, 0}, {2, 6}, {0, 6}});
  ExpectBox(r, RotatedBox{1, 3, 6, 2, -kPi / 2});
}

TEST(MinAreaRect, DegenerateInputs) {
  EXPECT_EQ(MinAreaRect(std::vector<Point>{}), RotatedBox{});
  EXPECT_EQ(MinAreaRect(std::vector<Point>{{3, 4}}), (RotatedBox{3, 4, 0, 0, 0}));
  ExpectBox(MinAreaRect(std::vector<Point>{{0, 0}, {1, 1}, {3, 3}}),
            RotatedBox{1.5, 1.5, 3 * std::sqrt(2.0), 0, kPi / 4});
}

// The minimum over all hull edges, computed the slow way.
double BruteForceMinArea(const std::vector<Point>& points) {
  const auto hull = ConvexHull(points);
  double best = 1e300;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Point e = hull[(i + 1) % hull.size()] - hull[i];
    const Point u = e / cv::norm(e), v(-u.y, u.x);
    double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
    for (const Point& p : hull) {
      u0 = std::min(u0, p.dot(u));
      u1 = std::max(u1, p.dot(u));
      v0 = std::min(v0, p.dot(v));
      v1 = std::max(v1, p.dot(v));
    }
    best = std::min(best, (u1 - u0) * (v1 - v0));
  }
  return best;
}

TEST(MinAreaRect, MatchesBruteForceAndEnclosesEveryPoint) {
  RandomStream random(11, "min_area_rect");
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 3 + static_cast<int>(random.UniformInt(0, 40));
    std::vector<Point> pts;
    for (int i = 0; i < n; ++i) pts.push_back({random.Uniform() * 200, random.Uniform() * 80});
    const RotatedBox r = MinAreaRect(pts);
    EXPECT_GE(r.w, r.h);
    EXPECT_GE(r.angle_rad, -kPi / 2);
    EXPECT_LT(r.angle_rad, kPi / 2);
    EXPECT_NEAR(r.w * r.h, BruteForceMinArea(pts), 1e-9 * r.w * r.h);
    const Point u(std::cos(r.angle_rad), std::sin(r.angle_rad)), v(-u.y, u.x);
    for (const Point& p : pts) {
      const Point d = p - Point(r.cx, r.cy);
      EXPECT_LE(std::abs(d.dot(u)), r.w / 2 + 1e-9);
      EXPECT_LE(std::abs(d.dot(v)), r.h / 2 + 1e-9);
    }
    // OpenCV (float) agrees on the area.
    std::vector<cv::Point2f> f(pts.begin(), pts.end());
    const cv::RotatedRect cvr = cv::minAreaRect(f);
    EXPECT_NEAR(r.w * r.h, cvr.size.area(), 1e-3 * r.w * r.h);
  }
}

TEST(MinAreaRect, MaskEnclosesThePixelSquares) {
  // One pixel at column 2, row 3 of a 5 x 4 (h x w) mask.
  const Mask one{5, 4, {13, 1, 6}};
  ExpectBox(MinAreaRect(one), RotatedBox{2.5, 3.5, 1, 1, 0});
  // A diagonal staircase: pixels (0,0), (1,1), (2,2), (3,3) of a 4 x 4 mask.
  const Mask diagonal{4, 4, {0, 1, 4, 1, 4, 1, 4, 1}};
  // Hull (0,0) (1,0) (4,3) (4,4) (3,4) (0,1): 4 sqrt 2 along the diagonal, sqrt 2 across.
  ExpectBox(MinAreaRect(diagonal), RotatedBox{2, 2, 4 * std::sqrt(2.0), std::sqrt(2.0), kPi / 4});
  EXPECT_EQ(MinAreaRect(Mask{3, 3, {9}}), RotatedBox{});
}

TEST(WrapAngle, LandsInTheHalfOpenRange) {
  EXPECT_DOUBLE_EQ(WrapAngle(0, -kPi / 2, kPi), 0);
  EXPECT_DOUBLE_EQ(WrapAngle(kPi / 2, -kPi / 2, kPi), -kPi / 2);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi / 2, -kPi / 2, kPi), -kPi / 2);
  EXPECT_NEAR(WrapAngle(3 * kPi / 4, -kPi / 2, kPi), -kPi / 4, 1e-15);
  EXPECT_NEAR(WrapAngle(-7.5, 0, 2), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(WrapAngle(370, -180, 360), 10);
  const double w = WrapAngle(-1e-18, 0, kPi);  // rounds to the top: must come back as 0
  EXPECT_GE(w, 0);
  EXPECT_LT(w, kPi);
}

}  // namespace
}  // namespace graspkit
