// SPDX-License-Identifier: MIT
// Every geometric transform, proven on pixels: render known shapes, transform image and
// labels together, and check that each transformed label covers the transformed pixels.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "augment/config.h"
#include "augment/pipeline.h"
#include "core/geometry_ops.h"
#include "tests/augment/scene.h"

namespace graspkit::augment {
namespace {

using testing::IoU;
using testing::KeepEverything;
using testing::MakeScene;
using testing::PixelExtent;
using testing::Render;

struct Case {
  const char* name;
  const char* transforms;  // YAML list
  bool axis_aligned;       // plain boxes stay tight (no rotation in the map)
};

class LabelsFollowPixels : public ::testing::TestWithParam<Case> {};

TEST_P(LabelsFollowPixels, EveryObjectCoversItsWarpedPixels) {
  const Case& c = GetParam();
  Result<PipelineConfig> config = ParseConfig(KeepEverything(c.transforms), "test.yaml");
  ASSERT_TRUE(config) << config.error().ToString();
  Result<Pipeline> pipeline = Pipeline::Create(std::move(*config));
  ASSERT_TRUE(pipeline) << pipeline.error().ToString();

  const testing::Scene scene = MakeScene();
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    RandomStream rng(seed, "scene", 0);
    Report report;
    const Augmented out = pipeline->Apply(scene.labels, scene.objects, rng, report);
    SCOPED_TRACE(::testing::Message() << c.name << " seed " << seed);

    std::vector<bool> present(6, false);
    for (const Object& o : out.objects) {
      present[o.category_id] = true;
      const cv::Mat pixels = out.image == o.category_id;
      const cv::Mat label = Render(o.geometry, out.image.size()) != 0;
      const double moved_px = cv::countNonZero(pixels);
      SCOPED_TRACE(::testing::Message() << "object " << o.category_id << " (" << KindName(KindOf(o.geometry))
                                        << "), " << moved_px << " px");
      if (moved_px < 4000) continue;  // a sliver at the border: too little to measure
      const Box extent = PixelExtent(pixels);
      const Box box = BoundingBox(o.geometry);
      // The label's box, measured on the pixel grid: the tip of an acute corner (a
      // rotated box cut by the border) is thinner than a pixel and shows in no pixel.
      const Box label_extent = PixelExtent(label);
      EXPECT_LE(box.x0, label_extent.x0 + 0.5 + 1e-9);  // pixel centres lie in the box
      EXPECT_GE(box.x1, label_extent.x1 - 0.5 - 1e-9);
      if (KindOf(o.geometry) == GeometryKind::kBox && !c.axis_aligned) {
        // A box-only object can only enclose its rotated pixels.
        EXPECT_LE(box.x0, extent.x0 + 1);
        EXPECT_LE(box.y0, extent.y0 + 1);
        EXPECT_GE(box.x1, extent.x1 - 1);
        EXPECT_GE(box.y1, extent.y1 - 1);
        continue;
      }
      EXPECT_GE(IoU(pixels, label), 0.98);
      EXPECT_NEAR(label_extent.x0, extent.x0, 1.0);
      EXPECT_NEAR(label_extent.y0, extent.y0, 1.0);
      EXPECT_NEAR(label_extent.x1, extent.x1, 1.0);
      EXPECT_NEAR(label_extent.y1, extent.y1, 1.0);
      if (KindOf(o.geometry) != GeometryKind::kPolygon) {  // no acute corners: the box itself
        EXPECT_NEAR(box.x0, extent.x0, 1.0);
        EXPECT_NEAR(box.y0, extent.y0, 1.0);
        EXPECT_NEAR(box.x1, extent.x1, 1.0);
        EXPECT_NEAR(box.y1, extent.y1, 1.0);
      }
    }
    // An object is dropped only when its pixels are gone.
    for (int id = 1; id <= 5; ++id) {
      if (!present[id]) {
        EXPECT_LT(cv::countNonZero(out.image == id), 50) << "object " << id << " dropped";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Transforms, LabelsFollowPixels,
    ::testing::Values(
        Case{"HorizontalFlip", "[{type: hflip}]", true},
        Case{"VerticalFlip", "[{type: vflip}]", true},
        Case{"Rotate", "[{type: rotate, degrees: [-25, 25], interpolation: nearest}]", false},
        Case{"RotateExpand", "[{type: rotate, degrees: [-40, -30], expand: true, interpolation: nearest}]", false},
        Case{"RotateAboutPoint", "[{type: rotate, degrees: 25, center: [0.3, 0.4], interpolation: nearest}]", false},
        Case{"ScaleUp", "[{type: scale, factor: [1.1, 1.3], interpolation: nearest}]", true},
        Case{"ScaleUneven", "[{type: scale, factor: 0.85, keep_aspect: false, factor_y: 1.1, interpolation: nearest}]", true},
        Case{"Translate", "[{type: translate, x: [-0.15, 0.15], y: [-0.1, 0.1], interpolation: nearest}]", true},
        Case{"Shear", "[{type: shear, x_degrees: [5, 15], y_degrees: [-5, 0], interpolation: nearest}]", false},
        Case{"Perspective", "[{type: perspective, scale: [0.04, 0.08], interpolation: nearest}]", false},
        Case{"CropFixedSize", "[{type: crop, size: [400, 300]}]", true},
        Case{"CropScale", "[{type: crop, scale: [0.6, 0.8]}]", true},
        Case{"Resize", "[{type: resize, size: [480, 600], interpolation: nearest}]", true},
        Case{"Letterbox", "[{type: letterbox, size: [512, 512], interpolation: nearest}]", true},
        Case{"CropRotateFlipFused",
             "[{type: crop, size: [420, 320]}, {type: rotate, degrees: 20, interpolation: nearest}, {type: hflip}]",
             false},
        Case{"RotateTwiceNotFused",
             "[{type: rotate, degrees: 15, interpolation: nearest, border: reflect}, "
             "{type: rotate, degrees: 15, interpolation: nearest}]",
             false}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace graspkit::augment
