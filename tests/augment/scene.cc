// SPDX-License-Identifier: MIT
#include "tests/augment/scene.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::augment::testing {

namespace {

bool InsideRing(const std::vector<Point>& ring, Point p) {
  bool inside = false;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

cv::Mat RenderRings(const std::vector<std::vector<Point>>& rings, cv::Size size) {
  cv::Mat out = cv::Mat::zeros(size, CV_8U);
  for (const auto& ring : rings) {
    if (ring.size() < 3) continue;
    const Box b = BoundingBox(ring);
    for (int y = std::max(0, int(std::floor(b.y0))); y < std::min(size.height, int(std::ceil(b.y1)) + 1); ++y)
      for (int x = std::max(0, int(std::floor(b.x0))); x < std::min(size.width, int(std::ceil(b.x1)) + 1); ++x)
        if (InsideRing(ring, {x + 0.5, y + 0.5})) out.at<uint8_t>(y, x) = 1;
  }
  return out;
}

Object WithId(Geometry geometry, int id) {
  Object o;
  o.category_id = id;
  o.geometry = std::move(geometry);
  return o;
}

}  // namespace

cv::Mat Render(const Geometry& geometry, cv::Size size) {
  switch (KindOf(geometry)) {
    case GeometryKind::kBox: return RenderRings(PolygonOf(std::get<Box>(geometry)).rings, size);
    case GeometryKind::kRotatedBox: return RenderRings(PolygonOf(std::get<RotatedBox>(geometry)).rings, size);
    case GeometryKind::kPolygon: return RenderRings(std::get<Polygon>(geometry).rings, size);
    case GeometryKind::kMask: return rle::Decode(std::get<Mask>(geometry));
    case GeometryKind::kCircle: {
      const Circle& c = std::get<Circle>(geometry);
      cv::Mat out = cv::Mat::zeros(size, CV_8U);
      for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
          if (std::hypot(x + 0.5 - c.centre.x, y + 0.5 - c.centre.y) <= c.radius) out.at<uint8_t>(y, x) = 1;
      return out;
    }
    default: return cv::Mat::zeros(size, CV_8U);
  }
}

Scene MakeScene() {
  const cv::Size size(640, 480);
  Scene scene;
  // An L (concave), a rotated box, an elliptic mask, a plain box and a circle.
  scene.objects.push_back(WithId(Polygon{{{{40, 40}, {200, 40}, {200, 110}, {110, 110}, {110, 200}, {40, 200}}}}, 1));
  scene.objects.push_back(WithId(RotatedBox{440, 120, 180, 80, 0.4}, 2));
  cv::Mat ellipse = cv::Mat::zeros(size, CV_8U);
  cv::ellipse(ellipse, {150, 340}, {75, 55}, 20, 0, 360, 1, cv::FILLED);
  scene.objects.push_back(WithId(rle::Encode(ellipse), 3));
  scene.objects.push_back(WithId(Box{290, 270, 420, 400}, 4));
  scene.objects.push_back(WithId(Circle{{540, 360}, 60}, 5));
  scene.labels = cv::Mat::zeros(size, CV_8U);
  for (const Object& o : scene.objects) scene.labels.setTo(o.category_id, Render(o.geometry, size));
  return scene;
}

double IoU(const cv::Mat& a, const cv::Mat& b) {
  const double both = cv::countNonZero(a & b), either = cv::countNonZero(a | b);
  return either > 0 ? both / either : 1.0;
}

Box PixelExtent(const cv::Mat& binary) {
  cv::Rect r = cv::boundingRect(binary);
  return {double(r.x), double(r.y), double(r.x + r.width), double(r.y + r.height)};
}

std::string KeepEverything(const std::string& transforms) {
  return "min_visibility: 0\nmin_size: 0\ntransforms: " + transforms + "\n";
}

}  // namespace graspkit::augment::testing
