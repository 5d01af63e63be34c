// SPDX-License-Identifier: MIT
#include "core/geometry_ops.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "core/angle_conventions.h"
#include "core/rle.h"
#include "core/rle_spans.h"

namespace graspkit {
namespace {

// centre + R(angle) * (dx, dy) for the four half-extent sign pairs of the corner order.
std::array<Point, 4> RectangleCorners(double cx, double cy, double w, double h, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const double hw = w / 2, hh = h / 2;
  const double dx[4] = {-hw, hw, hw, -hw};
  const double dy[4] = {-hh, -hh, hh, hh};
  std::array<Point, 4> corners;
  for (int i = 0; i < 4; ++i) {
    corners[i] = Point(cx + c * dx[i] - s * dy[i], cy + s * dx[i] + c * dy[i]);
  }
  return corners;
}

template <typename Container>
Box BoxOfPoints(const Container& points) {
  if (points.empty()) return Box{};
  Box box{points[0].x, points[0].y, points[0].x, points[0].y};
  for (const Point& p : points) {
    box.x0 = std::min(box.x0, p.x);
    box.y0 = std::min(box.y0, p.y);
    box.x1 = std::max(box.x1, p.x);
    box.y1 = std::max(box.y1, p.y);
  }
  return box;
}

double Cross(const Point& o, const Point& a, const Point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

}  // namespace

std::array<Point, 4> Corners(const RotatedBox& box) {
  return RectangleCorners(box.cx, box.cy, box.w, box.h, box.angle_rad);
}

std::array<Point, 4> Corners(const Grasp& grasp) {
  return RectangleCorners(grasp.cx, grasp.cy, grasp.opening, grasp.jaw, grasp.angle_rad);
}

std::array<Point, 4> Corners(const Box& box) {
  return {Point(box.x0, box.y0), Point(box.x1, box.y0), Point(box.x1, box.y1),
          Point(box.x0, box.y1)};
}

Box BoundingBox(const std::vector<Point>& points) { return BoxOfPoints(points); }

Box BoundingBox(const Geometry& geometry) {
  struct Visitor {
    Box operator()(const Box& b) const { return b; }
    Box operator()(const RotatedBox& b) const { return BoxOfPoints(Corners(b)); }
    Box operator()(const Polygon& p) const {
      bool first = true;
      Box box;
      for (const auto& ring : p.rings) {
        if (ring.empty()) continue;
        const Box r = BoxOfPoints(ring);
        if (first) {
          box = r;
          first = false;
        } else {
          box = Box{std::min(box.x0, r.x0), std::min(box.y0, r.y0), std::max(box.x1, r.x1),
                    std::max(box.y1, r.y1)};
        }
      }
      return box;
    }
    Box operator()(const Mask& m) const { return rle::BoundingBox(m); }
    Box operator()(const Polyline& l) const { return BoxOfPoints(l.points); }
    Box operator()(const PointSet& s) const { return BoxOfPoints(s.points); }
    Box operator()(const Circle& c) const {
      return Box{c.centre.x - c.radius, c.centre.y - c.radius, c.centre.x + c.radius,
                 c.centre.y + c.radius};
    }
    Box operator()(const Grasp& g) const { return BoxOfPoints(Corners(g)); }
  };
  return std::visit(Visitor{}, geometry);
}

double SignedArea(const std::vector<Point>& ring) {
  const size_t n = ring.size();
  if (n < 3) return 0;
  // Relative to the first vertex: keeps precision for rings far from the origin.
  const Point o = ring[0];
  double twice = 0;
  for (size_t i = 1; i + 1 < n; ++i) twice += Cross(o, ring[i], ring[i + 1]);
  return twice / 2;
}

AreaMoments PolygonMoments(const Polygon& polygon) {
  double a = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (const auto& ring : polygon.rings) {
    double ra = 0, rx = 0, ry = 0, rxx = 0, rxy = 0, ryy = 0;
    for (size_t i = 0; i < ring.size(); ++i) {
      const Point& p = ring[i];
      const Point& q = ring[(i + 1) % ring.size()];
      const double c = p.x * q.y - q.x * p.y;
      ra += c;
      rx += (p.x + q.x) * c;
      ry += (p.y + q.y) * c;
      rxx += (p.x * p.x + p.x * q.x + q.x * q.x) * c;
      ryy += (p.y * p.y + p.y * q.y + q.y * q.y) * c;
      rxy += (p.x * q.y + 2 * p.x * p.y + 2 * q.x * q.y + q.x * p.y) * c;
    }
    const double sign = ra < 0 ? -1.0 : 1.0;
    a += sign * ra / 2;
    sx += sign * rx / 6;
    sy += sign * ry / 6;
    sxx += sign * rxx / 12;
    syy += sign * ryy / 12;
    sxy += sign * rxy / 24;
  }
  AreaMoments m;
  m.area = a;
  if (a <= 0) return m;
  m.cx = sx / a;
  m.cy = sy / a;
  m.mu20 = sxx / a - m.cx * m.cx;
  m.mu02 = syy / a - m.cy * m.cy;
  m.mu11 = sxy / a - m.cx * m.cy;
  return m;
}

AreaMoments MaskMoments(const Mask& mask) {
  const cv::Moments cm = cv::moments(rle::Decode(mask), /*binaryImage=*/true);
  AreaMoments m;
  m.area = cm.m00;
  if (cm.m00 <= 0) return m;
  m.cx = cm.m10 / cm.m00 + 0.5;
  m.cy = cm.m01 / cm.m00 + 0.5;
  // A unit square adds 1/12 to its own second moment about each axis.
  m.mu20 = cm.mu20 / cm.m00 + 1.0 / 12;
  m.mu02 = cm.mu02 / cm.m00 + 1.0 / 12;
  m.mu11 = cm.mu11 / cm.m00;
  return m;
}

double Area(const Geometry& geometry) {
  struct Visitor {
    double operator()(const Box& b) const { return b.Area(); }
    double operator()(const RotatedBox& b) const { return b.w * b.h; }
    double operator()(const Polygon& p) const {
      double sum = 0;
      for (const auto& ring : p.rings) sum += std::abs(SignedArea(ring));
      return sum;
    }
    double operator()(const Mask& m) const { return rle::Area(m); }
    double operator()(const Polyline&) const { return 0; }
    double operator()(const PointSet&) const { return 0; }
    double operator()(const Circle& c) const { return std::numbers::pi * c.radius * c.radius; }
    double operator()(const Grasp& g) const { return g.opening * g.jaw; }
  };
  return std::visit(Visitor{}, geometry);
}

Polygon PolygonOf(const Box& box) {
  const auto c = Corners(box);
  return Polygon{{std::vector<Point>(c.begin(), c.end())}};
}

Polygon PolygonOf(const RotatedBox& box) {
  const auto c = Corners(box);
  return Polygon{{std::vector<Point>(c.begin(), c.end())}};
}

Polygon PolygonOf(const Circle& circle, int vertices) {
  GRASPKIT_CHECK(vertices >= 3, "a circle needs at least 3 polygon vertices");
  std::vector<Point> ring(vertices);
  for (int i = 0; i < vertices; ++i) {
    const double a = 2 * std::numbers::pi * i / vertices;
    ring[i] = Point(circle.centre.x + circle.radius * std::cos(a),
                    circle.centre.y + circle.radius * std::sin(a));
  }
  return Polygon{{std::move(ring)}};
}

std::vector<Point> AllPoints(const Polygon& polygon) {
  size_t n = 0;
  for (const auto& ring : polygon.rings) n += ring.size();
  std::vector<Point> points;
  points.reserve(n);
  for (const auto& ring : polygon.rings) points.insert(points.end(), ring.begin(), ring.end());
  return points;
}

std::vector<Point> ConvexHull(std::vector<Point> points) {
  std::sort(points.begin(), points.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const size_t n = points.size();
  if (n < 3) return points;
  // Monotone chain keeping strict turns only; positive cross = clockwise on screen (y down).
  std::vector<Point> hull(2 * n);
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = n - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

RotatedBox MinAreaRect(const std::vector<Point>& points) {
  const std::vector<Point> hull = ConvexHull(points);
  const size_t n = hull.size();
  if (n == 0) return RotatedBox{};
  if (n == 1) return RotatedBox{hull[0].x, hull[0].y, 0, 0, 0};
  if (n == 2) {
    const Point d = hull[1] - hull[0];
    return Canonical(RotatedBox{(hull[0].x + hull[1].x) / 2, (hull[0].y + hull[1].y) / 2,
                                std::hypot(d.x, d.y), 0, std::atan2(d.y, d.x)});
  }
  // Rotating calipers: the optimal rectangle has a side on a hull edge (Freeman and
  // Shapira). For edge i with unit direction u and inward normal v, three calipers track
  // the vertices extreme along +u, +v and -u; each only moves forward as i advances.
  auto dot = [](const Point& a, const Point& b) { return a.x * b.x + a.y * b.y; };
  auto next = [n](size_t i) { return i + 1 == n ? 0 : i + 1; };
  size_t far_u = 1, far_v = 1, near_u = 1;
  double best_area = std::numeric_limits<double>::infinity();
  RotatedBox best;
  for (size_t i = 0; i < n; ++i) {
    const Point& p = hull[i];
    const Point e = hull[next(i)] - p;
    const double len = std::hypot(e.x, e.y);
    const Point u = e / len;
    const Point v(-u.y, u.x);  // hull is clockwise on screen: interior on this side
    // Moves caliper k forward while the projection on sign * dir does not decrease.
    auto advance = [&](size_t& k, const Point& dir, double sign) {
      double here = sign * dot(hull[k] - p, dir);
      for (size_t steps = 0; steps < n; ++steps) {
        const double there = sign * dot(hull[next(k)] - p, dir);
        if (there < here) break;
        k = next(k);
        here = there;
      }
    };
    advance(far_u, u, 1);
    if (i == 0) far_v = far_u;
    advance(far_v, v, 1);
    if (i == 0) near_u = far_v;
    advance(near_u, u, -1);
    const double u_max = dot(hull[far_u] - p, u);
    const double u_min = dot(hull[near_u] - p, u);
    const double v_max = dot(hull[far_v] - p, v);
    const double area = (u_max - u_min) * v_max;
    if (area < best_area) {
      best_area = area;
      const double um = (u_max + u_min) / 2, vm = v_max / 2;
      best = RotatedBox{p.x + u.x * um + v.x * vm, p.y + u.y * um + v.y * vm, u_max - u_min,
                        v_max, std::atan2(u.y, u.x)};
    }
  }
  return Canonical(best);
}

RotatedBox MinAreaRect(const Polygon& polygon) { return MinAreaRect(AllPoints(polygon)); }

RotatedBox MinAreaRect(const Mask& mask) {
  // Only the top and bottom of each column's pixels can lie on the hull.
  std::vector<int> top(mask.width, mask.height), bottom(mask.width, 0);
  rle_internal::ForEachColumnSpan(mask, [&](int column, int row_begin, int row_end) {
    top[column] = std::min(top[column], row_begin);
    bottom[column] = std::max(bottom[column], row_end);
  });
  std::vector<Point> corners;
  for (int c = 0; c < mask.width; ++c) {
    if (top[c] >= bottom[c]) continue;
    corners.insert(corners.end(), {Point(c, top[c]), Point(c + 1, top[c]), Point(c, bottom[c]),
                                   Point(c + 1, bottom[c])});
  }
  return MinAreaRect(corners);
}

double WrapAngle(double angle, double lo, double period) {
  double r = std::fmod(angle - lo, period);
  if (r < 0) r += period;
  if (r >= period) r = 0;  // -tiny + period rounds up to period
  return lo + r;
}

}  // namespace graspkit
