// SPDX-License-Identifier: MIT
#include "augment/composite.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/rle.h"
#include "tests/augment/synth_fixtures.h"

namespace graspkit::augment {
namespace {

using testing::CutoutOf;
using testing::IoU;
using testing::PlainBackgrounds;
using testing::Rect;
using testing::Star;

// Pixels of the label, rasterised the way every graspkit mask is.
cv::Mat LabelPixels(const Object& object, cv::Size size) {
  if (const auto* polygon = std::get_if<Polygon>(&object.geometry))
    return rle::Decode(rle::FromPolygon(*polygon, size.height, size.width));
  return rle::Decode(std::get<Mask>(object.geometry));
}

// Puts a cutout back where it was in its photo.
Homography AtPhoto(const Cutout& cut) { return Translation(cut.origin.x, cut.origin.y); }

std::vector<Cutout> TwoClasses(bool as_mask) {
  return {CutoutOf(Star({100, 80}, 50, 22), "star", {255, 255, 255}, as_mask, 1),
          CutoutOf(Rect(60, 50, 150, 100), "slab", {255, 255, 255}, as_mask, 2)};
}

class CompositeLabels : public ::testing::TestWithParam<std::tuple<bool, EdgeMode>> {};

TEST_P(CompositeLabels, EachLabelCoversExactlyItsPastedPixels) {
  const auto [as_mask, edge] = GetParam();
  const std::vector<Cutout> cutouts = TwoClasses(as_mask);
  CompositeConfig config;
  config.objects = {1, 1};
  config.scale = {0.6, 1.3};
  config.rotation_deg = {-180, 180};
  config.vflip_p = 0.5;
  config.edge = edge;
  const BackgroundSet backgrounds = PlainBackgrounds(config);
  const SceneMaker maker = *SceneMaker::Create(cutouts, backgrounds, config);
  int checked = 0;
  for (uint64_t i = 0; i < 40; ++i) {
    Report report;
    std::string background;
    const Scene scene = *maker.Make(i, background, report);
    ASSERT_EQ(scene.objects.size(), 1u);
    cv::Mat grey;
    cv::cvtColor(scene.image, grey, cv::COLOR_BGR2GRAY);
    const cv::Mat pasted = grey > 0;
    const cv::Mat label = LabelPixels(scene.objects[0], scene.image.size()) > 0;
    EXPECT_GE(IoU(pasted, label), 0.99) << "scene " << i;
    ++checked;
  }
  EXPECT_EQ(checked, 40);
}

INSTANTIATE_TEST_SUITE_P(PolygonsAndMasks, CompositeLabels,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(EdgeMode::kHard, EdgeMode::kFeather)));

TEST(SceneStack, FullyCoveredObjectIsDropped) {
  const Cutout small = CutoutOf(Rect(80, 60, 110, 90), "small", {255, 0, 0});
  const Cutout big = CutoutOf(Rect(40, 30, 160, 130), "big", {0, 255, 0});
  SceneStack stack(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0)), {});
  Report report;
  stack.Paste(stack.Place(small, AtPhoto(small), report), small.image);
  stack.Paste(stack.Place(big, AtPhoto(big), report), big.image);
  const Scene scene = stack.Finish({}, report);
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].category_id, big.category_id);
  ASSERT_EQ(scene.graph.objects.size(), 2u);
  EXPECT_EQ(scene.graph.objects[0].status, StackStatus::kDropped);
  EXPECT_EQ(scene.graph.objects[0].visible_px, 0);
  EXPECT_EQ(scene.graph.objects[0].label_index, -1);
  EXPECT_EQ(scene.graph.objects[1].status, StackStatus::kKept);
  EXPECT_EQ(scene.graph.objects[1].visible_fraction, 1.0);
  ASSERT_EQ(scene.graph.edges.size(), 1u);
  EXPECT_EQ(scene.graph.edges[0].top, 1);
  EXPECT_EQ(scene.graph.edges[0].bottom, 0);
  EXPECT_EQ(scene.graph.edges[0].pixels, 30 * 30);
  EXPECT_EQ(report.CountOf("objects dropped (fully covered)"), 1);
  EXPECT_EQ(scene.graph.PickOrder(), (std::vector<int>{1, 0}));
}

TEST(SceneStack, PartlyCoveredObjectKeepsItsVisiblePixels) {
  const Cutout low = CutoutOf(Rect(40, 40, 120, 100), "low", {255, 0, 0});
  const Cutout high = CutoutOf(Rect(100, 40, 160, 100), "high", {0, 255, 0});
  SceneStack stack(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0)), {});
  Report report;
  stack.Paste(stack.Place(low, AtPhoto(low), report), low.image);
  stack.Paste(stack.Place(high, AtPhoto(high), report), high.image);
  const Scene scene = stack.Finish({}, report);
  ASSERT_EQ(scene.objects.size(), 2u);
  // The low slab's label is now its uncovered part, 60 x 60 px at x in [40, 100).
  const Mask& visible = std::get<Mask>(scene.objects[0].geometry);
  EXPECT_EQ(rle::Area(visible), 60 * 60);
  EXPECT_EQ(rle::BoundingBox(visible), (Box{40, 40, 100, 100}));
  EXPECT_DOUBLE_EQ(scene.graph.objects[0].visible_fraction, 60.0 * 60 / (80 * 60));
  EXPECT_TRUE(std::holds_alternative<Polygon>(scene.objects[1].geometry));  // uncovered: exact polygon kept
  EXPECT_EQ(scene.graph.edges[0].pixels, 20 * 60);
}

TEST(SceneStack, BelowMinVisibleFractionIsDroppedOrMarked) {
  const Cutout low = CutoutOf(Rect(40, 40, 120, 100), "low", {255, 0, 0});
  const Cutout high = CutoutOf(Rect(45, 40, 160, 100), "high", {0, 255, 0});
  for (const OccludedPolicy policy : {OccludedPolicy::kDrop, OccludedPolicy::kMark}) {
    SceneStack stack(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0)), {});
    Report report;
    stack.Paste(stack.Place(low, AtPhoto(low), report), low.image);
    stack.Paste(stack.Place(high, AtPhoto(high), report), high.image);
    const Scene scene = stack.Finish({0.2, policy, LabelGeometry::kKeep}, report);  // low shows 5/80
    if (policy == OccludedPolicy::kDrop) {
      EXPECT_EQ(scene.objects.size(), 1u);
      EXPECT_EQ(scene.graph.objects[0].status, StackStatus::kDropped);
    } else {
      ASSERT_EQ(scene.objects.size(), 2u);
      EXPECT_TRUE(scene.objects[0].occluded);
      EXPECT_FALSE(scene.objects[1].occluded);
      EXPECT_EQ(scene.graph.objects[0].status, StackStatus::kOccluded);
    }
  }
}

TEST(SceneStack, ObjectCutByTheBorderIsTruncated) {
  const Cutout slab = CutoutOf(Rect(60, 50, 150, 100), "slab", {255, 255, 255});
  SceneStack stack(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0)), {});
  Report report;
  stack.Paste(stack.Place(slab, Translation(-96, 0) * AtPhoto(slab), report), slab.image);  // x in [-36, 54): 54 of 90 columns show
  const Scene scene = stack.Finish({}, report);
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_TRUE(scene.objects[0].truncated);
  EXPECT_NEAR(scene.graph.objects[0].visible_fraction, 54.0 / 90, 1e-9);
  EXPECT_TRUE(scene.graph.objects[0].truncated);
}

// Every pixel an object was pasted on either still shows it or was covered by exactly
// one later paste, recorded as an edge from that later object: the graph is the paste
// order seen pixel by pixel.
TEST(CompositeStacking, GraphMatchesThePasteOrder) {
  const std::vector<Cutout> cutouts = TwoClasses(false);
  CompositeConfig config;
  config.objects = {2, 6};
  config.scale = {0.8, 1.2};
  config.min_visible_fraction = 0;
  const BackgroundSet backgrounds = PlainBackgrounds(config, {240, 180});
  const SceneMaker maker = *SceneMaker::Create(cutouts, backgrounds, config);
  int edges = 0;
  for (uint64_t i = 0; i < 30; ++i) {
    Report report;
    std::string background;
    const Scene scene = *maker.Make(i, background, report);
    const StackingGraph& graph = scene.graph;
    std::vector<double> covered(graph.objects.size(), 0);
    for (const StackEdge& e : graph.edges) {
      EXPECT_GT(e.top, e.bottom);
      covered[e.bottom] += e.pixels;
      ++edges;
    }
    for (const StackedObject& o : graph.objects) {
      const Object* label = o.label_index >= 0 ? &scene.objects[o.label_index] : nullptr;
      const double canvas_px = o.visible_px + covered[o.id];
      EXPECT_NEAR(o.visible_fraction, o.visible_px / o.area_px, 1e-12);
      if (!o.truncated) {
        EXPECT_DOUBLE_EQ(canvas_px, o.area_px) << "scene " << i << " object " << o.id;
      }
      if (label) {
        EXPECT_EQ(cv::countNonZero(LabelPixels(*label, scene.image.size())), o.visible_px);
      }
    }
    // Visible labels never share a pixel.
    cv::Mat count = cv::Mat::zeros(scene.image.size(), CV_8U);
    for (const Object& object : scene.objects) count += LabelPixels(object, scene.image.size());
    double max_count = 0;
    cv::minMaxLoc(count, nullptr, &max_count);
    EXPECT_LE(max_count, 1);
  }
  EXPECT_GT(edges, 20);
}

TEST(CompositeOverlap, ForbidKeepsObjectsApart) {
  const std::vector<Cutout> cutouts = TwoClasses(false);
  CompositeConfig config;
  config.objects = {4, 4};
  config.scale = {0.5, 0.5};
  config.overlap = OverlapPolicy::kForbid;
  const BackgroundSet backgrounds = PlainBackgrounds(config);
  const SceneMaker maker = *SceneMaker::Create(cutouts, backgrounds, config);
  for (uint64_t i = 0; i < 20; ++i) {
    Report report;
    std::string background;
    const Scene scene = *maker.Make(i, background, report);
    EXPECT_TRUE(scene.graph.edges.empty()) << "scene " << i;
    for (const StackedObject& o : scene.graph.objects) EXPECT_EQ(o.status, StackStatus::kKept);
  }
}

TEST(CompositeRegions, WholePlacementKeepsObjectsInsideTheRegion) {
  const std::vector<Cutout> cutouts = TwoClasses(true);
  CompositeConfig config;
  config.objects = {2, 3};
  config.scale = {0.4, 0.6};
  config.placement = PlacementRule::kWhole;
  config.placement_tries = 200;
  config.regions["plain.png"] = {{{150, 20}, {310, 20}, {310, 220}, {150, 220}}};
  const BackgroundSet backgrounds = PlainBackgrounds(config);
  const SceneMaker maker = *SceneMaker::Create(cutouts, backgrounds, config);
  for (uint64_t i = 0; i < 20; ++i) {
    Report report;
    std::string background;
    const Scene scene = *maker.Make(i, background, report);
    EXPECT_FALSE(scene.objects.empty());
    for (const Object& object : scene.objects) {
      const Box box = BoundingBox(object.geometry);
      EXPECT_GE(box.x0, 150);
      EXPECT_LE(box.x1, 310);
      EXPECT_GE(box.y0, 20);
      EXPECT_LE(box.y1, 220);
    }
  }
}

TEST(CompositeEdges, BlurAndPoissonChangeOnlyPixelsNearTheObject) {
  // A colour that Poisson's offset (object minus its photo's grey) does not saturate.
  const std::vector<Cutout> cutouts = {CutoutOf(Star({100, 80}, 50, 22), "star", {180, 180, 180})};
  for (const EdgeMode edge : {EdgeMode::kBlur, EdgeMode::kPoisson}) {
    CompositeConfig config;
    config.objects = {1, 1};
    config.edge = edge;
    const BackgroundSet backgrounds = PlainBackgrounds(config, {320, 240}, {40, 90, 160});
    const SceneMaker maker = *SceneMaker::Create(cutouts, backgrounds, config);
    Report report;
    std::string background;
    const Scene scene = *maker.Make(3, background, report);
    ASSERT_EQ(scene.objects.size(), 1u);
    cv::Mat diff;
    cv::absdiff(scene.image, cv::Scalar(40, 90, 160), diff);
    cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
    cv::Mat near_object;
    cv::dilate(LabelPixels(scene.objects[0], scene.image.size()), near_object, cv::Mat(), {-1, -1}, 6);
    // Poisson's solve over the mask's rectangle may move the rest of it by a few levels.
    const int tolerance = edge == EdgeMode::kPoisson ? 6 : 0;
    EXPECT_EQ(cv::countNonZero((diff > tolerance) & (near_object == 0)), 0) << EdgeModeName(edge);
    // The object shows: most label pixels differ from the background.
    const cv::Mat label = LabelPixels(scene.objects[0], scene.image.size());
    EXPECT_GT(cv::countNonZero((diff > 20) & label), 0.8 * cv::countNonZero(label)) << EdgeModeName(edge);
  }
}

TEST(SceneMaker, SameIndexGivesTheSameScene) {
  const std::vector<Cutout> cutouts = TwoClasses(false);
  CompositeConfig config;
  config.photometric.p = 1;
  config.photometric.hue_deg = {-20, 20};
  const BackgroundSet backgrounds = PlainBackgrounds(config);
  const SceneMaker maker = *SceneMaker::Create(cutouts, backgrounds, config);
  Report report;
  std::string background;
  const Scene a = *maker.Make(7, background, report);
  const Scene b = *maker.Make(7, background, report);
  const Scene c = *maker.Make(8, background, report);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0);
  EXPECT_EQ(a.objects, b.objects);
  EXPECT_NE(a.objects, c.objects);
}

TEST(SceneMaker, ClassWeightsPickClasses) {
  const std::vector<Cutout> cutouts = TwoClasses(false);
  CompositeConfig config;
  config.objects = {1, 1};
  config.scale = {0.5, 0.5};
  config.class_weights = {{"star", 3}, {"slab", 1}};
  const BackgroundSet backgrounds = PlainBackgrounds(config);
  const SceneMaker maker = *SceneMaker::Create(cutouts, backgrounds, config);
  int stars = 0;
  for (uint64_t i = 0; i < 400; ++i) {
    Report report;
    std::string background;
    stars += maker.Make(i, background, report)->graph.objects.at(0).class_name == "star";
  }
  EXPECT_NEAR(stars / 400.0, 0.75, 0.07);
  config.class_weights = {{"star", 0}, {"slab", 1}};
  const SceneMaker slabs = *SceneMaker::Create(cutouts, backgrounds, config);
  for (uint64_t i = 0; i < 50; ++i) {
    Report report;
    std::string background;
    EXPECT_EQ(slabs.Make(i, background, report)->graph.objects.at(0).class_name, "slab");
  }
}

TEST(SceneMaker, RefusesAnUnknownClassWeight) {
  const std::vector<Cutout> cutouts = TwoClasses(false);
  CompositeConfig config;
  config.class_weights = {{"mug", 1}};
  const BackgroundSet backgrounds = PlainBackgrounds(config);
  const auto maker = SceneMaker::Create(cutouts, backgrounds, config);
  ASSERT_FALSE(maker);
  EXPECT_EQ(maker.error().ToString(), "class_weights.mug: no source object has class 'mug' (classes: slab, star)");
}

TEST(SceneMaker, RefusesABackgroundSmallerThanTheObjects) {
  const std::vector<Cutout> cutouts = TwoClasses(false);
  CompositeConfig config;
  config.scale = {0.9, 1.2};
  const BackgroundSet backgrounds = PlainBackgrounds(config, {64, 48});
  const auto maker = SceneMaker::Create(cutouts, backgrounds, config);
  ASSERT_FALSE(maker);
  EXPECT_EQ(maker.error().ToString(),
            "background 'plain.png' (64x48 px) is smaller than object 'star#0' at the smallest scale 0.9 (80x84 px): "
            "lower scale or use larger backgrounds");
}

TEST(SceneMaker, RefusesNoSourceObjects) {
  CompositeConfig config;
  const BackgroundSet backgrounds = PlainBackgrounds(config);
  const auto maker = SceneMaker::Create({}, backgrounds, config);
  ASSERT_FALSE(maker);
  EXPECT_EQ(maker.error().ToString(), "no source objects to paste");
}

}  // namespace
}  // namespace graspkit::augment
