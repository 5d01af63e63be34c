// SPDX-License-Identifier: MIT
// graspkit's RLE against the COCO val2014 ground truth cut to 100 images
// (../shared/data/coco-eval/instances_val2014_100.json, from MiXaiLL76/faster_coco_eval).
//
// What the file holds, and what these tests pin down:
// - Its 9 crowd regions are uncompressed RLE. Their `bbox` is pycocotools' toBbox minus one
//   pixel in width and height, and their `area` equals the RLE pixel count for only one of
//   them (900100001176); the other eight areas are 1 to 13 % larger than their masks.
// - Its 830 polygon areas are not mask pixel counts at all: they are the polygons' shoelace
//   areas (non-integer), so no rasterisation can reproduce them exactly. frPoly's mask area
//   lies within half a pixel per unit of perimeter of them.
#include <cmath>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/geometry_ops.h"
#include "core/rle.h"
#include "tests/kit/test_kit.h"

namespace graspkit {
namespace {

using nlohmann::json;

json LoadGroundTruth(const std::filesystem::path& data) {
  std::ifstream in(data / "coco-eval" / "instances_val2014_100.json");
  return json::parse(in);
}

std::map<int64_t, std::pair<int, int>> ImageSizes(const json& gt) {
  std::map<int64_t, std::pair<int, int>> sizes;
  for (const json& image : gt["images"]) {
    sizes[image["id"].get<int64_t>()] = {image["height"].get<int>(), image["width"].get<int>()};
  }
  return sizes;
}

TEST(CocoRleInterop, CrowdRegionsDecodeRoundTripAndMatchToBbox) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  const json gt = LoadGroundTruth(data);
  const auto sizes = ImageSizes(gt);
  // Pixel counts and run counts of the 9 crowd masks (computed independently in Python).
  const std::map<int64_t, std::pair<double, size_t>> expected{
      {905500000715, {38731, 1903}}, {900100000257, {10513, 797}}, {900100000357, {6341, 477}},
      {900100000544, {133271, 1619}}, {900100000764, {5400, 377}}, {900100000985, {6698, 509}},
      {900100001176, {467, 37}},      {906200000564, {31490, 1003}}, {908400000632, {19830, 1491}}};
  int crowd = 0, area_field_equal = 0;
  for (const json& ann : gt["annotations"]) {
    if (ann["iscrowd"].get<int>() == 0) continue;
    ++crowd;
    const int64_t id = ann["id"].get<int64_t>();
    const json& seg = ann["segmentation"];
    Mask mask{seg["size"][0].get<int>(), seg["size"][1].get<int>(),
              seg["counts"].get<std::vector<uint32_t>>()};
    EXPECT_EQ(sizes.at(ann["image_id"].get<int64_t>()), std::make_pair(mask.height, mask.width));
    ASSERT_TRUE(rle::Validate(mask)) << id;
    ASSERT_EQ(expected.count(id), 1u) << id;
    EXPECT_EQ(rle::Area(mask), expected.at(id).first) << id;
    EXPECT_EQ(mask.counts.size(), expected.at(id).second) << id;
    area_field_equal += rle::Area(mask) == ann["area"].get<double>();

    const std::string compressed = rle::Compress(mask);
    const auto back = rle::Decompress(compressed, mask.height, mask.width);
    ASSERT_TRUE(back) << back.error().ToString();
    EXPECT_EQ(*back, mask) << id;
    EXPECT_EQ(rle::Encode(rle::Decode(mask)), mask) << id;

    const auto bbox = ann["bbox"].get<std::vector<double>>();
    EXPECT_EQ(rle::BoundingBox(mask),
              (Box{bbox[0], bbox[1], bbox[0] + bbox[2] + 1, bbox[1] + bbox[3] + 1}))
        << id;
  }
  EXPECT_EQ(crowd, 9);
  EXPECT_EQ(area_field_equal, 1);
}

TEST(CocoRleInterop, PolygonAreasAreShoelaceAndFrPolyStaysWithinHalfAPixelOfThem) {
  GRASPKIT_REQUIRE_SHARED_DATA(data);
  const json gt = LoadGroundTruth(data);
  const auto sizes = ImageSizes(gt);
  int polygons = 0, shoelace_equal = 0, mask_area_equal = 0;
  double sum_relative = 0;
  for (const json& ann : gt["annotations"]) {
    if (ann["iscrowd"].get<int>() != 0) continue;
    ++polygons;
    const auto [h, w] = sizes.at(ann["image_id"].get<int64_t>());
    Polygon polygon;
    double perimeter = 0;
    for (const json& flat : ann["segmentation"]) {
      const auto xy = flat.get<std::vector<double>>();
      std::vector<Point> ring;
      for (size_t i = 0; i + 1 < xy.size(); i += 2) ring.push_back({xy[i], xy[i + 1]});
      for (size_t i = 0; i < ring.size(); ++i) {
        perimeter += cv::norm(ring[(i + 1) % ring.size()] - ring[i]);
      }
      polygon.rings.push_back(std::move(ring));
    }
    const double area = ann["area"].get<double>();
    const double shoelace = Area(Geometry(polygon));
    shoelace_equal += std::abs(shoelace - area) <= 1e-6 * area;

    const Mask mask = rle::FromPolygon(polygon, h, w);
    ASSERT_TRUE(rle::Validate(mask));
    const double mask_area = rle::Area(mask);
    mask_area_equal += mask_area == area;
    sum_relative += std::abs(mask_area - area) / area;
    EXPECT_LE(std::abs(mask_area - area), 0.5 * perimeter) << ann["id"];

    // Pixels are set only where the polygon covers their centre (to the 1/5-pixel grid),
    // so the mask's extent stays inside the polygon's box grown by one pixel. (Not the
    // reverse: a thin spike between two pixel centres sets no pixel.)
    const auto bbox = ann["bbox"].get<std::vector<double>>();
    const Box extent = rle::BoundingBox(mask);
    EXPECT_GE(extent.x0, bbox[0] - 1) << ann["id"];
    EXPECT_GE(extent.y0, bbox[1] - 1) << ann["id"];
    EXPECT_LE(extent.x1, bbox[0] + bbox[2] + 1) << ann["id"];
    EXPECT_LE(extent.y1, bbox[1] + bbox[3] + 1) << ann["id"];
  }
  EXPECT_EQ(polygons, 830);
  EXPECT_EQ(shoelace_equal, 830);
  EXPECT_EQ(mask_area_equal, 0);  // the file's areas are not pixel counts
  EXPECT_LT(sum_relative / polygons, 0.01);
  std::cout << polygons << " polygon annotations: area field = shoelace area for "
            << shoelace_equal << ", = frPoly pixel count for " << mask_area_equal
            << "; mean |frPoly - area| / area = " << sum_relative / polygons << "\n";
}

}  // namespace
}  // namespace graspkit
