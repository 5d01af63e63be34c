// SPDX-License-Identifier: MIT
#include "infer/dota_poly_iou.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace graspkit::infer {
namespace {

constexpr double kEps = 1e-8;

int Sign(double d) { return (d > kEps) - (d < -kEps); }
bool Same(const Point& a, const Point& b) { return Sign(a.x - b.x) == 0 && Sign(a.y - b.y) == 0; }
double Cross(const Point& o, const Point& a, const Point& b) {
  return (a.x - o.x) * (b.y - o.y) - (b.x - o.x) * (a.y - o.y);
}

// Signed shoelace area (positive for counter-clockwise in a y-up frame).
double SignedShoelace(std::span<const Point> ps) {
  double s = 0;
  for (size_t i = 0; i < ps.size(); ++i) {
    const Point& a = ps[i];
    const Point& b = ps[(i + 1) % ps.size()];
    s += a.x * b.y - a.y * b.x;
  }
  return s / 2.0;
}

// Keeps the part of `poly` strictly left of the line a -> b (in place).
void CutLeftOf(std::vector<Point>& poly, const Point& a, const Point& b, std::vector<Point>& scratch) {
  scratch.clear();
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Point& p = poly[i];
    const Point& next = poly[(i + 1) % n];
    const int sp = Sign(Cross(a, b, p)), sn = Sign(Cross(a, b, next));
    if (sp > 0) scratch.push_back(p);
    if (sp != sn) {
      const double s1 = Cross(a, b, p), s2 = Cross(a, b, next);
      // polyiou writes no point when s2 - s1 is within the tolerance.
      if (Sign(s2 - s1) != 0) scratch.push_back(Point((p.x * s2 - next.x * s1) / (s2 - s1), (p.y * s2 - next.y * s1) / (s2 - s1)));
    }
  }
  poly.clear();
  for (size_t i = 0; i < scratch.size(); ++i)
    if (i == 0 || !Same(scratch[i], scratch[i - 1])) poly.push_back(scratch[i]);
  while (poly.size() > 1 && Same(poly.back(), poly.front())) poly.pop_back();
}

// Signed intersection area of triangles (O, a, b) and (O, c, d), O the origin.
double TriangleIntersection(Point a, Point b, Point c, Point d, std::vector<Point>& poly,
                            std::vector<Point>& scratch) {
  const Point o(0, 0);
  const int s1 = Sign(Cross(o, a, b)), s2 = Sign(Cross(o, c, d));
  if (s1 == 0 || s2 == 0) return 0.0;
  if (s1 == -1) std::swap(a, b);
  if (s2 == -1) std::swap(c, d);
  poly.assign({o, a, b});
  CutLeftOf(poly, o, c, scratch);
  CutLeftOf(poly, c, d, scratch);
  CutLeftOf(poly, d, o, scratch);
  const double area = std::fabs(SignedShoelace(poly));
  return s1 * s2 == -1 ? -area : area;
}

}  // namespace

double DotaPolygonIou(std::span<const Point> p_in, std::span<const Point> q_in) {
  std::vector<Point> p(p_in.begin(), p_in.end()), q(q_in.begin(), q_in.end());
  if (SignedShoelace(p) < 0) std::reverse(p.begin(), p.end());
  if (SignedShoelace(q) < 0) std::reverse(q.begin(), q.end());
  std::vector<Point> poly, scratch;
  poly.reserve(16);
  scratch.reserve(16);
  double inter = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = 0; j < q.size(); ++j)
      inter += TriangleIntersection(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()], poly, scratch);
  const double union_area = std::fabs(SignedShoelace(p)) + std::fabs(SignedShoelace(q)) - inter;
  return inter / union_area;
}

double DotaBoxPrefilterIou(const Box& a, const Box& b) {
  const double iw = std::max(std::min(a.x1, b.x1) - std::max(a.x0, b.x0) + 1.0, 0.0);
  const double ih = std::max(std::min(a.y1, b.y1) - std::max(a.y0, b.y0) + 1.0, 0.0);
  const double inter = iw * ih;
  const double uni = (a.x1 - a.x0 + 1.0) * (a.y1 - a.y0 + 1.0) + (b.x1 - b.x0 + 1.0) * (b.y1 - b.y0 + 1.0) - inter;
  return inter / uni;
}

}  // namespace graspkit::infer
