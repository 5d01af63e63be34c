// SPDX-License-Identifier: MIT
#include "depth/grasp_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "depth/normals.h"

namespace graspkit::depth {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kAboveTable = 0.005;  // points lower than this are table, not object

double Quantile(std::vector<double> values, double q) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * static_cast<double>(values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

// Coordinates in the table plane: two unit vectors orthogonal to `up`.
struct PlaneBasis {
  Vector3d e1, e2;
  explicit PlaneBasis(const Vector3d& up) {
    e1 = up.unitOrthogonal();
    e2 = up.cross(e1);
  }
  Vector2d Of(const Vector3d& p) const { return {e1.dot(p), e2.dot(p)}; }
};

// Weighted 2-D principal axes of `uv`: the major axis (unit) and the centre.
void Axes2d(const std::vector<Vector2d>& uv, const std::vector<double>* w, Vector2d& centre, Vector2d& major) {
  double total = 0;
  centre.setZero();
  for (size_t i = 0; i < uv.size(); ++i) {
    const double wi = w ? (*w)[i] : 1.0;
    total += wi, centre += wi * uv[i];
  }
  centre /= total;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (size_t i = 0; i < uv.size(); ++i) {
    const Vector2d d = uv[i] - centre;
    cov += (w ? (*w)[i] : 1.0) * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(cov);
  major = solver.eigenvectors().col(1);
}

// The circle through weighted 2-D points (Kasa's algebraic fit): centre and radius.
bool FitCircle(const std::vector<Vector2d>& uv, const std::vector<double>& w, Vector2d& centre, double& radius) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Vector3d b = Vector3d::Zero();
  Vector2d mean = Vector2d::Zero();
  double total = 0;
  for (size_t i = 0; i < uv.size(); ++i) total += w[i], mean += w[i] * uv[i];
  mean /= total;  // centred for conditioning
  for (size_t i = 0; i < uv.size(); ++i) {
    const Vector2d d = uv[i] - mean;
    const Vector3d row(d.x(), d.y(), 1.0);
    a += w[i] * row * row.transpose();
    b += w[i] * row * d.squaredNorm();
  }
  const Vector3d x = a.ldlt().solve(b);
  if (!x.allFinite()) return false;
  // In centred coordinates |d|^2 = A dx + B dy + C: centre (A / 2, B / 2), r^2 = C + |centre|^2.
  const Vector2d cc(x[0] / 2, x[1] / 2);
  const double rr = x[2] + cc.squaredNorm();
  if (!(rr > 0)) return false;
  centre = mean + cc;
  radius = std::sqrt(rr);
  return true;
}

// The area centroid of the convex hull of `uv`; `fallback` when the hull has no area.
Vector2d HullCentroid(const std::vector<Vector2d>& uv, const Vector2d& fallback) {
  std::vector<cv::Point2f> points;
  points.reserve(uv.size());
  const Vector2d origin = uv.front();  // floats hold millimetre offsets exactly enough
  for (const Vector2d& q : uv) points.emplace_back(static_cast<float>(q.x() - origin.x()), static_cast<float>(q.y() - origin.y()));
  std::vector<cv::Point2f> hull;
  cv::convexHull(points, hull);
  double area2 = 0, cx = 0, cy = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const cv::Point2f& a = hull[i];
    const cv::Point2f& b = hull[(i + 1) % hull.size()];
    const double cross = static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
    area2 += cross, cx += (a.x + b.x) * cross, cy += (a.y + b.y) * cross;
  }
  if (std::abs(area2) < 1e-12) return fallback;
  return origin + Vector2d(cx / (3 * area2), cy / (3 * area2));
}

double NormaliseHalfTurn(double angle) {  // to [-pi/2, pi/2)
  angle = std::fmod(angle + M_PI / 2, M_PI);
  if (angle < 0) angle += M_PI;
  return angle - M_PI / 2;
}

}  // namespace

namespace {

// The unit normal of the surface at pixel (col, row) from its four neighbours' points
// (central differences), or zero where a neighbour has no reading or the surface bends
// there (the one-sided slopes disagree: an edge, a step down to the table), so that
// every edge loses its last pixel alike.
Vector3d LocalNormal(const cv::Mat& depth, const CameraRays& rays, int col, int row) {
  if (col < 1 || row < 1 || col + 1 >= depth.cols || row + 1 >= depth.rows) return Vector3d::Zero();
  const float z = depth.at<float>(row, col);
  const float zl = depth.at<float>(row, col - 1), zr = depth.at<float>(row, col + 1);
  const float zu = depth.at<float>(row - 1, col), zd = depth.at<float>(row + 1, col);
  if (!(zl > 0 && zr > 0 && zu > 0 && zd > 0)) return Vector3d::Zero();
  const Vector3d p = rays.Deproject(col, row, z);
  const Vector3d left = p - rays.Deproject(col - 1, row, zl), right = rays.Deproject(col + 1, row, zr) - p;
  const Vector3d up = p - rays.Deproject(col, row - 1, zu), down = rays.Deproject(col, row + 1, zd) - p;
  constexpr double kCosBend = 0.94;  // 20 degrees
  if (left.dot(right) < kCosBend * left.norm() * right.norm() || up.dot(down) < kCosBend * up.norm() * down.norm())
    return Vector3d::Zero();
  const Vector3d n = (left + right).cross(up + down);
  const double norm = n.norm();
  return norm > 0 ? Vector3d(n / norm) : Vector3d::Zero();
}

struct Points {
  std::vector<Vector3d> p;
  std::vector<double> h;   // height above the table
  std::vector<Vector2d> uv;  // position in the table plane
  std::vector<cv::Point> pixel;
  void Add(const Vector3d& point, double height, const Vector2d& in_plane, cv::Point px) {
    p.push_back(point), h.push_back(height), uv.push_back(in_plane), pixel.push_back(px);
  }
  size_t size() const { return p.size(); }
};

}  // namespace

GraspEstimate EstimateGrasp(const cv::Mat& depth, const CameraRays& rays, const ObjectRegion& region,
                            const TablePlane& table, GraspRuleKind rule, const RuleSet& rules, const Vector3d& toward) {
  GraspEstimate g;
  g.heights.assign(region.pixels.size(), std::numeric_limits<double>::quiet_NaN());
  const PlaneBasis basis(table.up);
  Points all;
  all.p.reserve(region.pixels.size());
  for (size_t i = 0; i < region.pixels.size(); ++i) {
    const cv::Point& px = region.pixels[i];
    const float z = depth.at<float>(px.y, px.x);
    if (!(z > 0)) continue;
    const Vector3d p = rays.Deproject(px.x, px.y, z);
    const double h = table.Height(p);
    g.heights[i] = h;
    if (h >= kAboveTable) all.Add(p, h, basis.Of(p), px);
  }
  g.points = static_cast<int>(all.size());
  if (g.points < rules.min_points) {
    g.why_not = fmt::format("{} valid depth points above the table (at least {} needed)", g.points, rules.min_points);
    return g;
  }
  const double object_top = Quantile(all.h, 0.99);
  auto band_of = [&](const std::vector<size_t>& from, double top) {
    std::vector<size_t> band;
    for (size_t i : from)
      if (all.h[i] >= top - rules.band_m) band.push_back(i);
    return band;
  };
  std::vector<size_t> every(all.size());
  for (size_t i = 0; i < all.size(); ++i) every[i] = i;
  double band_top = object_top;
  std::vector<size_t> band = band_of(every, band_top);
  // The object's own upper surface height, for the pick order (a mug's handle is its
  // grasp, its rim its top).
  const double cos_facing = std::cos(35.0 * M_PI / 180);
  auto facing_of = [&](const std::vector<size_t>& from, std::vector<size_t>& facing, std::vector<Vector3d>& normals) {
    for (size_t i : from) {
      const Vector3d n = LocalNormal(depth, rays, all.pixel[i].x, all.pixel[i].y);
      if (std::abs(n.dot(table.up)) >= cos_facing) facing.push_back(i), normals.push_back(n);
    }
  };
  auto surface_height = [&](const std::vector<size_t>& from, const std::vector<size_t>& facing, double top) {
    double sum = 0;
    int n = 0;
    if (facing.size() >= std::max<size_t>(10, from.size() / 4)) {
      for (size_t i : facing) sum += all.h[i], ++n;
      return sum / n;
    }
    // A wall's points spread evenly over the band below the rim: the mean of the upper
    // half of the band lies a quarter band below the rim.
    for (size_t i : from)
      if (all.h[i] >= top - rules.band_m / 2) sum += all.h[i], ++n;
    return n > 0 ? sum / n + rules.band_m / 4 : top;
  };
  {
    std::vector<size_t> object_facing;
    std::vector<Vector3d> unused;
    facing_of(band, object_facing, unused);
    g.mean_height_m = surface_height(band, object_facing, object_top);
  }

  // The handle: beyond the rim circle (the top band's circle), on the side it sticks out
  // to; its outer quarter of the object's extent along that direction.
  if (rule == GraspRuleKind::kHandle) {
    std::vector<Vector2d> rim_uv;
    for (size_t i : band) rim_uv.push_back(all.uv[i]);
    Vector2d body;
    double body_r = 0;
    if (!FitCircle(rim_uv, std::vector<double>(rim_uv.size(), 1.0), body, body_r)) {
      g.why_not = "the mug's rim does not fit a circle";
      return g;
    }
    Vector2d out_sum = Vector2d::Zero();
    int outside = 0;
    for (size_t i = 0; i < all.size(); ++i)
      if ((all.uv[i] - body).norm() > body_r + 0.003) out_sum += all.uv[i] - body, ++outside;
    if (outside < 3 || out_sum.norm() == 0) {
      g.why_not = "no handle outside the mug's rim";
      return g;
    }
    const Vector2d dir = out_sum.normalized();
    std::vector<double> s(all.size());
    for (size_t i = 0; i < all.size(); ++i) s[i] = dir.dot(all.uv[i] - body);
    // The extreme pixel centres lie on average half a pixel inside the object's edges.
    const double half_pixel = 0.5 * all.p[0].z() / rays.camera().fx;
    const double hi = *std::max_element(s.begin(), s.end()) + half_pixel;
    const double lo = *std::min_element(s.begin(), s.end()) - half_pixel;
    const double start = hi - (hi - lo) / 4;
    std::vector<size_t> quarter;
    for (size_t i = 0; i < all.size(); ++i)
      if (s[i] >= start) quarter.push_back(i);
    if (quarter.size() < 3) {
      g.why_not = "too few depth points in the handle's outer quarter";
      return g;
    }
    std::vector<double> quarter_h;
    for (size_t i : quarter) quarter_h.push_back(all.h[i]);
    band_top = Quantile(quarter_h, 0.99);
    band = band_of(quarter, band_top);
  }
  if (band.size() < 3) {
    g.why_not = "too few depth points on the upper surface";
    return g;
  }
  // The faces that look up (a top, a lying cylinder's crest), without the walls that dip
  // into the band; a rim seen from above has none and stays a ring of wall points.
  std::vector<size_t> facing;
  std::vector<Vector3d> local;
  facing_of(band, facing, local);
  const bool ring = rule == GraspRuleKind::kRim || facing.size() < std::max<size_t>(10, band.size() / 4);
  const std::vector<size_t>& surface_index = ring ? band : facing;
  std::vector<Vector3d> surface;
  std::vector<double> surface_h, weights;
  std::vector<Vector2d> surface_uv;
  for (size_t k = 0; k < surface_index.size(); ++k) {
    const size_t i = surface_index[k];
    surface.push_back(all.p[i]), surface_h.push_back(all.h[i]), surface_uv.push_back(all.uv[i]);
    // Each point's share of the real surface: its pixel's footprint, z^2 / |n . ray|.
    const Vector3d ray = all.p[i] / all.p[i].z();
    const Vector3d n = ring ? table.up : local[k];
    weights.push_back(all.p[i].z() * all.p[i].z() / std::max(0.1 * ray.norm(), std::abs(n.dot(ray))));
  }
  g.surface_points = static_cast<int>(surface.size());
  const PcaResult pca = PcaNormal(surface, Vector3d::Zero(), &weights);
  g.normal = pca.valid ? pca.normal : table.up;
  g.curvature = pca.curvature;
  double total = 0, mean_h = 0, mean_z = 0;
  for (size_t i = 0; i < surface.size(); ++i)
    total += weights[i], mean_h += weights[i] * surface_h[i], mean_z += weights[i] * surface[i].z();
  mean_h /= total, mean_z /= total;
  double spread = 0;
  for (size_t i = 0; i < surface.size(); ++i) spread += weights[i] * (surface_h[i] - mean_h) * (surface_h[i] - mean_h);
  g.mean_depth_m = mean_z, g.height_spread_m = std::sqrt(spread / total);
  g.top_height_m = object_top;
  g.low_height_m = Quantile(all.h, 0.05);

  Vector2d centre, surface_major, rim_centre = Vector2d::Zero();
  Axes2d(surface_uv, &weights, centre, surface_major);
  double height = mean_h;
  if (ring) {
    // A rim: its circle's centre (a partial arc from an oblique view still has the right
    // centre), at the height of its highest points.
    double radius = 0;
    if (!FitCircle(surface_uv, weights, centre, radius)) {
      g.why_not = "the rim's points do not fit a circle";
      return g;
    }
    height = surface_height(band, {}, band_top);
    if (rule == GraspRuleKind::kRim) {
      // The rim's edge: the outermost of its points (the wall below the rim curves in).
      std::vector<double> radial;
      for (const Vector2d& q : surface_uv) radial.push_back((q - centre).norm());
      radius = Quantile(radial, 0.95);
      // The rim point nearest `toward`, measured in the table plane.
      rim_centre = centre;
      Vector2d dir = basis.Of(toward) - centre;
      if (dir.norm() < 1e-9) dir = Vector2d(1, 0);
      centre += radius * dir.normalized();
    }
  } else {
    // The centre of the surface's outline (its convex hull in the table plane): neither
    // the denser sampling of the near side of an oblique view nor an object resting on
    // the middle of a box's top moves it.
    centre = HullCentroid(surface_uv, centre);
    // Its height profile across the minor axis, fitted by a parabola, peaks at the top (a
    // lying cylinder's crest) or is flat (a face, where the fit is the mean and averages
    // the noise).
    const Vector2d minor(-surface_major.y(), surface_major.x());
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Vector3d b = Vector3d::Zero();
    double s_lo = INFINITY, s_hi = -INFINITY;
    for (size_t i = 0; i < surface.size(); ++i) {
      const double s = minor.dot(surface_uv[i] - centre);
      s_lo = std::min(s_lo, s), s_hi = std::max(s_hi, s);
      const Vector3d row(1.0, s, s * s);
      a += weights[i] * row * row.transpose();
      b += weights[i] * row * surface_h[i];
    }
    const Vector3d q = a.ldlt().solve(b);
    if (q.allFinite() && q[2] < 0) {
      const double vertex = -q[1] / (2 * q[2]);
      if (vertex >= s_lo && vertex <= s_hi) height = q[0] + q[1] * vertex + q[2] * vertex * vertex;
    }
  }
  // The point above `centre` in the table plane, at `height`.
  g.point = centre.x() * basis.e1 + centre.y() * basis.e2 + (height - table.offset) * table.up;
  g.approach = rule == GraspRuleKind::kCentroid ? Vector3d(-g.normal) : Vector3d(-table.up);

  // The closing direction: across a rotated box; radially across a rim's wall; else
  // across the upper surface's main axis (a top face's long side, a crest, a handle).
  // The opening: the object's extent along it (for a rim, of the points within 1 cm).
  Vector3d closing;
  if (region.closing_angle_rad) {
    const Vector2d pixel = rays.Project(g.point);
    const Vector2d step = pixel + 10.0 * Vector2d(std::cos(*region.closing_angle_rad), std::sin(*region.closing_angle_rad));
    const Vector2d r = rays.RayAt(step);
    const Vector3d ray(r.x(), r.y(), 1.0);
    const double t = table.up.dot(g.point) / table.up.dot(ray);
    closing = t * ray - g.point;
    closing -= closing.dot(table.up) * table.up;
  } else if (rule == GraspRuleKind::kRim) {
    const Vector2d radial = basis.Of(g.point) - rim_centre;
    closing = radial.x() * basis.e1 + radial.y() * basis.e2;
  } else {
    closing = table.up.cross(surface_major.x() * basis.e1 + surface_major.y() * basis.e2);
  }
  if (closing.norm() < 1e-12) closing = basis.e1;
  g.closing = closing.normalized();
  std::vector<double> along;
  along.reserve(all.size());
  const Vector2d grasp_uv = basis.Of(g.point);
  for (size_t i = 0; i < all.size(); ++i)
    if (rule != GraspRuleKind::kRim || (all.uv[i] - grasp_uv).norm() < 0.01) along.push_back(g.closing.dot(all.p[i]));
  if (along.empty()) along.push_back(g.closing.dot(g.point));
  // The outermost pixel centres lie half a pixel inside the silhouette on each side.
  const auto [narrow, wide] = std::minmax_element(along.begin(), along.end());
  g.width_m = *wide - *narrow + all.p[0].z() / rays.camera().fx;
  g.pixel = rays.Project(g.point);
  const Vector2d ahead = rays.Project(g.point + 0.01 * g.closing);
  g.yaw_rad = NormaliseHalfTurn(std::atan2(ahead.y() - g.pixel.y(), ahead.x() - g.pixel.x()));
  g.found = true;
  return g;
}

}  // namespace graspkit::depth
