// SPDX-License-Identifier: MIT
#include "tests/formats/generated_datasets.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <iomanip>

#include <opencv2/imgcodecs.hpp>

namespace graspkit::testing {

Dataset FormatsTestDataset() {
  Dataset dataset;
  dataset.categories = {{3, "bottle", "container", {}}, {7, "cup", "", {}}, {12, "mug", "", {}}};

  Sample a;
  a.image_path = "a.jpg";
  a.width = 64;
  a.height = 48;
  a.channels = 3;
  a.split = "train";
  a.source_id = 100;
  a.attributes["license"] = 2;

  Object box;
  box.category_id = 3;
  box.geometry = Box{10.0 / 3, 4.25, 20.125, 31.0 / 7};
  box.difficult = true;
  box.truncated = true;
  a.objects.push_back(box);

  Object polygon;
  polygon.category_id = 7;
  polygon.geometry = Polygon{{{{1.5, 2.25}, {30.0 / 7, 2.5}, {12.75, 20.0 / 3}, {2.0, 9.125}},
                              {{40.5, 40.25}, {44.0, 41.0}, {42.0, 44.5}}}};
  polygon.bbox = Box{1.5, 2.25, 44.0, 44.5};
  polygon.area = 91.625;
  polygon.occluded = true;
  polygon.group_id = 4;
  polygon.attributes["pose"] = "Left";
  a.objects.push_back(polygon);

  Object crowd;
  crowd.category_id = 12;
  crowd.geometry = Mask{48, 64, {100, 20, 30, 40, 2882}};
  crowd.iscrowd = true;
  crowd.area = 60;
  a.objects.push_back(crowd);

  Object mask;
  mask.category_id = 12;
  mask.geometry = Mask{48, 64, {0, 7, 1000, 5, 2060}};
  mask.keypoints = PointSet{{{3.5, 4.5}, {10.25, 11.75}, {0, 0}}, {2, 1, 0}};
  a.objects.push_back(mask);

  Object rotated;
  rotated.category_id = 3;
  rotated.geometry = RotatedBox{30.5, 20.25, 17.0 / 3, 4.5, 0.3};
  rotated.truncated = true;
  a.objects.push_back(rotated);

  Object circle;
  circle.category_id = 7;
  circle.geometry = Circle{{20.5, 30.25}, 5.0 / 3};
  a.objects.push_back(circle);
  dataset.samples.push_back(a);

  Sample b;
  b.image_path = "sub/b.png";
  b.width = 32;
  b.height = 24;
  b.split = "val";
  b.source_id = 101;

  Object polyline;
  polyline.category_id = 3;
  polyline.geometry = Polyline{{{1.25, 2.5}, {10.5, 12.75}, {20.0 / 3, 3.0}}};
  b.objects.push_back(polyline);

  Object points;
  points.category_id = 7;
  points.geometry = PointSet{{{5.5, 6.5}, {7.25, 8.125}}, {}};
  b.objects.push_back(points);

  Object grasp;
  grasp.category_id = 12;
  grasp.geometry = Grasp{16.5, 12.25, 9.5, 2.75, -0.7};
  b.objects.push_back(grasp);

  Object detection;
  detection.category_id = 7;
  detection.geometry = Box{2.5, 3.5, 12.0 + 1.0 / 3, 20.75};
  detection.score = 0.8125;
  detection.track_id = 9;
  detection.grasps = {Grasp{7.0, 12.0, 6.5, 2.0, 0.25}, Grasp{8.0, 13.0, 5.5, 2.5, -1.25}};
  b.objects.push_back(detection);
  dataset.samples.push_back(b);

  Sample c;
  c.image_path = "c.jpg";
  c.width = 16;
  c.height = 16;
  c.source_id = 7;
  dataset.samples.push_back(c);
  return dataset;
}

void WriteTestImages(Dataset& dataset, const std::filesystem::path& root) {
  dataset.root = root;
  for (const Sample& sample : dataset.samples) {
    const std::filesystem::path file = root / sample.image_path;
    std::filesystem::create_directories(file.parent_path());
    cv::imwrite(file.string(), cv::Mat(sample.height, sample.width, CV_8UC3, cv::Scalar(0, 0, 0)));
  }
}

Dataset SortedByImagePath(Dataset dataset) {
  std::stable_sort(dataset.samples.begin(), dataset.samples.end(),
                   [](const Sample& a, const Sample& b) { return a.image_path < b.image_path; });
  return dataset;
}

namespace {

// Every number of a geometry, in a fixed order.
std::vector<double> Numbers(const Geometry& geometry) {
  std::vector<double> out;
  auto points = [&out](const std::vector<Point>& ps) {
    for (const Point& p : ps) out.insert(out.end(), {p.x, p.y});
  };
  std::visit(
      [&](const auto& g) {
        using T = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<T, Box>) out = {g.x0, g.y0, g.x1, g.y1};
        else if constexpr (std::is_same_v<T, RotatedBox>) out = {g.cx, g.cy, g.w, g.h, g.angle_rad};
        else if constexpr (std::is_same_v<T, Polygon>) {
          for (const auto& ring : g.rings) {
            out.push_back(static_cast<double>(ring.size()));
            points(ring);
          }
        } else if constexpr (std::is_same_v<T, Mask>) {
          out = {double(g.height), double(g.width)};
          for (uint32_t c : g.counts) out.push_back(c);
        } else if constexpr (std::is_same_v<T, Polyline>) points(g.points);
        else if constexpr (std::is_same_v<T, PointSet>) points(g.points);
        else if constexpr (std::is_same_v<T, Circle>) out = {g.centre.x, g.centre.y, g.radius};
        else if constexpr (std::is_same_v<T, Grasp>) out = {g.cx, g.cy, g.opening, g.jaw, g.angle_rad};
      },
      geometry);
  return out;
}

bool Near(const Geometry& a, const Geometry& b, double tolerance) {
  if (a.index() != b.index()) return false;
  const std::vector<double> x = Numbers(a), y = Numbers(b);
  if (x.size() != y.size()) return false;
  for (size_t i = 0; i < x.size(); ++i)
    if (std::abs(x[i] - y[i]) > tolerance) return false;
  return true;
}

}  // namespace

void ExpectIdenticalDatasets(const Dataset& actual, const Dataset& expected, double tolerance) {
  EXPECT_EQ(actual.root, expected.root);
  EXPECT_EQ(actual.categories, expected.categories);
  EXPECT_EQ(actual.attributes, expected.attributes);
  ASSERT_EQ(actual.samples.size(), expected.samples.size());
  for (size_t s = 0; s < actual.samples.size(); ++s) {
    const Sample& a = actual.samples[s];
    const Sample& e = expected.samples[s];
    ASSERT_EQ(a.objects.size(), e.objects.size()) << "sample " << s;
    for (size_t o = 0; o < a.objects.size(); ++o) {
      if (tolerance > 0 && Near(a.objects[o].geometry, e.objects[o].geometry, tolerance)) {
        Object same = a.objects[o];
        same.geometry = e.objects[o].geometry;
        EXPECT_EQ(same, e.objects[o]) << "sample " << s << " object " << o;
      } else {
        EXPECT_EQ(a.objects[o], e.objects[o]) << "sample " << s << " object " << o;
      }
    }
    EXPECT_EQ(a.image_path, e.image_path) << "sample " << s;
    EXPECT_EQ(a.width, e.width) << "sample " << s;
    EXPECT_EQ(a.height, e.height) << "sample " << s;
    EXPECT_EQ(a.channels, e.channels) << "sample " << s;
    EXPECT_EQ(a.split, e.split) << "sample " << s;
    EXPECT_EQ(a.source_id, e.source_id) << "sample " << s;
    EXPECT_EQ(a.embedded_image, e.embedded_image) << "sample " << s;
    EXPECT_EQ(a.attributes, e.attributes) << "sample " << s;
  }
}

}  // namespace graspkit::testing

namespace graspkit {

namespace {
void PrintPoints(const std::vector<Point>& points, std::ostream* os) {
  *os << "[";
  for (const Point& p : points) *os << "(" << p.x << "," << p.y << ")";
  *os << "]";
}
}  // namespace

void PrintTo(const Geometry& geometry, std::ostream* os) {
  *os << std::setprecision(17) << KindName(KindOf(geometry)) << " ";
  if (const auto* b = std::get_if<Box>(&geometry)) *os << b->x0 << "," << b->y0 << "," << b->x1 << "," << b->y1;
  if (const auto* r = std::get_if<RotatedBox>(&geometry))
    *os << r->cx << "," << r->cy << "," << r->w << "," << r->h << "," << r->angle_rad;
  if (const auto* p = std::get_if<Polygon>(&geometry))
    for (const auto& ring : p->rings) PrintPoints(ring, os);
  if (const auto* m = std::get_if<Mask>(&geometry)) {
    *os << m->height << "x" << m->width << " counts";
    for (uint32_t c : m->counts) *os << " " << c;
  }
  if (const auto* l = std::get_if<Polyline>(&geometry)) PrintPoints(l->points, os);
  if (const auto* ps = std::get_if<PointSet>(&geometry)) PrintPoints(ps->points, os);
  if (const auto* c = std::get_if<Circle>(&geometry)) *os << c->centre.x << "," << c->centre.y << " r " << c->radius;
  if (const auto* g = std::get_if<Grasp>(&geometry))
    *os << g->cx << "," << g->cy << " opening " << g->opening << " jaw " << g->jaw << " angle " << g->angle_rad;
}

void PrintTo(const Object& o, std::ostream* os) {
  *os << "{category " << o.category_id << ", ";
  PrintTo(o.geometry, os);
  if (o.bbox) *os << ", bbox " << o.bbox->x0 << "," << o.bbox->y0 << "," << o.bbox->x1 << "," << o.bbox->y1;
  if (o.area) *os << ", area " << *o.area;
  if (o.keypoints) {
    *os << ", keypoints ";
    PrintPoints(o.keypoints->points, os);
  }
  *os << ", grasps " << o.grasps.size() << ", flags " << o.difficult << o.truncated << o.occluded << o.iscrowd;
  if (o.group_id) *os << ", group " << *o.group_id;
  if (o.track_id) *os << ", track " << *o.track_id;
  if (o.score) *os << ", score " << *o.score;
  *os << ", attributes " << nlohmann::json(o.attributes).dump() << "}";
}

}  // namespace graspkit
