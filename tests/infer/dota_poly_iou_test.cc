// SPDX-License-Identifier: MIT
// DOTA_devkit's polyiou: exact on simple polygons, its own rule on bow ties.
#include "infer/dota_poly_iou.h"

#include <vector>

#include <gtest/gtest.h>

namespace graspkit::infer {
namespace {

std::vector<Point> Square(double x, double y, double s) {
  return {Point(x, y), Point(x + s, y), Point(x + s, y + s), Point(x, y + s)};
}

TEST(DotaPolygonIou, HalfOverlappingSquaresGiveOneThird) {
  EXPECT_NEAR(DotaPolygonIou(Square(0, 0, 2), Square(1, 0, 2)), 2.0 / 6.0, 1e-12);
}

TEST(DotaPolygonIou, VertexOrderAndOrientationDoNotMatter) {
  std::vector<Point> a = Square(10, 10, 4), b = {Point(12, 10), Point(12, 14), Point(16, 14), Point(16, 10)};
  EXPECT_NEAR(DotaPolygonIou(a, b), 8.0 / 24.0, 1e-12);
}

TEST(DotaPolygonIou, RotatedSquareInsideItsBox) {
  // A diamond inscribed in a 2x2 square covers half of it.
  std::vector<Point> diamond = {Point(1, 0), Point(2, 1), Point(1, 2), Point(0, 1)};
  EXPECT_NEAR(DotaPolygonIou(diamond, Square(0, 0, 2)), 0.5, 1e-12);
}

TEST(DotaPolygonIou, DisjointAndTouchingSquaresGiveZero) {
  EXPECT_NEAR(DotaPolygonIou(Square(0, 0, 1), Square(5, 5, 1)), 0.0, 1e-12);
  EXPECT_NEAR(DotaPolygonIou(Square(0, 0, 1), Square(1, 0, 1)), 0.0, 1e-12);
}

TEST(DotaPolygonIou, NonConvexPolygonIsExact) {
  // An L of three unit cells against the full 2x2 square: 3 / 4.
  std::vector<Point> l = {Point(0, 0), Point(2, 0), Point(2, 1), Point(1, 1), Point(1, 2), Point(0, 2)};
  EXPECT_NEAR(DotaPolygonIou(l, Square(0, 0, 2)), 0.75, 1e-12);
}

TEST(DotaPolygonIou, SelfIntersectingQuadrilateralFollowsDotaDevkit) {
  // Bow tie (0,0) (2,2) (2,0) (0,2): shoelace area 0, lobes of winding +1 and -1. Its
  // "IoU" with the left half square is 1 and with the right half -1/3, as polyiou says.
  std::vector<Point> bow_tie = {Point(0, 0), Point(2, 2), Point(2, 0), Point(0, 2)};
  std::vector<Point> left = {Point(0, 0), Point(1, 0), Point(1, 2), Point(0, 2)};
  std::vector<Point> right = {Point(1, 0), Point(2, 0), Point(2, 2), Point(1, 2)};
  EXPECT_NEAR(DotaPolygonIou(bow_tie, left), 1.0, 1e-9);
  EXPECT_NEAR(DotaPolygonIou(bow_tie, right), -1.0 / 3.0, 1e-9);
}

TEST(DotaBoxPrefilterIou, AddsOnePixel) {
  // Boxes half a pixel apart still overlap by the +1 convention; one pixel apart do not.
  EXPECT_GT(DotaBoxPrefilterIou(Box{0, 0, 1, 1}, Box{1.5, 0, 2.5, 1}), 0.0);
  EXPECT_EQ(DotaBoxPrefilterIou(Box{0, 0, 1, 1}, Box{2, 0, 3, 1}), 0.0);
}

}  // namespace
}  // namespace graspkit::infer
