// SPDX-License-Identifier: MIT
// The geometry half of warp.h: every geometry kind of an Object through one matrix.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "augment/mask_warp.h"
#include "augment/warp.h"
#include "core/angle_conventions.h"
#include "core/geometry_ops.h"

namespace graspkit::augment {

namespace {

struct Mapped {
  Geometry geometry;
  double visibility = 0;
};

std::vector<Point> ToVector(const std::array<Point, 4>& corners) { return {corners.begin(), corners.end()}; }

double TotalArea(const std::vector<std::vector<Point>>& rings) {
  double total = 0;
  for (const auto& ring : rings) total += std::abs(SignedArea(ring));
  return total;
}

std::vector<Point> Flatten(const std::vector<std::vector<Point>>& rings) {
  std::vector<Point> all;
  for (const auto& ring : rings) all.insert(all.end(), ring.begin(), ring.end());
  return all;
}

// A mirrored ring reads the other way round; reversing it keeping vertex 1 -> 0 as the
// first edge restores its orientation and its start (DOTA's head-first order).
std::vector<Point> RestoreOrder(const std::vector<Point>& ring) {
  const size_t n = ring.size();
  std::vector<Point> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = ring[(n + 1 - i) % n];
  return out;
}

bool IsRectangle(const std::array<Point, 4>& q) {
  const Point a = q[1] - q[0], b = q[2] - q[1], c = q[3] - q[2], d = q[0] - q[3];
  const double scale = std::max({cv::norm(a), cv::norm(b), 1e-12});
  auto near = [&](double v) { return std::abs(v) <= 1e-9 * scale * scale; };
  return near(a.dot(b)) && near(b.dot(c)) && near(c.dot(d)) && std::abs(cv::norm(a) - cv::norm(c)) <= 1e-9 * scale &&
         std::abs(cv::norm(b) - cv::norm(d)) <= 1e-9 * scale;
}

Mapped MapPolygon(const Polygon& polygon, const Warp& warp) {
  Polygon out;
  double mapped_area = 0;
  size_t vertices = 0, inside = 0;
  for (const auto& ring : polygon.rings) {
    if (ring.empty()) continue;
    std::vector<Point> moved = Apply(warp.dst_from_src, ring);
    if (Mirrors(warp.dst_from_src, ring.front())) moved = RestoreOrder(moved);
    mapped_area += std::abs(SignedArea(moved));
    vertices += moved.size();
    for (const Point& p : moved) inside += Contains(warp.region, p) ? 1 : 0;
    for (auto& part : ClipRing(moved, warp.region)) out.rings.push_back(std::move(part));
  }
  // A degenerate (zero-area) polygon is judged by its vertices.
  const double visibility = mapped_area > 0 ? TotalArea(out.rings) / mapped_area
                                            : (vertices ? static_cast<double>(inside) / vertices : 0);
  return {std::move(out), std::min(1.0, visibility)};
}

Mapped MapBox(const Box& box, const Warp& warp, BoxRule rule) {
  const Homography& h = warp.dst_from_src;
  Box derived;
  if (rule == BoxRule::kCorners) {
    derived = BoundingBox(Apply(h, ToVector(Corners(box))));
  } else if (IsAffine(h)) {
    // The inscribed ellipse's image is an ellipse; its half extents are exact.
    const Point c = Apply(h, Point{(box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2});
    const double a = box.Width() / 2, b = box.Height() / 2;
    const double hw = std::hypot(h(0, 0) * a, h(0, 1) * b), hh = std::hypot(h(1, 0) * a, h(1, 1) * b);
    derived = {c.x - hw, c.y - hh, c.x + hw, c.y + hh};
  } else {
    std::vector<Point> ellipse;
    for (int i = 0; i < 360; ++i) {
      const double t = i * std::numbers::pi / 180;
      ellipse.push_back({(box.x0 + box.x1) / 2 + box.Width() / 2 * std::cos(t),
                         (box.y0 + box.y1) / 2 + box.Height() / 2 * std::sin(t)});
    }
    derived = BoundingBox(Apply(h, ellipse));
  }
  const std::vector<Point> quad = rule == BoxRule::kCorners ? Apply(h, ToVector(Corners(box))) : ToVector(Corners(derived));
  if (ContainsAll(warp.region, quad)) return {derived, 1.0};
  const auto parts = ClipRing(SignedArea(quad) < 0 ? std::vector<Point>(quad.rbegin(), quad.rend()) : quad, warp.region);
  if (parts.empty()) return {Box{}, 0.0};
  const Box kept = BoundingBox(Flatten(parts));
  return {kept, derived.Area() > 0 ? std::min(1.0, kept.Area() / derived.Area()) : 0.0};
}

Mapped MapRotatedBox(const RotatedBox& box, const Warp& warp, Report& report) {
  std::array<Point, 4> q;
  const auto corners = Corners(box);
  for (int i = 0; i < 4; ++i) q[i] = Apply(warp.dst_from_src, corners[i]);
  if (!IsRectangle(q)) {
    report.Count("rotated boxes became quadrilaterals (shear, perspective or uneven scale)");
    return MapPolygon(PolygonOf(box), warp);
  }
  if (ContainsAll(warp.region, ToVector(q))) return {Canonical(FromCornersKeepingStart(q)), 1.0};
  // The visible part of a cut rectangle is no rectangle: keep it exactly.
  report.Count("rotated boxes cut by the border became polygons");
  return MapPolygon(PolygonOf(box), warp);
}

Mapped MapCircle(const Circle& circle, const Warp& warp, const ObjectWarpOptions& options, Report& report) {
  const Homography& h = warp.dst_from_src;
  if (IsSimilarity(h)) {
    const Circle moved{Apply(h, circle.centre), circle.radius * std::sqrt(std::abs(cv::determinant(Jacobian(h, circle.centre))))};
    bool inside = Contains(warp.region, moved.centre);
    for (size_t e = 0; inside && e < warp.region.size(); ++e) {
      const Point a = warp.region[e], b = warp.region[(e + 1) % warp.region.size()];
      const double dist = ((b.x - a.x) * (moved.centre.y - a.y) - (b.y - a.y) * (moved.centre.x - a.x)) / cv::norm(b - a);
      inside = dist >= moved.radius;
    }
    if (inside) return {moved, 1.0};
  }
  report.Count("circles became polygons (cut or not mapped to a circle)");
  return MapPolygon(PolygonOf(circle, options.circle_vertices), warp);
}

Mapped MapPolyline(const Polyline& line, const Warp& warp, Report& report) {
  const std::vector<Point> moved = Apply(warp.dst_from_src, line.points);
  const auto parts = ClipPolyline(moved, warp.region);
  if (parts.empty()) return {Polyline{}, 0.0};
  double kept = 0;
  size_t longest = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    kept += Length(parts[i]);
    if (Length(parts[i]) > Length(parts[longest])) longest = i;
  }
  if (parts.size() > 1) report.Count("polylines cut into pieces (longest kept)");
  const double total = Length(moved);
  return {Polyline{parts[longest]}, total > 0 ? std::min(1.0, kept / total) : 1.0};
}

Mapped MapPointSet(const PointSet& set, const Warp& warp) {
  PointSet out;
  for (size_t i = 0; i < set.points.size(); ++i) {
    const Point p = Apply(warp.dst_from_src, set.points[i]);
    if (!Contains(warp.region, p)) continue;
    out.points.push_back(p);
    if (i < set.visibility.size()) out.visibility.push_back(set.visibility[i]);
  }
  SnapInside(out.points, warp.region);
  const double visibility = set.points.empty() ? 0.0 : static_cast<double>(out.points.size()) / set.points.size();
  return {std::move(out), visibility};
}

Mapped MapGeometry(const Geometry& geometry, const Warp& warp, const ObjectWarpOptions& options, Report& report) {
  switch (KindOf(geometry)) {
    case GeometryKind::kBox: return MapBox(std::get<Box>(geometry), warp, options.box_rule);
    case GeometryKind::kRotatedBox: return MapRotatedBox(std::get<RotatedBox>(geometry), warp, report);
    case GeometryKind::kPolygon: return MapPolygon(std::get<Polygon>(geometry), warp);
    case GeometryKind::kMask: {
      WarpedMask m = WarpMask(std::get<Mask>(geometry), warp.dst_from_src, warp.size, warp.region);
      return {std::move(m.mask), m.mapped_px > 0 ? std::min(1.0, m.kept_px / m.mapped_px) : 0.0};
    }
    case GeometryKind::kPolyline: return MapPolyline(std::get<Polyline>(geometry), warp, report);
    case GeometryKind::kPointSet: return MapPointSet(std::get<PointSet>(geometry), warp);
    case GeometryKind::kCircle: return MapCircle(std::get<Circle>(geometry), warp, options, report);
    case GeometryKind::kGrasp: {
      const Grasp g = WarpGrasp(std::get<Grasp>(geometry), warp.dst_from_src);
      return {g, Contains(warp.region, {g.cx, g.cy}) ? 1.0 : 0.0};
    }
  }
  return {geometry, 0.0};
}

}  // namespace

Grasp WarpGrasp(const Grasp& grasp, const Homography& h) {
  const Point centre = Apply(h, Point{grasp.cx, grasp.cy});
  const cv::Matx22d j = Jacobian(h, {grasp.cx, grasp.cy});
  const cv::Vec2d closing = j * cv::Vec2d(std::cos(grasp.angle_rad), std::sin(grasp.angle_rad));
  const double stretch = cv::norm(closing);
  // The jaw keeps the finger rectangle's area share: exact for rotations, flips, scales.
  const double jaw = stretch > 0 ? grasp.jaw * std::abs(cv::determinant(j)) / stretch : 0;
  return CanonicalGrasp({centre.x, centre.y, grasp.opening * stretch, jaw, std::atan2(closing[1], closing[0])});
}

WarpedObject WarpObject(const Object& object, const Warp& warp, const ObjectWarpOptions& options, Report& report) {
  WarpedObject out{object, 0.0};
  Mapped mapped = MapGeometry(object.geometry, warp, options, report);
  out.object.geometry = std::move(mapped.geometry);
  out.visibility = mapped.visibility;
  if (object.bbox) out.object.bbox = BoundingBox(out.object.geometry);
  if (object.area) out.object.area = Area(out.object.geometry);

  if (object.keypoints) {
    PointSet& kp = *out.object.keypoints;
    if (kp.visibility.empty()) kp.visibility.assign(kp.points.size(), 2);
    for (size_t i = 0; i < kp.points.size(); ++i) {
      if (kp.visibility[i] == 0) continue;  // unlabelled: coordinates carry no meaning
      kp.points[i] = Apply(warp.dst_from_src, kp.points[i]);
      if (!Contains(warp.region, kp.points[i])) {
        kp.points[i] = {0, 0};
        kp.visibility[i] = 0;
        report.Count("keypoints became unlabelled (left the image)");
      }
    }
  }
  out.object.grasps.clear();
  for (const Grasp& g : object.grasps) {
    const Grasp moved = WarpGrasp(g, warp.dst_from_src);
    if (Contains(warp.region, {moved.cx, moved.cy})) {
      out.object.grasps.push_back(moved);
    } else {
      report.Count("grasps dropped (centre left the image)");
    }
  }
  return out;
}

}  // namespace graspkit::augment
