// SPDX-License-Identifier: MIT
#include "augment/preview.h"

#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::augment {

namespace {

cv::Scalar ColourOf(int category_id) {
  // Well-separated hues from the golden angle, full saturation.
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((category_id * 37) % 180, 255, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {double(c[0]), double(c[1]), double(c[2])};
}

constexpr int kShift = 4;  // sub-pixel drawing: coordinates carry 4 fractional bits

cv::Point Fixed(Point p) {
  // Continuous frame to OpenCV's pixel-index frame (centres at integers).
  return {static_cast<int>(std::lround((p.x - 0.5) * (1 << kShift))), static_cast<int>(std::lround((p.y - 0.5) * (1 << kShift)))};
}

void Ring(cv::Mat& image, const std::vector<Point>& points, bool closed, const cv::Scalar& colour, int thickness) {
  std::vector<cv::Point> fixed;
  for (const Point& p : points) fixed.push_back(Fixed(p));
  if (fixed.size() < 2) return;
  // A dark halo keeps the outline visible on any background.
  cv::polylines(image, fixed, closed, cv::Scalar::all(0), thickness + 2, cv::LINE_AA, kShift);
  cv::polylines(image, fixed, closed, colour, thickness, cv::LINE_AA, kShift);
}

template <size_t N>
std::vector<Point> ToVector(const std::array<Point, N>& a) {
  return {a.begin(), a.end()};
}

void DrawObject(cv::Mat& image, const Object& object) {
  const cv::Scalar colour = ColourOf(object.category_id);
  const int t = object.truncated ? 1 : 2;
  const Geometry& g = object.geometry;
  switch (KindOf(g)) {
    case GeometryKind::kBox: Ring(image, ToVector(Corners(std::get<Box>(g))), true, colour, t); break;
    case GeometryKind::kRotatedBox: {
      const auto corners = ToVector(Corners(std::get<RotatedBox>(g)));
      Ring(image, corners, true, colour, t);
      Ring(image, {corners[0], corners[1]}, false, colour, t + 1);  // the w edge's start
      break;
    }
    case GeometryKind::kPolygon:
      for (const auto& ring : std::get<Polygon>(g).rings) Ring(image, ring, true, colour, t);
      break;
    case GeometryKind::kMask: {
      std::vector<std::vector<cv::Point>> contours;
      cv::findContours(rle::Decode(std::get<Mask>(g)), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
      cv::drawContours(image, contours, -1, cv::Scalar::all(0), t + 2);
      cv::drawContours(image, contours, -1, colour, t);
      break;
    }
    case GeometryKind::kPolyline: Ring(image, std::get<Polyline>(g).points, false, colour, t); break;
    case GeometryKind::kPointSet:
      for (const Point& p : std::get<PointSet>(g).points) cv::circle(image, Fixed(p), 3 << kShift, colour, t, cv::LINE_AA, kShift);
      break;
    case GeometryKind::kCircle: {
      const Circle& c = std::get<Circle>(g);
      cv::circle(image, Fixed(c.centre), static_cast<int>(c.radius * (1 << kShift)), colour, t, cv::LINE_AA, kShift);
      break;
    }
    case GeometryKind::kGrasp: break;  // drawn below with the object's grasps
  }
  std::vector<Grasp> grasps = object.grasps;
  if (const auto* grasp = std::get_if<Grasp>(&g)) grasps.push_back(*grasp);
  for (const Grasp& grasp : grasps) {
    const auto corners = ToVector(Corners(grasp));
    Ring(image, corners, true, cv::Scalar(255, 255, 255) - colour, 1);
    Ring(image, {(corners[0] + corners[3]) / 2, (corners[1] + corners[2]) / 2}, false, colour, 1);
  }
  if (object.keypoints) {
    for (size_t i = 0; i < object.keypoints->points.size(); ++i)
      if (i >= object.keypoints->visibility.size() || object.keypoints->visibility[i] > 0)
        cv::circle(image, Fixed(object.keypoints->points[i]), 2 << kShift, colour, cv::FILLED, cv::LINE_AA, kShift);
  }
}

cv::Mat Annotated(const cv::Mat& image, const Sample& sample) {
  cv::Mat out;
  if (image.channels() == 1) cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  else if (image.channels() == 4) cv::cvtColor(image, out, cv::COLOR_BGRA2BGR);
  else out = image.clone();
  for (const Object& object : sample.objects) DrawObject(out, object);
  return out;
}

}  // namespace

cv::Mat DrawPreview(const cv::Mat& before, const Sample& input, const cv::Mat& after, const Sample& output) {
  const cv::Mat left = Annotated(before, input), right = Annotated(after, output);
  constexpr int kGap = 8;
  cv::Mat canvas(std::max(left.rows, right.rows), left.cols + kGap + right.cols, CV_8UC3, cv::Scalar::all(40));
  left.copyTo(canvas(cv::Rect(0, 0, left.cols, left.rows)));
  right.copyTo(canvas(cv::Rect(left.cols + kGap, 0, right.cols, right.rows)));
  return canvas;
}

}  // namespace graspkit::augment
