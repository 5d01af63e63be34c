// SPDX-License-Identifier: MIT
#include "depth/outline_fits.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Dense>

namespace graspkit::depth {

using Eigen::Vector2d;
using Eigen::Vector3d;

// 2-D principal axes of the points `index` of `uv`: the centre and the major axis (unit).
void Axes2d(const std::vector<Vector2d>& uv, const Index& index, Vector2d& centre, Vector2d& major) {
  // Shifted by the first point for precision, sums in scalars (this runs on every point).
  const Vector2d k = uv[index.front()];
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (size_t i : index) {
    const double x = uv[i].x() - k.x(), y = uv[i].y() - k.y();
    sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
  }
  const double n = static_cast<double>(index.size());
  const double mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cxy = sxy / n - mx * my, cyy = syy / n - my * my;
  centre = k + Vector2d(mx, my);
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);  // the major axis of a 2 x 2 covariance
  major = Vector2d(std::cos(angle), std::sin(angle));
}

// The circle through the points `index` of `uv` (Kasa's algebraic fit).
bool FitCircle(const std::vector<Vector2d>& uv, const Index& index, Vector2d& centre, double& radius) {
  const Vector2d k = uv[index.front()];  // shifted for conditioning
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0, sz = 0;
  for (size_t i : index) {
    const double x = uv[i].x() - k.x(), y = uv[i].y() - k.y(), z = x * x + y * y;
    sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y, sxz += x * z, syz += y * z, sz += z;
  }
  Eigen::Matrix3d a;
  a << sxx, sxy, sx, sxy, syy, sy, sx, sy, static_cast<double>(index.size());
  const Vector3d x = a.ldlt().solve(Vector3d(sxz, syz, sz));
  if (!x.allFinite()) return false;
  // |d|^2 = A dx + B dy + C: centre (A / 2, B / 2), r^2 = C + |centre|^2.
  const Vector2d cc(x[0] / 2, x[1] / 2);
  const double rr = x[2] + cc.squaredNorm();
  if (!(rr > 0)) return false;
  centre = k + cc;
  radius = std::sqrt(rr);
  return true;
}

// FitCircle, then again without the points more than `tolerance` off the circle (a
// handle whose top reaches the rim's band, a neighbour's edge), twice.
bool FitCircleRobust(const std::vector<Vector2d>& uv, Index index, Vector2d& centre, double& radius,
                     double tolerance) {
  if (index.size() < 3 || !FitCircle(uv, index, centre, radius)) return false;
  for (int round = 0; round < 2; ++round) {
    Index kept;
    for (size_t i : index)
      if (std::abs((uv[i] - centre).norm() - radius) <= tolerance) kept.push_back(i);
    if (kept.size() < 3 || kept.size() == index.size()) break;
    index = std::move(kept);
    if (!FitCircle(uv, index, centre, radius)) return false;
  }
  return true;
}

namespace {

// Each image row's outermost points of `index`, as indices into `points`: only they can
// be hull vertices (the image-to-plane map keeps convexity). Points in row-major order
// (ObjectRegion's pixels are) have them as each row's first and last; any other order
// takes them by comparison.
Index RowExtremes(const Points& points, const Index& index) {
  Index extremes;
  bool row_major = true;
  size_t first = index.front(), last = first;
  for (size_t k = 1; k < index.size() && row_major; ++k) {
    const size_t i = index[k];
    const cv::Point& p = points.pixel[i];
    const cv::Point& q = points.pixel[last];
    if (p.y == q.y) {
      row_major = p.x > q.x;
    } else if (p.y > q.y) {
      extremes.push_back(first);
      if (last != first) extremes.push_back(last);
      first = i;
    } else {
      row_major = false;
    }
    last = i;
  }
  if (row_major) {
    extremes.push_back(first);
    if (last != first) extremes.push_back(last);
    return extremes;
  }
  int row_lo = INT32_MAX, row_hi = INT32_MIN;
  for (size_t i : index) row_lo = std::min(row_lo, points.pixel[i].y), row_hi = std::max(row_hi, points.pixel[i].y);
  std::vector<std::pair<int, int>> per_row(row_hi - row_lo + 1, {-1, -1});  // leftmost, rightmost point per row
  for (size_t i : index) {
    auto& [left, right] = per_row[points.pixel[i].y - row_lo];
    if (left < 0 || points.pixel[i].x < points.pixel[left].x) left = static_cast<int>(i);
    if (right < 0 || points.pixel[i].x > points.pixel[right].x) right = static_cast<int>(i);
  }
  extremes.clear();
  for (const auto& [left, right] : per_row)
    for (int i : {left, right})
      if (i >= 0) extremes.push_back(static_cast<size_t>(i));
  return extremes;
}

}  // namespace

// The area centroid of the convex hull of the points `index`: Andrew's monotone chain
// over the rows' extremes, ordered along the direction the rows advance in the plane
// (they arrive in row order, so the insertion sort has almost nothing to move).
Vector2d HullCentroid(const Points& points, const Index& index, const Vector2d& fallback) {
  const Vector2d origin = points.uv[index.front()];  // offsets keep the cross products' digits
  std::vector<Vector2d> q;
  for (size_t i : RowExtremes(points, index)) q.push_back(points.uv[i] - origin);
  if (q.size() < 3) return fallback;
  Vector2d along = q.back() - q.front();
  if (along.squaredNorm() < 1e-18) along = Vector2d::UnitX();
  const Vector2d across(-along.y(), along.x());
  auto before = [&](const Vector2d& a, const Vector2d& b) {
    const double ka = along.dot(a), kb = along.dot(b);
    return ka < kb || (ka == kb && across.dot(a) < across.dot(b));
  };
  for (size_t i = 1; i < q.size(); ++i)
    for (size_t j = i; j > 0 && before(q[j], q[j - 1]); --j) std::swap(q[j], q[j - 1]);
  auto cross = [](const Vector2d& o, const Vector2d& a, const Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Vector2d> hull(2 * q.size());
  size_t n = 0;
  for (size_t i = 0; i < q.size(); ++i) {  // one side
    while (n >= 2 && cross(hull[n - 2], hull[n - 1], q[i]) <= 0) --n;
    hull[n++] = q[i];
  }
  for (size_t i = q.size() - 1, side = n + 1; i-- > 0;) {  // the other
    while (n >= side && cross(hull[n - 2], hull[n - 1], q[i]) <= 0) --n;
    hull[n++] = q[i];
  }
  --n;  // the first point closes the chain
  double area2 = 0, cx = 0, cy = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vector2d& a = hull[i];
    const Vector2d& b = hull[(i + 1) % n];
    const double c = a.x() * b.y() - b.x() * a.y();
    area2 += c, cx += (a.x() + b.x()) * c, cy += (a.y() + b.y()) * c;
  }
  if (std::abs(area2) < 1e-14) return fallback;
  return origin + Vector2d(cx / (3 * area2), cy / (3 * area2));
}

}  // namespace graspkit::depth
