// SPDX-License-Identifier: MIT
#include "tests/formats/fixtures.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/rle.h"

namespace graspkit::testing {
namespace {

void WriteImage(const std::filesystem::path& path, int width, int height) {
  std::filesystem::create_directories(path.parent_path());
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(40, 90, 160));
  cv::circle(image, {width / 2, height / 2}, height / 3, cv::Scalar(200, 200, 30), -1);
  cv::imwrite(path.string(), image);
}

std::string Describe(const Geometry& g) {
  std::ostringstream out;
  out << KindName(KindOf(g));
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Box>) out << " " << v.x0 << "," << v.y0 << "," << v.x1 << "," << v.y1;
        if constexpr (std::is_same_v<T, RotatedBox>)
          out << " " << v.cx << "," << v.cy << "," << v.w << "," << v.h << "," << v.angle_rad;
        if constexpr (std::is_same_v<T, Circle>) out << " " << v.centre << " r " << v.radius;
        if constexpr (std::is_same_v<T, Polygon>) out << " rings " << v.rings.size();
      },
      g);
  return out.str();
}

bool Near(double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; }
bool Near(const Point& a, const Point& b, double tolerance) {
  return Near(a.x, b.x, tolerance) && Near(a.y, b.y, tolerance);
}
bool Near(const std::vector<Point>& a, const std::vector<Point>& b, double tolerance) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!Near(a[i], b[i], tolerance)) return false;
  return true;
}

Attributes WithoutHints(const Attributes& attributes) {
  Attributes out;
  for (const auto& [key, value] : attributes)
    if (key.find(':') == std::string::npos) out.emplace(key, value);
  return out;
}

}  // namespace

::testing::AssertionResult SameGeometry(const Geometry& a, const Geometry& b, double tol) {
  bool same = KindOf(a) == KindOf(b);
  if (same) {
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          const T& y = std::get<T>(b);
          if constexpr (std::is_same_v<T, Box>) {
            same = Near(x.x0, y.x0, tol) && Near(x.y0, y.y0, tol) && Near(x.x1, y.x1, tol) && Near(x.y1, y.y1, tol);
          } else if constexpr (std::is_same_v<T, RotatedBox> || std::is_same_v<T, Grasp>) {
            const double* p = &x.cx;
            const double* q = &y.cx;
            for (int i = 0; i < 5; ++i) same = same && Near(p[i], q[i], tol);
          } else if constexpr (std::is_same_v<T, Polygon>) {
            same = x.rings.size() == y.rings.size();
            for (size_t i = 0; same && i < x.rings.size(); ++i) same = Near(x.rings[i], y.rings[i], tol);
          } else if constexpr (std::is_same_v<T, Mask>) {
            same = x == y;
          } else if constexpr (std::is_same_v<T, Polyline>) {
            same = Near(x.points, y.points, tol);
          } else if constexpr (std::is_same_v<T, PointSet>) {
            same = Near(x.points, y.points, tol) && x.visibility == y.visibility;
          } else if constexpr (std::is_same_v<T, Circle>) {
            same = Near(x.centre, y.centre, tol) && Near(x.radius, y.radius, tol);
          }
        },
        a);
  }
  if (same) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << Describe(a) << " vs " << Describe(b);
}

Dataset MakeEveryKindDataset(const std::filesystem::path& dir) {
  Dataset d;
  d.root = dir;
  for (const char* name : {"bottle", "cup", "mug", "flashlight", "bowl"}) d.AddCategory(name);
  WriteImage(dir / "images/a.png", 64, 48);
  WriteImage(dir / "images/b.png", 64, 48);
  WriteImage(dir / "images/c.jpg", 40, 30);

  Sample a;
  a.image_path = "images/a.png";
  a.width = 64;
  a.height = 48;
  a.channels = 3;
  a.split = "train";
  a.attributes["folder"] = "tabletop";
  a.attributes["source"] = {{"database", "graspkit"}, {"annotation", "hand"}};
  auto add = [&a](int category, Geometry g) -> Object& {
    Object o;
    o.category_id = category;
    o.geometry = std::move(g);
    a.objects.push_back(std::move(o));
    return a.objects.back();
  };
  Object& box = add(1, Box{2, 3, 20, 30});
  box.difficult = true;
  box.truncated = true;
  box.attributes["pose"] = "Left";
  box.attributes["part"] = nlohmann::json::array({{{"name", "cap"}}, {{"name", "label"}}});
  Object& rotated = add(4, RotatedBox{30.25, 20.5, 24, 8, 0.3});
  rotated.occluded = true;
  Object& polygon = add(2, Polygon{{{{40, 5}, {55, 8}, {50, 20.5}, {41.5, 18}}}});
  polygon.group_id = 4;
  polygon.attributes["description"] = "a cup seen from above";
  Object& rings = add(3, Polygon{{{{5, 35}, {15, 35}, {15, 45}}, {{20, 35}, {30, 36}, {25, 44}}}});
  rings.group_id = 7;
  rings.iscrowd = true;
  cv::Mat mask = cv::Mat::zeros(48, 64, CV_8U);
  cv::rectangle(mask, cv::Rect(44, 30, 10, 12), cv::Scalar(1), -1);
  mask.at<uint8_t>(31, 56) = 1;
  add(5, rle::Encode(mask));
  Object& circle = add(5, Circle{{50.5, 12.25}, 6.5});
  circle.score = 0.75;
  circle.track_id = 3;
  add(1, Polyline{{{1, 1}, {10, 2}, {12, 9}}});
  add(2, PointSet{{{3, 4}, {5, 6}}, {}});
  Object& grasp = add(3, Grasp{32, 24, 16, 4, -0.4});
  grasp.keypoints = PointSet{{{32, 24}}, {2}};
  grasp.grasps = {Grasp{32, 24, 10, 3, 0.1}};

  Sample b;
  b.image_path = "images/b.png";
  b.width = 64;
  b.height = 48;
  b.channels = 3;
  b.split = "val";

  Sample c;
  c.image_path = "images/c.jpg";
  c.width = 40;
  c.height = 30;
  c.channels = 3;
  c.split = "test";
  Object fractional;
  fractional.category_id = 4;
  fractional.geometry = Box{0.5, 1.25, 39.75, 29.5};
  c.objects.push_back(fractional);

  d.samples = {a, b, c};
  return d;
}

void ExpectSameDataset(const Dataset& expected, const Dataset& actual, double tolerance) {
  ASSERT_EQ(expected.samples.size(), actual.samples.size());
  for (size_t i = 0; i < expected.samples.size(); ++i) {
    const Sample& e = expected.samples[i];
    const Sample& a = actual.samples[i];
    SCOPED_TRACE("sample " + e.image_path);
    EXPECT_EQ(e.Stem(), a.Stem());
    EXPECT_EQ(e.width, a.width);
    EXPECT_EQ(e.height, a.height);
    EXPECT_EQ(e.split, a.split);
    EXPECT_EQ(WithoutHints(e.attributes), WithoutHints(a.attributes));
    ASSERT_EQ(e.objects.size(), a.objects.size());
    for (size_t k = 0; k < e.objects.size(); ++k) {
      const Object& eo = e.objects[k];
      const Object& ao = a.objects[k];
      SCOPED_TRACE("object " + std::to_string(k));
      EXPECT_EQ(expected.CategoryName(eo.category_id), actual.CategoryName(ao.category_id));
      EXPECT_TRUE(SameGeometry(eo.geometry, ao.geometry, tolerance));
      EXPECT_EQ(eo.difficult, ao.difficult);
      EXPECT_EQ(eo.truncated, ao.truncated);
      EXPECT_EQ(eo.occluded, ao.occluded);
      EXPECT_EQ(eo.iscrowd, ao.iscrowd);
      EXPECT_EQ(eo.group_id, ao.group_id);
      EXPECT_EQ(eo.track_id, ao.track_id);
      EXPECT_EQ(eo.score, ao.score);
      EXPECT_EQ(WithoutHints(eo.attributes), WithoutHints(ao.attributes));
    }
  }
}

}  // namespace graspkit::testing
