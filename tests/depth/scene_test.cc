// SPDX-License-Identifier: MIT
#include "depth/scene.h"

#include <gtest/gtest.h>

#include "core/random.h"
#include "depth/depth_noise.h"
#include "depth/scene_config.h"
#include "depth/scene_render.h"
#include "depth/solids.h"

namespace graspkit::depth {
namespace {

TEST(Solids, RaysHitEachSolidWhereItsSurfaceIs) {
  SolidShape cylinder;
  cylinder.kind = SolidKind::kCylinder, cylinder.radius = 0.03, cylinder.height = 0.1;
  auto top = IntersectSolid(cylinder, {0.01, 0, 1}, {0, 0, -1}, 0);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->t, 0.95, 1e-12);
  EXPECT_NEAR(top->normal.z(), 1, 1e-12);
  auto side = IntersectSolid(cylinder, {1, 0, 0}, {-1, 0, 0}, 0);
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->t, 0.97, 1e-12);
  EXPECT_FALSE(IntersectSolid(cylinder, {0.05, 0, 1}, {0, 0, -1}, 0));

  SolidShape bowl;
  bowl.kind = SolidKind::kBowl, bowl.sphere_radius = 0.07, bowl.height = 0.07;
  auto inside = IntersectSolid(bowl, {0, 0, 1}, {0, 0, -1}, 0);  // down the axis: the bottom
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->t, 1.0, 1e-12);

  SolidShape cup;
  cup.kind = SolidKind::kCup, cup.radius = 0.03, cup.radius_top = 0.04, cup.height = 0.1;
  auto wall = IntersectSolid(cup, {0, 0, 0.05}, {1, 0, 0}, 0);  // from inside out, at half height
  ASSERT_TRUE(wall);
  EXPECT_NEAR(wall->t, 0.035, 1e-12);
}

TEST(Scene, SameSeedSameSceneAndStackedObjectsRestOnBoxes) {
  SceneConfig config = *ParseSceneConfig("seed: 3\nstack_p: 1\nobjects: [5, 6]\n", "(test)");
  int stacked = 0;
  for (int i = 0; i < 20; ++i) {
    const std::string name = std::to_string(i);  // not "s" + to_string: GCC 12's -Wrestrict false positive
    const Scene a = MakeScene(config, name), b = MakeScene(config, name);
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (size_t k = 0; k < a.objects.size(); ++k) {
      EXPECT_TRUE(a.objects[k].base_from_object.isApprox(b.objects[k].base_from_object, 0));
      const SceneObject& o = a.objects[k];
      if (o.support == 0) continue;
      ++stacked;
      const SceneObject& box = a.objects[o.support - 1];
      EXPECT_EQ(box.shape.kind, SolidKind::kBox);
      EXPECT_GT(o.top_height, box.top_height);
      EXPECT_GT(o.grasp.z(), box.top_height);
    }
  }
  EXPECT_GT(stacked, 5);
}

TEST(Scene, RenderedDepthIsTheSurfaceDepth) {
  SceneConfig config = *ParseSceneConfig("", "(test)");
  SolidShape box;
  box.kind = SolidKind::kBox, box.length = 0.1, box.width = 0.1, box.height = 0.05;
  Scene scene;
  scene.objects.push_back(PlaceObject(box, false, {0.45, 0, 0}, 0, GraspRuleKind::kTop));
  scene.objects[0].id = 1;
  const CameraRays rays(config.camera);
  const RenderedScene r = RenderScene(scene, config, rays, config.BaseFromCamera(), cv::Mat(), 0);
  // The camera is 0.75 m above the table looking straight down: the box top reads 0.70 m,
  // the table 0.75 m.
  EXPECT_NEAR(r.depth.at<float>(240, 320), 0.70f, 1e-6);
  EXPECT_EQ(r.ids.at<uint16_t>(240, 320), 1);
  EXPECT_NEAR(r.depth.at<float>(5, 5), 0.75f, 1e-6);
  EXPECT_EQ(r.ids.at<uint16_t>(5, 5), 0);
}

TEST(SceneConfig, ErrorsNameTheKeyAndTheLine) {
  auto unknown = ParseSceneConfig("seed: 1\ncamera:\n  fz: 3\n", "s.yaml");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("camera.fz: unknown key"), std::string::npos) << unknown.error().message;
  EXPECT_EQ(unknown.error().where, "line 3");
  auto number = ParseSceneConfig("stack_p: lots\n", "s.yaml");
  ASSERT_FALSE(number);
  EXPECT_NE(number.error().message.find("stack_p: must be a number"), std::string::npos);
  auto shape = ParseSceneConfig("classes:\n  - {name: thing}\n", "s.yaml");
  ASSERT_FALSE(shape);
  EXPECT_NE(shape.error().message.find("needs a shape"), std::string::npos);
  auto handle = ParseSceneConfig("classes:\n  - {name: m, shape: box, rule: handle}\n", "s.yaml");
  ASSERT_FALSE(handle);
  EXPECT_NE(handle.error().message.find("the handle rule needs a mug"), std::string::npos);
  auto up = ParseSceneConfig("camera: {position_m: [0, 0, 1], target_m: [0, 0, 0], image_up: [0, 0, 1]}\n", "s.yaml");
  ASSERT_FALSE(up);
  EXPECT_NE(up.error().message.find("image_up"), std::string::npos);
  EXPECT_FALSE(ParseSceneConfig("seed: [1\n", "s.yaml"));
  // YAML allows a list or a map as a key; found by fuzz/depth_yaml (it threw).
  auto key = ParseSceneConfig("noise:\n  model: sensor\n  ? dropout_p: 0.002\n", "s.yaml");
  ASSERT_FALSE(key);
  EXPECT_NE(key.error().message.find("noise: a key must be plain text"), std::string::npos) << key.error().message;
  EXPECT_EQ(key.error().where, "line 3");
}

}  // namespace
}  // namespace graspkit::depth

namespace graspkit::depth {
namespace {

TEST(DepthNoise, AxialNoiseHasItsSigmaAndEdgesAndShadowsLoseReadings) {
  SensorNoise noise;
  noise.enabled = true, noise.disparity_step_px = 0, noise.dropout_p = 0;
  cv::Mat depth(200, 200, CV_32F, cv::Scalar(0.75f));
  RandomStream rng(3, "noise");
  cv::Mat noisy = depth.clone();
  ApplySensorNoise(noisy, cv::Mat(), noise, 600, rng);
  double sum = 0, sum2 = 0;
  for (int r = 0; r < noisy.rows; ++r)
    for (int c = 0; c < noisy.cols; ++c) {
      const double e = noisy.at<float>(r, c) - 0.75;
      sum += e, sum2 += e * e;
    }
  const double n = 200.0 * 200.0, sigma = AxialSigma(noise, 0.75);
  EXPECT_NEAR(sum / n, 0, 3 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, 0.02 * sigma);
  EXPECT_NEAR(sigma, 0.0012 + 0.0019 * 0.35 * 0.35, 1e-12);
  // A step of 10 cm: about half of its edge pixels lose their reading; a shadow all of it.
  cv::Mat step = depth.clone();
  step(cv::Rect(100, 0, 100, 200)) = 0.65f;
  cv::Mat shadow = cv::Mat::zeros(200, 200, CV_8U);
  shadow(cv::Rect(0, 0, 10, 10)) = 255;
  RandomStream rng2(3, "edge");
  ApplySensorNoise(step, shadow, noise, 600, rng2);
  int missing = 0;
  for (int r = 0; r < 200; ++r) missing += (step.at<float>(r, 99) == 0) + (step.at<float>(r, 100) == 0);
  EXPECT_GT(missing, 150);
  EXPECT_LT(missing, 250);
  EXPECT_EQ(cv::countNonZero(step(cv::Rect(0, 0, 10, 10))), 0);
  // Disparity quantisation: depths land on f b / (k step).
  noise.disparity_step_px = 0.125, noise.sigma_base_m = noise.sigma_quad = 0;
  cv::Mat flat(4, 4, CV_32F, cv::Scalar(0.7512f));
  RandomStream rng3(3, "disparity");
  ApplySensorNoise(flat, cv::Mat(), noise, 600, rng3);
  const double disparity = 600 * 0.075 / flat.at<float>(0, 0);
  EXPECT_NEAR(disparity / 0.125, std::round(disparity / 0.125), 1e-4);
}

}  // namespace
}  // namespace graspkit::depth
