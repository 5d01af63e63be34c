// SPDX-License-Identifier: MIT
#include "augment/clip.h"

#include <algorithm>
#include <cmath>

#include <boost/geometry.hpp>
#include <opencv2/imgproc.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include "core/geometry_ops.h"

namespace graspkit::augment {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
// Boost's "clockwise" assumes y up; screen-clockwise rings are counter-clockwise to it.
using BPolygon = bg::model::polygon<BPoint, /*ClockWise=*/false, /*Closed=*/false>;
using BMultiPolygon = bg::model::multi_polygon<BPolygon>;

namespace {

constexpr double kEps = 1e-9;

double Cross(Point a, Point b, Point p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

// Sutherland-Hodgman: the part of `subject` on the inner side of every region edge.
std::vector<Point> ClipConvex(const std::vector<Point>& subject, const ConvexRegion& region) {
  std::vector<Point> out = subject;
  for (size_t e = 0; e < region.size() && !out.empty(); ++e) {
    const Point a = region[e], b = region[(e + 1) % region.size()];
    std::vector<Point> in;
    in.swap(out);
    for (size_t i = 0; i < in.size(); ++i) {
      const Point p = in[i], q = in[(i + 1) % in.size()];
      const double dp = Cross(a, b, p), dq = Cross(a, b, q);
      if (dp >= 0) out.push_back(p);
      if ((dp >= 0) != (dq >= 0)) {
        const double t = dp / (dp - dq);
        out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
      }
    }
  }
  return out;
}

std::vector<Point> WithoutRepeats(const std::vector<Point>& ring) {
  std::vector<Point> out;
  for (const Point& p : ring) {
    if (out.empty() || std::abs(p.x - out.back().x) > kEps || std::abs(p.y - out.back().y) > kEps) out.push_back(p);
  }
  while (out.size() > 1 && std::abs(out.front().x - out.back().x) <= kEps &&
         std::abs(out.front().y - out.back().y) <= kEps)
    out.pop_back();
  return out;
}

// Gives `ring` the orientation of `like` and starts it at the vertex nearest `start`.
void Orient(std::vector<Point>& ring, bool clockwise, Point start) {
  if ((SignedArea(ring) > 0) != clockwise) std::reverse(ring.begin(), ring.end());
  size_t best = 0;
  double best_d = INFINITY;
  for (size_t i = 0; i < ring.size(); ++i) {
    const double d = std::hypot(ring[i].x - start.x, ring[i].y - start.y);
    if (d < best_d) best_d = d, best = i;
  }
  std::rotate(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(best), ring.end());
}

BPolygon ToBoost(const std::vector<Point>& ring) {
  BPolygon poly;
  for (const Point& p : ring) poly.outer().emplace_back(p.x, p.y);
  bg::correct(poly);
  return poly;
}

}  // namespace

ConvexRegion CanvasRegion(cv::Size size) {
  const double w = size.width, h = size.height;
  return {{0, 0}, {w, 0}, {w, h}, {0, h}};
}

ConvexRegion Intersect(const ConvexRegion& a, const ConvexRegion& b) {
  std::vector<Point> out = WithoutRepeats(ClipConvex(a, b));
  if (out.size() < 3 || SignedArea(out) <= kEps) return {};
  return out;
}

ConvexRegion MapRegion(const Homography& h, const ConvexRegion& region) {
  ConvexRegion out = Apply(h, region);
  if (SignedArea(out) < 0) std::reverse(out.begin(), out.end());
  return out;
}

bool Contains(const ConvexRegion& region, Point p) {
  for (size_t e = 0; e < region.size(); ++e) {
    const Point a = region[e], b = region[(e + 1) % region.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (Cross(a, b, p) < -kEps * std::max(1.0, len)) return false;
  }
  return !region.empty();
}

bool ContainsAll(const ConvexRegion& region, const std::vector<Point>& points) {
  return std::all_of(points.begin(), points.end(), [&](Point p) { return Contains(region, p); });
}

void SnapInside(std::vector<Point>& points, const ConvexRegion& region, double tolerance) {
  for (Point& p : points) {
    for (size_t e = 0; e < region.size(); ++e) {
      const Point a = region[e], b = region[(e + 1) % region.size()];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      const double inside = Cross(a, b, p) / len;  // signed distance, positive inside
      if (inside >= 0 || inside < -tolerance) continue;
      // Onto the edge's line; exact for axis-aligned edges (one coordinate is set).
      if (a.x == b.x) p.x = a.x;
      else if (a.y == b.y) p.y = a.y;
      else p += Point(-(b.y - a.y), b.x - a.x) * (-inside / len);
    }
  }
}

bool CoversCanvas(const ConvexRegion& region, cv::Size size) { return ContainsAll(region, CanvasRegion(size)); }

std::vector<std::vector<Point>> ClipRing(const std::vector<Point>& input, const ConvexRegion& region) {
  std::vector<Point> ring = WithoutRepeats(input);
  if (ring.size() < 3 || region.empty()) return {};
  if (ContainsAll(region, ring)) {
    SnapInside(ring, region);
    return {ring};
  }
  const bool clockwise = SignedArea(ring) >= 0;
  std::vector<std::vector<Point>> parts;
  const BPolygon subject = ToBoost(ring);
  if (bg::is_valid(subject)) {
    BMultiPolygon result;
    bg::intersection(subject, ToBoost(region), result);
    for (const BPolygon& piece : result) {
      std::vector<Point> part;
      for (const BPoint& p : piece.outer()) part.push_back({p.x(), p.y()});
      part = WithoutRepeats(part);
      if (part.size() >= 3 && std::abs(SignedArea(part)) > kEps) parts.push_back(std::move(part));
    }
  } else {
    // Self-intersecting as labelled: Sutherland-Hodgman keeps the area, in one ring.
    std::vector<Point> part = WithoutRepeats(ClipConvex(ring, region));
    if (part.size() >= 3 && std::abs(SignedArea(part)) > kEps) parts.push_back(std::move(part));
  }
  for (std::vector<Point>& part : parts) {
    SnapInside(part, region);
    Orient(part, clockwise, ring.front());
  }
  return parts;
}

std::vector<std::vector<Point>> ClipPolyline(const std::vector<Point>& line, const ConvexRegion& region) {
  std::vector<std::vector<Point>> parts;
  if (region.empty()) return parts;
  if (line.size() == 1) {
    if (Contains(region, line[0])) parts.push_back(line);
    for (auto& part : parts) SnapInside(part, region);
    return parts;
  }
  std::vector<Point> current;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Point p = line[i], q = line[i + 1];
    // Cyrus-Beck: the parameter interval [t0, t1] of p + t (q - p) inside every edge.
    double t0 = 0, t1 = 1;
    for (size_t e = 0; e < region.size() && t0 <= t1; ++e) {
      const Point a = region[e], b = region[(e + 1) % region.size()];
      const double dp = Cross(a, b, p), dq = Cross(a, b, q);
      if (dp < 0 && dq < 0) {
        t1 = -1;
      } else if (dp < 0) {
        t0 = std::max(t0, dp / (dp - dq));
      } else if (dq < 0) {
        t1 = std::min(t1, dp / (dp - dq));
      }
    }
    if (t0 > t1) {
      if (current.size() >= 2) parts.push_back(std::move(current));
      current.clear();
      continue;
    }
    const Point a{p.x + t0 * (q.x - p.x), p.y + t0 * (q.y - p.y)};
    const Point b{p.x + t1 * (q.x - p.x), p.y + t1 * (q.y - p.y)};
    if (t0 > 0 || current.empty()) {
      if (current.size() >= 2) parts.push_back(std::move(current));
      current = {a};
    }
    current.push_back(b);
    if (t1 < 1) {
      parts.push_back(std::move(current));
      current.clear();
    }
  }
  if (current.size() >= 2) parts.push_back(std::move(current));
  for (auto& part : parts) SnapInside(part, region);
  return parts;
}

cv::Mat RegionMask(const ConvexRegion& region, cv::Rect window) {
  cv::Mat inside = cv::Mat::zeros(window.size(), CV_8U);
  if (region.empty()) return inside;
  // cv::fillConvexPoly works in pixel-index coordinates (centres at integers), with
  // kShift fractional bits.
  constexpr int kShift = 8;
  std::vector<cv::Point> poly;
  for (const Point& p : region)
    poly.emplace_back(static_cast<int>(std::lround((p.x - 0.5 - window.x) * (1 << kShift))),
                      static_cast<int>(std::lround((p.y - 0.5 - window.y) * (1 << kShift))));
  cv::fillConvexPoly(inside, poly, 1, cv::LINE_8, kShift);
  return inside;
}

double Length(const std::vector<Point>& line) {
  double total = 0;
  for (size_t i = 0; i + 1 < line.size(); ++i) total += std::hypot(line[i + 1].x - line[i].x, line[i + 1].y - line[i].y);
  return total;
}

}  // namespace graspkit::augment
