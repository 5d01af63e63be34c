// SPDX-License-Identifier: MIT
#include "augment/cutout.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/rle.h"
#include "tests/augment/synth_fixtures.h"
#include "tests/kit/test_kit.h"

namespace graspkit::augment {
namespace {

using testing::PhotoWith;

Sample SampleOf(const std::string& image_path, std::vector<Object> objects, std::string embedded = {}) {
  Sample sample;
  sample.image_path = image_path;
  sample.embedded_image = std::move(embedded);
  sample.objects = std::move(objects);
  return sample;
}
using testing::Rect;

TEST(Cutout, PolygonIsMovedIntoTheCropFrame) {
  const std::vector<Point> ring = Rect(60, 50, 150, 100);
  Object object;
  object.geometry = Polygon{{ring}};
  object.grasps.push_back({105, 75, 50, 10, 0});
  Report report;
  const auto cut = MakeCutout(PhotoWith(ring, {255, 255, 255}), object, "slab", "p#0", CutoutOptions{}, report);
  ASSERT_TRUE(cut);
  EXPECT_EQ(cut->origin, cv::Point(56, 46));
  EXPECT_EQ(cut->mask.size(), cv::Size(98, 58));
  EXPECT_EQ(cut->area_px, 90 * 50);
  EXPECT_EQ(cut->centroid, (Point{49, 29}));
  EXPECT_EQ(std::get<Polygon>(cut->object.geometry).rings[0][0], (Point{4, 4}));
  ASSERT_EQ(cut->object.grasps.size(), 1u);
  EXPECT_EQ(cut->object.grasps[0].cx, 49);
  EXPECT_EQ(cut->image.at<cv::Vec3b>(4, 4), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(cut->image.at<cv::Vec3b>(3, 3), cv::Vec3b(128, 128, 128));
}

TEST(Cutout, SkipsBoxesAndTinyObjectsAndCountsThem) {
  Object box;
  box.geometry = Box{10, 10, 50, 50};
  Object tiny;
  tiny.geometry = Polygon{{Rect(10, 10, 12, 12)}};
  Report report;
  const cv::Mat photo(100, 100, CV_8UC3, cv::Scalar::all(0));
  EXPECT_FALSE(MakeCutout(photo, box, "a", "a#0", {}, report));
  EXPECT_FALSE(MakeCutout(photo, tiny, "a", "a#1", {}, report));
  EXPECT_EQ(report.CountOf("source objects skipped (box, neither polygon nor mask)"), 1);
  EXPECT_EQ(report.CountOf("source objects skipped (smaller than min_area_px)"), 1);
}

TEST(LoadCutouts, ReadsPhotosFromDiskAndFromEmbeddedBytes) {
  graspkit::testing::TempDir dir;
  const std::vector<Point> ring = Rect(20, 20, 80, 60);
  cv::imwrite((dir / "a.png").string(), PhotoWith(ring, {0, 0, 255}));
  std::vector<uint8_t> png;
  cv::imencode(".png", PhotoWith(ring, {0, 255, 0}), png);
  Dataset dataset;
  dataset.root = dir.path();
  dataset.AddCategory("cup");
  Object object;
  object.category_id = 1;
  object.geometry = Polygon{{ring}};
  dataset.samples.push_back(SampleOf("a.png", {object}));
  dataset.samples.push_back(SampleOf("b.png", {object}, std::string(png.begin(), png.end())));
  Report report;
  const auto cuts = LoadCutouts(dataset, {}, report);
  ASSERT_TRUE(cuts) << cuts.error().ToString();
  ASSERT_EQ(cuts->size(), 2u);
  EXPECT_EQ((*cuts)[0].key, "a.png#0");
  EXPECT_EQ((*cuts)[0].class_name, "cup");
  EXPECT_EQ((*cuts)[0].image.at<cv::Vec3b>(10, 10), cv::Vec3b(0, 0, 255));
  EXPECT_EQ((*cuts)[1].image.at<cv::Vec3b>(10, 10), cv::Vec3b(0, 255, 0));
}

TEST(LoadCutouts, FailsWithoutAnyUsableObject) {
  Dataset dataset;
  dataset.root = "/data/boxes";
  Object box;
  box.geometry = Box{1, 1, 5, 5};
  dataset.samples.push_back(SampleOf("a.jpg", {box, box}));
  Report report;
  CutoutOptions options;
  options.pixels = CutoutPixels::kMaskOnly;
  const auto cuts = LoadCutouts(dataset, options, report);
  ASSERT_FALSE(cuts);
  EXPECT_EQ(cuts.error().ToString(), "/data/boxes: no object with a polygon or mask to cut out (2 objects in 1 images)");
  EXPECT_EQ(report.CountOf("source objects skipped (box, neither polygon nor mask)"), 2);
}

TEST(LoadCutouts, FailsOnAMissingPhoto) {
  Dataset dataset;
  dataset.root = "/nonexistent";
  Object object;
  object.geometry = Polygon{{Rect(1, 1, 9, 9)}};
  dataset.samples.push_back(SampleOf("a.jpg", {object}));
  Report report;
  const auto cuts = LoadCutouts(dataset, {}, report);
  ASSERT_FALSE(cuts);
  EXPECT_EQ(cuts.error().ToString(), "/nonexistent/a.jpg: image not found");
}

}  // namespace
}  // namespace graspkit::augment
