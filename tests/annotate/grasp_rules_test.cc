// SPDX-License-Identifier: MIT
#include "annotate/grasp_rules.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::annotate {
namespace {

constexpr double kPi = 3.14159265358979323846;

GraspRuleOptions Rule(GraspRule rule, double max_opening = 0, double clearance = 0) {
  GraspRuleOptions o;
  o.rule = rule;
  o.max_opening_px = max_opening;
  o.clearance_px = clearance;
  return o;
}

void ExpectGrasp(const GraspOutcome& outcome, double cx, double cy, double opening, double angle_rad) {
  ASSERT_TRUE(outcome.grasp.has_value());
  EXPECT_NEAR(outcome.grasp->cx, cx, 1e-9);
  EXPECT_NEAR(outcome.grasp->cy, cy, 1e-9);
  EXPECT_NEAR(outcome.grasp->opening, opening, 1e-9);
  EXPECT_NEAR(outcome.grasp->angle_rad, angle_rad, 1e-9);
}

TEST(GraspRules, NarrowSideOfAnUprightBoxClosesVertically) {
  // 100 x 40 box: the fingers close along y (angle pi/2, kept as -pi/2), 40 px + 4 clearance.
  auto outcome = DeriveGrasp(Box{10, 20, 110, 60}, Rule(GraspRule::kNarrowSide, 0, 4));
  ExpectGrasp(outcome, 60, 40, 44, -kPi / 2);
  EXPECT_DOUBLE_EQ(outcome.grasp->jaw, 10);
  EXPECT_DOUBLE_EQ(outcome.needed_opening_px, 40);
  EXPECT_FALSE(outcome.ambiguous_axis);
}

TEST(GraspRules, NarrowSideOfARotatedBox) {
  ExpectGrasp(DeriveGrasp(RotatedBox{50, 50, 80, 20, 0.3}, Rule(GraspRule::kNarrowSide)), 50, 50, 20, 0.3 - kPi / 2);
  // A tall box given with w < h: the narrow side is along x.
  ExpectGrasp(DeriveGrasp(RotatedBox{50, 50, 20, 80, 0}, Rule(GraspRule::kNarrowSide)), 50, 50, 20, 0);
}

TEST(GraspRules, TooWideForTheGripperGetsNoGrasp) {
  auto outcome = DeriveGrasp(Box{0, 0, 100, 40}, Rule(GraspRule::kNarrowSide, 42, 4));
  EXPECT_FALSE(outcome.grasp);
  EXPECT_EQ(outcome.skip, GraspSkip::kTooWide);
  EXPECT_TRUE(DeriveGrasp(Box{0, 0, 100, 40}, Rule(GraspRule::kNarrowSide, 44, 4)).grasp);
}

TEST(GraspRules, PrincipalAxesOfARectangleAgreeWithItsNarrowSide) {
  const Polygon rectangle = PolygonOf(RotatedBox{50, 50, 80, 20, 0.3});
  auto outcome = DeriveGrasp(rectangle, Rule(GraspRule::kPrincipalAxes));
  ASSERT_TRUE(outcome.grasp);
  EXPECT_NEAR(outcome.grasp->cx, 50, 1e-9);
  EXPECT_NEAR(outcome.grasp->cy, 50, 1e-9);
  EXPECT_NEAR(outcome.grasp->opening, 20, 1e-9);
  EXPECT_NEAR(outcome.grasp->angle_rad, 0.3 - kPi / 2, 1e-9);
}

TEST(GraspRules, PrincipalAxesCentreSitsMidwayAcrossTheObject) {
  // Isosceles triangle, base 40 along x, height 10: centroid y = 10/3, but the fingers
  // must straddle y in [0, 10], so the grasp centre is at y = 5.
  const Polygon triangle{{{{0, 0}, {40, 0}, {20, 10}}}};
  auto outcome = DeriveGrasp(triangle, Rule(GraspRule::kPrincipalAxes));
  ExpectGrasp(outcome, 20, 5, 10, -kPi / 2);
}

TEST(GraspRules, PrincipalAxesOfAMaskUsePixelSquares) {
  cv::Mat pixels = cv::Mat::zeros(30, 60, CV_8U);
  cv::rectangle(pixels, cv::Rect(10, 5, 30, 10), 1, cv::FILLED);  // x in [10, 40), y in [5, 15)
  auto outcome = DeriveGrasp(rle::Encode(pixels), Rule(GraspRule::kPrincipalAxes));
  ExpectGrasp(outcome, 25, 10, 10, -kPi / 2);
  auto narrow = DeriveGrasp(rle::Encode(pixels), Rule(GraspRule::kNarrowSide));
  ExpectGrasp(narrow, 25, 10, 10, -kPi / 2);
}

TEST(GraspRules, RoundAndSquareObjectsAreFlaggedAmbiguous) {
  auto circle = DeriveGrasp(Circle{{30, 40}, 15}, Rule(GraspRule::kPrincipalAxes));
  ExpectGrasp(circle, 30, 40, 30, 0);
  EXPECT_TRUE(circle.ambiguous_axis);
  EXPECT_TRUE(DeriveGrasp(Box{0, 0, 20, 20}, Rule(GraspRule::kNarrowSide)).ambiguous_axis);
  EXPECT_TRUE(DeriveGrasp(Box{0, 0, 20, 20}, Rule(GraspRule::kPrincipalAxes)).ambiguous_axis);
  EXPECT_FALSE(DeriveGrasp(Box{0, 0, 30, 20}, Rule(GraspRule::kPrincipalAxes)).ambiguous_axis);
}

TEST(GraspRules, GeometryWithoutExtentIsUnsupported) {
  EXPECT_EQ(DeriveGrasp(Grasp{1, 2, 3, 4, 0}, Rule(GraspRule::kNarrowSide)).skip, GraspSkip::kUnsupported);
  EXPECT_EQ(DeriveGrasp(Polygon{}, Rule(GraspRule::kPrincipalAxes)).skip, GraspSkip::kUnsupported);
}

TEST(GraspRules, DeriveGraspsCountsEveryOutcome) {
  Dataset d;
  const int id = d.AddCategory("cup");
  Sample s;
  s.image_path = "a.jpg";
  auto add = [&](Geometry g) {
    Object o;
    o.category_id = id;
    o.geometry = g;
    s.objects.push_back(o);
  };
  add(Box{0, 0, 100, 30});       // grasp
  add(Box{0, 0, 200, 100});      // too wide
  add(Grasp{5, 5, 10, 4, 0});    // unsupported
  add(Box{0, 0, 20, 20});        // grasp, ambiguous
  s.objects[0].grasps.push_back(Grasp{1, 1, 1, 1, 0});  // kept
  d.samples.push_back(s);
  Report report;
  DeriveGrasps(d, Rule(GraspRule::kNarrowSide, 50), report);
  EXPECT_EQ(d.samples[0].objects[0].grasps, (std::vector<Grasp>{Grasp{1, 1, 1, 1, 0}}));
  EXPECT_TRUE(d.samples[0].objects[1].grasps.empty());
  EXPECT_EQ(d.samples[0].objects[3].grasps.size(), 1u);
  EXPECT_EQ(report.ToText(),
            "1 grasps derived (narrow-side)\n"
            "1 grasps on objects with no clear long axis (angle arbitrary)\n"
            "1 objects kept their existing grasps\n"
            "1 objects wider than the gripper's maximum opening (50 px): no grasp\n"
            "1 objects without extent to grasp (empty shapes, grasps): no grasp\n");

  GraspRuleOptions replace = Rule(GraspRule::kNarrowSide, 50);
  replace.replace_existing = true;
  Report second;
  DeriveGrasps(d, replace, second);
  ASSERT_EQ(d.samples[0].objects[0].grasps.size(), 1u);
  EXPECT_DOUBLE_EQ(d.samples[0].objects[0].grasps[0].opening, 30);
}

TEST(GraspRuleOptions, ValidateNamesFieldValueAndRule) {
  GraspRuleOptions o;
  o.max_opening_px = -1;
  EXPECT_EQ(o.Validate().error().message, "grasp options: max_opening_px = -1 must be >= 0 (0 = no limit)");
  o = GraspRuleOptions{};
  o.jaw_px = 0;
  EXPECT_EQ(o.Validate().error().message, "grasp options: jaw_px = 0 must be > 0");
  o = GraspRuleOptions{};
  o.clearance_px = std::nan("");
  EXPECT_EQ(o.Validate().error().message, "grasp options: clearance_px = nan must be >= 0");
  EXPECT_EQ(ParseGraspRule("pinch").error().message, "unknown grasp rule 'pinch' (known: narrow-side, principal-axes)");
  EXPECT_EQ(*ParseGraspRule("principal-axes"), GraspRule::kPrincipalAxes);
}

}  // namespace
}  // namespace graspkit::annotate
