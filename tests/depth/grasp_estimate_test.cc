// SPDX-License-Identifier: MIT
// Each class rule on a single rendered object with clean depth: the grasp lands on the
// analytic truth within a fraction of a millimetre, from above and from an oblique view.
#include "depth/grasp_estimate.h"

#include <gtest/gtest.h>

#include "depth/scene.h"
#include "depth/scene_render.h"

namespace graspkit::depth {
namespace {

struct View {
  SceneConfig config;
  Eigen::Isometry3d base_from_camera;
};

View MakeView(bool oblique) {
  View v;
  v.config = *ParseSceneConfig("", "(test)");
  if (oblique) v.config.position_m = {0.05, 0, 0.6}, v.config.target_m = {0.45, 0, 0}, v.config.image_up = {0, 0, 1};
  v.base_from_camera = v.config.BaseFromCamera();
  return v;
}

struct Outcome {
  GraspEstimate grasp;
  Eigen::Vector3d truth_camera;
  Eigen::Isometry3d base_from_camera;
};

Outcome Estimate(const SceneObject& object, bool oblique, const Eigen::Vector3d& toward_base = Eigen::Vector3d::Zero()) {
  const View v = MakeView(oblique);
  Scene scene;
  scene.objects.push_back(object);
  scene.objects[0].id = 1;
  const CameraRays rays(v.config.camera);
  const RenderedScene r = RenderScene(scene, v.config, rays, v.base_from_camera, cv::Mat(), 0);
  ObjectRegion region;
  cv::Mat objects = r.ids == 1;
  for (int row = 0; row < r.ids.rows; ++row)
    for (int col = 0; col < r.ids.cols; ++col)
      if (r.ids.at<uint16_t>(row, col) == 1) region.pixels.emplace_back(col, row);
  const TablePlane table = PlaneFromPose(v.base_from_camera, r.depth, rays, objects);
  RuleSet rules;
  const Eigen::Vector3d toward = v.base_from_camera.inverse() * toward_base;
  Outcome out;
  out.grasp = EstimateGrasp(r.depth, rays, region, table, object.rule, rules, toward);
  out.truth_camera = v.base_from_camera.inverse() * object.grasp;
  out.base_from_camera = v.base_from_camera;
  return out;
}

SolidShape Cylinder(double radius, double height) {
  SolidShape s;
  s.kind = SolidKind::kCylinder, s.radius = radius, s.height = height;
  return s;
}

double ErrorMm(const Outcome& o) { return (o.grasp.point - o.truth_camera).norm() * 1000; }

TEST(GraspEstimate, StandingCylinderTopCentre) {
  for (bool oblique : {false, true}) {
    const Outcome o = Estimate(PlaceObject(Cylinder(0.03, 0.15), false, {0.42, 0.05, 0}, 0.3, GraspRuleKind::kTop), oblique);
    ASSERT_TRUE(o.grasp.found) << o.grasp.why_not;
    EXPECT_LT(ErrorMm(o), 0.5) << (oblique ? "oblique" : "top-down");
    // The top is flat: normal along the table's, curvature near zero.
    const Eigen::Vector3d up = MakeView(oblique).base_from_camera.linear().transpose() * Eigen::Vector3d::UnitZ();
    EXPECT_GT(o.grasp.normal.dot(up), std::cos(0.5 * M_PI / 180));
    EXPECT_LT(o.grasp.curvature, 1e-4);
    EXPECT_NEAR(o.grasp.width_m, 0.06, 0.003);
  }
}

TEST(GraspEstimate, LyingCylinderTopLineMidpointAndClosingAcrossIt) {
  for (bool oblique : {false, true}) {
    const Outcome o = Estimate(PlaceObject(Cylinder(0.025, 0.18), true, {0.45, -0.03, 0}, 0.7, GraspRuleKind::kTop), oblique);
    ASSERT_TRUE(o.grasp.found) << o.grasp.why_not;
    // The crest's two ends are cut at pixel centres: up to a pixel (1.2 mm) each, halved.
    EXPECT_LT(ErrorMm(o), 0.75) << (oblique ? "oblique" : "top-down");
    EXPECT_NEAR(o.grasp.width_m, 0.05, 0.003);  // across the cylinder: its diameter
  }
}

TEST(GraspEstimate, BoxTopCentre) {
  SolidShape box;
  box.kind = SolidKind::kBox, box.length = 0.14, box.width = 0.08, box.height = 0.06;
  for (bool oblique : {false, true}) {
    const Outcome o = Estimate(PlaceObject(box, false, {0.4, 0.02, 0}, -0.4, GraspRuleKind::kTop), oblique);
    ASSERT_TRUE(o.grasp.found) << o.grasp.why_not;
    EXPECT_LT(ErrorMm(o), 0.5) << (oblique ? "oblique" : "top-down");
    EXPECT_NEAR(o.grasp.width_m, 0.08, 0.003);  // closes across the short side
  }
}

TEST(GraspEstimate, CupRimCentre) {
  SolidShape cup;
  cup.kind = SolidKind::kCup, cup.radius = 0.028, cup.radius_top = 0.04, cup.height = 0.1;
  for (bool oblique : {false, true}) {
    const Outcome o = Estimate(PlaceObject(cup, false, {0.45, 0, 0}, 0, GraspRuleKind::kTop), oblique);
    ASSERT_TRUE(o.grasp.found) << o.grasp.why_not;
    EXPECT_LT(ErrorMm(o), 0.5) << (oblique ? "oblique" : "top-down");
  }
}

TEST(GraspEstimate, MugHandleOuterQuarterOnEitherSide) {
  SolidShape mug;
  mug.kind = SolidKind::kMug, mug.radius = 0.04, mug.height = 0.095, mug.handle_length = 0.033,
  mug.handle_width = 0.014, mug.handle_bottom = 0.02, mug.handle_top = 0.08;
  for (double yaw : {0.2, 2.5, -1.9}) {
    const Outcome o = Estimate(PlaceObject(mug, false, {0.45, 0.0, 0}, yaw, GraspRuleKind::kHandle), false);
    ASSERT_TRUE(o.grasp.found) << o.grasp.why_not;
    // The handle's end is cut at pixel centres (a pixel is 1.2 mm here).
    EXPECT_LT(ErrorMm(o), 0.6) << "yaw " << yaw;
  }
}

TEST(GraspEstimate, BowlRimPointNearestTheBase) {
  SolidShape bowl;
  bowl.kind = SolidKind::kBowl, bowl.sphere_radius = 0.07, bowl.height = 0.055;
  for (bool oblique : {false, true}) {
    SceneObject o = PlaceObject(bowl, false, {0.48, 0.06, 0}, 0, GraspRuleKind::kRim);
    const Outcome out = Estimate(o, oblique);
    ASSERT_TRUE(out.grasp.found) << out.grasp.why_not;
    EXPECT_LT(ErrorMm(out), 0.5) << (oblique ? "oblique" : "top-down");
  }
}

TEST(GraspEstimate, NoDepthIsNotFoundWithTheReason) {
  const View v = MakeView(false);
  const CameraRays rays(v.config.camera);
  cv::Mat depth = cv::Mat::zeros(480, 640, CV_32F);
  ObjectRegion region;
  for (int c = 100; c < 120; ++c) region.pixels.emplace_back(c, 100);
  TablePlane table = PlaneFromPose(v.base_from_camera, depth, rays, cv::Mat());
  const GraspEstimate g = EstimateGrasp(depth, rays, region, table, GraspRuleKind::kTop, RuleSet(), Eigen::Vector3d::Zero());
  EXPECT_FALSE(g.found);
  EXPECT_NE(g.why_not.find("0 valid depth points"), std::string::npos) << g.why_not;
}

}  // namespace
}  // namespace graspkit::depth

