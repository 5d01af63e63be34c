// SPDX-License-Identifier: MIT
#include "augment/projective.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace graspkit::augment {

Homography Identity() { return Homography::eye(); }

Homography Translation(double dx, double dy) { return {1, 0, dx, 0, 1, dy, 0, 0, 1}; }

Homography Scaling(double sx, double sy, Point about) {
  return Translation(about.x, about.y) * Homography(sx, 0, 0, 0, sy, 0, 0, 0, 1) *
         Translation(-about.x, -about.y);
}

Homography Rotation(double angle_rad, Point about) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  // y points down, so this standard matrix turns clockwise on screen for positive angles.
  return Translation(about.x, about.y) * Homography(c, -s, 0, s, c, 0, 0, 0, 1) *
         Translation(-about.x, -about.y);
}

Homography Shear(double shear_x_rad, double shear_y_rad, Point about) {
  return Translation(about.x, about.y) *
         Homography(1, std::tan(shear_x_rad), 0, std::tan(shear_y_rad), 1, 0, 0, 0, 1) *
         Translation(-about.x, -about.y);
}

Homography HorizontalFlip(double width) { return {-1, 0, width, 0, 1, 0, 0, 0, 1}; }
Homography VerticalFlip(double height) { return {1, 0, 0, 0, -1, height, 0, 0, 1}; }

Homography FromFourPoints(const std::vector<Point>& from, const std::vector<Point>& to) {
  GRASPKIT_CHECK(from.size() == 4 && to.size() == 4, "four points each");
  std::vector<cv::Point2f> a, b;
  for (int i = 0; i < 4; ++i) {
    a.emplace_back(static_cast<float>(from[i].x), static_cast<float>(from[i].y));
    b.emplace_back(static_cast<float>(to[i].x), static_cast<float>(to[i].y));
  }
  return Homography(cv::Mat(cv::getPerspectiveTransform(a, b)));
}

Point Apply(const Homography& h, Point p) {
  const double w = h(2, 0) * p.x + h(2, 1) * p.y + h(2, 2);
  return {(h(0, 0) * p.x + h(0, 1) * p.y + h(0, 2)) / w, (h(1, 0) * p.x + h(1, 1) * p.y + h(1, 2)) / w};
}

std::vector<Point> Apply(const Homography& h, const std::vector<Point>& points) {
  std::vector<Point> out;
  out.reserve(points.size());
  for (const Point& p : points) out.push_back(Apply(h, p));
  return out;
}

bool IsAffine(const Homography& h) { return h(2, 0) == 0 && h(2, 1) == 0 && h(2, 2) == 1; }

cv::Matx22d Jacobian(const Homography& h, Point at) {
  const double w = h(2, 0) * at.x + h(2, 1) * at.y + h(2, 2);
  const double u = h(0, 0) * at.x + h(0, 1) * at.y + h(0, 2);
  const double v = h(1, 0) * at.x + h(1, 1) * at.y + h(1, 2);
  // d(u/w) = (du * w - u * dw) / w^2.
  return {(h(0, 0) * w - u * h(2, 0)) / (w * w), (h(0, 1) * w - u * h(2, 1)) / (w * w),
          (h(1, 0) * w - v * h(2, 0)) / (w * w), (h(1, 1) * w - v * h(2, 1)) / (w * w)};
}

bool Mirrors(const Homography& h, Point at) { return cv::determinant(Jacobian(h, at)) < 0; }

bool IsSimilarity(const Homography& h, double tolerance) {
  if (!IsAffine(h)) return false;
  const double a = h(0, 0), b = h(0, 1), c = h(1, 0), d = h(1, 1);
  const double scale = std::abs(a) + std::abs(b) + std::abs(c) + std::abs(d);
  if (scale == 0) return false;
  // Rotation-scale [a -c; c a] or its mirror [a c; c -a].
  const bool turns = std::abs(a - d) <= tolerance * scale && std::abs(b + c) <= tolerance * scale;
  const bool mirrors = std::abs(a + d) <= tolerance * scale && std::abs(b - c) <= tolerance * scale;
  return turns || mirrors;
}

bool IsPixelExact(const Homography& h) {
  if (!IsAffine(h) || h(0, 1) != 0 || h(1, 0) != 0) return false;
  if (std::abs(h(0, 0)) != 1 || std::abs(h(1, 1)) != 1) return false;
  return h(0, 2) == std::round(h(0, 2)) && h(1, 2) == std::round(h(1, 2));
}

Homography ToPixelIndexFrame(const Homography& h) {
  // index = continuous - 0.5 on both sides of the map.
  return Translation(-0.5, -0.5) * h * Translation(0.5, 0.5);
}

}  // namespace graspkit::augment
