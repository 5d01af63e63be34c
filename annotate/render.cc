// SPDX-License-Identifier: MIT
#include "annotate/render.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::annotate {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
constexpr double kOne = 1 << kShift;

// The pixel frame's point p lies at OpenCV's pixel-centre coordinates p - (0.5, 0.5).
cv::Point Fixed(const Point& p) {
  return {static_cast<int>(std::lround((p.x - 0.5) * kOne)), static_cast<int>(std::lround((p.y - 0.5) * kOne))};
}

void Segment(cv::Mat& canvas, Point a, Point b, const cv::Scalar& colour, int thickness, RenderStyle::Line line) {
  if (line == RenderStyle::Line::kSolid) {
    cv::line(canvas, Fixed(a), Fixed(b), colour, thickness, cv::LINE_8, kShift);
    return;
  }
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const double dash = 4.0 * thickness, gap = 3.0 * thickness;
  if (length <= 0) return;
  const Point step = (b - a) * (1.0 / length);
  for (double t = 0; t < length; t += dash + gap)
    cv::line(canvas, Fixed(a + step * t), Fixed(a + step * std::min(t + dash, length)), colour, thickness, cv::LINE_8,
             kShift);
}

void Path(cv::Mat& canvas, const std::vector<Point>& points, bool closed, const cv::Scalar& colour,
          const RenderStyle& style, int thickness) {
  for (size_t i = 0; i + 1 < points.size(); ++i) Segment(canvas, points[i], points[i + 1], colour, thickness, style.line);
  if (closed && points.size() > 2) Segment(canvas, points.back(), points.front(), colour, thickness, style.line);
}

// A tick from the middle of edge a -> b pointing away from `centre`: the head mark.
void HeadTick(cv::Mat& canvas, Point a, Point b, Point centre, const cv::Scalar& colour, const RenderStyle& style) {
  const Point mid = (a + b) * 0.5;
  Point normal(-(b.y - a.y), b.x - a.x);
  const double n = std::hypot(normal.x, normal.y);
  if (n <= 0) return;
  normal *= 1.0 / n;
  if ((mid - centre).dot(normal) < 0) normal *= -1.0;
  const double length = std::max(10.0, 6.0 * style.thickness);
  Segment(canvas, mid, mid + normal * length, colour, style.thickness, RenderStyle::Line::kSolid);
}

void FillMask(cv::Mat& canvas, const Mask& mask, const cv::Scalar& colour, const RenderStyle& style) {
  const cv::Mat pixels = rle::Decode(mask);
  const cv::Rect overlap = cv::Rect(0, 0, pixels.cols, pixels.rows) & cv::Rect(0, 0, canvas.cols, canvas.rows);
  if (overlap.empty()) return;
  if (style.fill_alpha > 0) {
    cv::Mat roi = canvas(overlap);
    cv::Mat tinted = roi.clone();
    tinted.setTo(colour, pixels(overlap));
    cv::addWeighted(tinted, style.fill_alpha, roi, 1 - style.fill_alpha, 0, roi);
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(pixels(overlap).clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  for (const auto& contour : contours) {
    std::vector<Point> ring;
    for (const cv::Point& p : contour) ring.push_back({p.x + 0.5, p.y + 0.5});  // pixel centres
    Path(canvas, ring, /*closed=*/true, colour, style, std::max(1, style.thickness / 2));
  }
}

void RenderGrasp(cv::Mat& canvas, const Grasp& grasp, const cv::Scalar& colour, const RenderStyle& style) {
  const std::array<Point, 4> c = Corners(grasp);
  // p0 -> p1 and p2 -> p3 run along the closing direction; p1 -> p2 and p3 -> p0 are the
  // two finger plates.
  Segment(canvas, c[0], c[1], colour, std::max(1, style.thickness / 2), style.line);
  Segment(canvas, c[2], c[3], colour, std::max(1, style.thickness / 2), style.line);
  Segment(canvas, c[1], c[2], colour, 2 * style.thickness, style.line);
  Segment(canvas, c[3], c[0], colour, 2 * style.thickness, style.line);
  const Point centre(grasp.cx, grasp.cy);
  const Point half(std::cos(grasp.angle_rad) * grasp.opening / 2, std::sin(grasp.angle_rad) * grasp.opening / 2);
  for (const Point& tip : {centre + half * 0.8, centre - half * 0.8}) {
    cv::arrowedLine(canvas, Fixed(centre), Fixed(tip), colour, std::max(1, style.thickness / 2), cv::LINE_8, kShift,
                    0.25);
  }
}

bool Dark(const cv::Scalar& bgr) { return 0.114 * bgr[0] + 0.587 * bgr[1] + 0.299 * bgr[2] < 140; }

}  // namespace

cv::Scalar ClassColour(int class_index) {
  // matplotlib's tab20 order: ten strong colours, then their light partners (as RGB).
  static const std::array<std::array<int, 3>, 20> kRgb = {{
      {31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189},
      {140, 86, 75}, {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207},
      {174, 199, 232}, {255, 187, 120}, {152, 223, 138}, {255, 152, 150}, {197, 176, 213},
      {196, 156, 148}, {247, 182, 210}, {199, 199, 199}, {219, 219, 141}, {158, 218, 229},
  }};
  const auto& rgb = kRgb[static_cast<size_t>(std::abs(class_index)) % kRgb.size()];
  return cv::Scalar(rgb[2], rgb[1], rgb[0]);
}

RenderStyle StyleFor(const cv::Mat& image) {
  RenderStyle style;
  const int short_side = std::min(image.cols, image.rows);
  style.thickness = std::max(2, static_cast<int>(std::lround(short_side / 300.0)));
  style.font_scale = std::max(0.4, short_side / 1000.0);
  return style;
}

void RenderTag(cv::Mat& canvas, const std::string& text, cv::Point2d at, const cv::Scalar& colour,
               const RenderStyle& style) {
  if (text.empty()) return;
  int baseline = 0;
  const int font_thickness = std::max(1, static_cast<int>(std::lround(style.font_scale * 2)));
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, style.font_scale, font_thickness, &baseline);
  const int pad = 2;
  const int w = size.width + 2 * pad, h = size.height + baseline + 2 * pad;
  int x = static_cast<int>(std::floor(at.x)), y = static_cast<int>(std::floor(at.y)) - h;
  if (y < 0) y = static_cast<int>(std::floor(at.y));  // no room above: inside the object
  x = std::clamp(x, 0, std::max(0, canvas.cols - w));
  y = std::clamp(y, 0, std::max(0, canvas.rows - h));
  cv::rectangle(canvas, cv::Rect(x, y, w, h), colour, cv::FILLED);
  const cv::Scalar ink = Dark(colour) ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0);
  cv::putText(canvas, text, {x + pad, y + pad + size.height}, cv::FONT_HERSHEY_SIMPLEX, style.font_scale, ink,
              font_thickness, cv::LINE_AA);
}

void RenderObject(cv::Mat& canvas, const Object& object, const cv::Scalar& colour, const RenderStyle& style,
                  const std::string& label) {
  const Geometry& g = object.geometry;
  switch (KindOf(g)) {
    case GeometryKind::kBox: {
      const auto c = Corners(std::get<Box>(g));
      Path(canvas, {c.begin(), c.end()}, true, colour, style, style.thickness);
      break;
    }
    case GeometryKind::kRotatedBox: {
      const RotatedBox& box = std::get<RotatedBox>(g);
      const auto c = Corners(box);
      Path(canvas, {c.begin(), c.end()}, true, colour, style, style.thickness);
      HeadTick(canvas, c[0], c[1], {box.cx, box.cy}, colour, style);
      break;
    }
    case GeometryKind::kPolygon:
      for (const auto& ring : std::get<Polygon>(g).rings) {
        Path(canvas, ring, true, colour, style, style.thickness);
        if (ring.size() == 4) {
          const Point centre = (ring[0] + ring[1] + ring[2] + ring[3]) * 0.25;
          HeadTick(canvas, ring[0], ring[1], centre, colour, style);
        }
      }
      break;
    case GeometryKind::kMask: FillMask(canvas, std::get<Mask>(g), colour, style); break;
    case GeometryKind::kPolyline: Path(canvas, std::get<Polyline>(g).points, false, colour, style, style.thickness); break;
    case GeometryKind::kPointSet:
      for (const Point& p : std::get<PointSet>(g).points)
        cv::circle(canvas, Fixed(p), static_cast<int>(kOne * (style.thickness + 1)), colour, cv::FILLED, cv::LINE_8,
                   kShift);
      break;
    case GeometryKind::kCircle: {
      const Circle& c = std::get<Circle>(g);
      cv::circle(canvas, Fixed(c.centre), static_cast<int>(std::lround(c.radius * kOne)), colour, style.thickness,
                 cv::LINE_8, kShift);
      break;
    }
    case GeometryKind::kGrasp: RenderGrasp(canvas, std::get<Grasp>(g), colour, style); break;
  }
  for (const Grasp& grasp : object.grasps) RenderGrasp(canvas, grasp, colour, style);

  std::string text = label;
  if (object.track_id) text += (text.empty() ? "#" : " #") + std::to_string(*object.track_id);
  const Box extent = BoundingBox(g);
  RenderTag(canvas, text, {extent.x0, extent.y0}, colour, style);
}

void RenderLegend(cv::Mat& canvas, const RenderStyle& style) {
  const cv::Scalar white(255, 255, 255), dark(40, 40, 40);
  RenderStyle legend = style;
  const int line_height = static_cast<int>(30 * style.font_scale / 0.5);
  const int width = static_cast<int>(std::lround(line_height * 9.0));
  cv::rectangle(canvas, cv::Rect(0, 0, std::min(width, canvas.cols), std::min(2 * line_height, canvas.rows)), dark,
                cv::FILLED);
  const double y0 = line_height * 0.5, x0 = 6, x1 = x0 + 2.0 * line_height;
  legend.line = RenderStyle::Line::kSolid;
  Segment(canvas, {x0, y0}, {x1, y0}, white, style.thickness, legend.line);
  cv::putText(canvas, "truth (MISSED: no detection)", {static_cast<int>(x1) + 6, static_cast<int>(y0 + 5)},
              cv::FONT_HERSHEY_SIMPLEX, style.font_scale * 0.8, white, 1, cv::LINE_AA);
  Segment(canvas, {x0, y0 + line_height}, {x1, y0 + line_height}, white, style.thickness, RenderStyle::Line::kDashed);
  cv::putText(canvas, "detection (TP matched, FP)", {static_cast<int>(x1) + 6, static_cast<int>(y0 + line_height + 5)},
              cv::FONT_HERSHEY_SIMPLEX, style.font_scale * 0.8, white, 1, cv::LINE_AA);
}

}  // namespace graspkit::annotate
