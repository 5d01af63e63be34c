// SPDX-License-Identifier: MIT
#include "annotate/grasp_rules.h"

#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "core/angle_conventions.h"
#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::annotate {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A long axis is "clear" when the short side is below 95% of the long one.
constexpr double kAmbiguousSideRatio = 0.95;

AreaMoments PointMoments(const std::vector<Point>& points) {
  AreaMoments m;
  m.area = static_cast<double>(points.size());
  if (points.empty()) return m;
  for (const Point& p : points) {
    m.cx += p.x;
    m.cy += p.y;
  }
  m.cx /= m.area;
  m.cy /= m.area;
  for (const Point& p : points) {
    m.mu20 += (p.x - m.cx) * (p.x - m.cx);
    m.mu02 += (p.y - m.cy) * (p.y - m.cy);
    m.mu11 += (p.x - m.cx) * (p.y - m.cy);
  }
  m.mu20 /= m.area;
  m.mu02 /= m.area;
  m.mu11 /= m.area;
  return m;
}

// The outline points whose projections bound the region along any direction.
std::vector<Point> OutlinePoints(const Geometry& geometry) {
  switch (KindOf(geometry)) {
    case GeometryKind::kBox: {
      const auto c = Corners(std::get<Box>(geometry));
      return {c.begin(), c.end()};
    }
    case GeometryKind::kRotatedBox: {
      const auto c = Corners(std::get<RotatedBox>(geometry));
      return {c.begin(), c.end()};
    }
    case GeometryKind::kPolygon: return AllPoints(std::get<Polygon>(geometry));
    case GeometryKind::kMask: return AllPoints(rle::ToPolygon(std::get<Mask>(geometry)));
    case GeometryKind::kPolyline: return std::get<Polyline>(geometry).points;
    case GeometryKind::kPointSet: return std::get<PointSet>(geometry).points;
    case GeometryKind::kCircle:
    case GeometryKind::kGrasp: return {};
  }
  return {};
}

AreaMoments RegionMoments(const Geometry& geometry) {
  switch (KindOf(geometry)) {
    case GeometryKind::kBox: return PolygonMoments(PolygonOf(std::get<Box>(geometry)));
    case GeometryKind::kRotatedBox: return PolygonMoments(PolygonOf(std::get<RotatedBox>(geometry)));
    case GeometryKind::kPolygon: return PolygonMoments(std::get<Polygon>(geometry));
    case GeometryKind::kMask: return MaskMoments(std::get<Mask>(geometry));
    case GeometryKind::kPolyline: return PointMoments(std::get<Polyline>(geometry).points);
    case GeometryKind::kPointSet: return PointMoments(std::get<PointSet>(geometry).points);
    case GeometryKind::kCircle:
    case GeometryKind::kGrasp: return {};
  }
  return {};
}

// The rotated box a narrow-side grasp is read from; nullopt when the geometry has none.
std::optional<RotatedBox> BoxToGrasp(const Geometry& geometry) {
  switch (KindOf(geometry)) {
    case GeometryKind::kBox: {
      const Box& b = std::get<Box>(geometry);
      return Canonical(RotatedBox{(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2, b.Width(), b.Height(), 0});
    }
    case GeometryKind::kRotatedBox: return Canonical(std::get<RotatedBox>(geometry));
    case GeometryKind::kPolygon: return MinAreaRect(std::get<Polygon>(geometry));
    case GeometryKind::kMask: return MinAreaRect(std::get<Mask>(geometry));
    case GeometryKind::kPolyline: return MinAreaRect(std::get<Polyline>(geometry).points);
    case GeometryKind::kPointSet: return MinAreaRect(std::get<PointSet>(geometry).points);
    case GeometryKind::kCircle:
    case GeometryKind::kGrasp: return std::nullopt;
  }
  return std::nullopt;
}

// Centre, closing direction and needed opening before the gripper limits apply.
struct Closing {
  Point centre;
  double angle_rad = 0;
  double opening = 0;
  bool ambiguous = false;
};

std::optional<Closing> NarrowSide(const Geometry& geometry) {
  if (KindOf(geometry) == GeometryKind::kCircle) {
    const Circle& c = std::get<Circle>(geometry);
    return Closing{c.centre, 0, 2 * c.radius, true};
  }
  const std::optional<RotatedBox> box = BoxToGrasp(geometry);
  if (!box || !(box->w > 0)) return std::nullopt;
  return Closing{{box->cx, box->cy}, box->angle_rad + kPi / 2, box->h, box->h >= kAmbiguousSideRatio * box->w};
}

std::optional<Closing> PrincipalAxes(const Geometry& geometry) {
  if (KindOf(geometry) == GeometryKind::kCircle) return NarrowSide(geometry);
  const AreaMoments m = RegionMoments(geometry);
  if (!(m.area > 0)) return std::nullopt;
  const double major = 0.5 * std::atan2(2 * m.mu11, m.mu20 - m.mu02);
  const double minor = major + kPi / 2;
  const double spread = std::sqrt((m.mu20 - m.mu02) * (m.mu20 - m.mu02) + 4 * m.mu11 * m.mu11);
  const double l_max = (m.mu20 + m.mu02 + spread) / 2, l_min = (m.mu20 + m.mu02 - spread) / 2;
  const Point along(std::cos(minor), std::sin(minor));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Point& p : OutlinePoints(geometry)) {
    const double t = (p.x - m.cx) * along.x + (p.y - m.cy) * along.y;
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  if (!(hi > lo)) return std::nullopt;
  const double mid = (lo + hi) / 2;
  const bool ambiguous = l_max <= 0 || l_min >= kAmbiguousSideRatio * kAmbiguousSideRatio * l_max;
  return Closing{{m.cx + mid * along.x, m.cy + mid * along.y}, minor, hi - lo, ambiguous};
}

}  // namespace

const char* GraspRuleName(GraspRule rule) {
  switch (rule) {
    case GraspRule::kNarrowSide: return "narrow-side";
    case GraspRule::kPrincipalAxes: return "principal-axes";
  }
  return "unknown";
}

Result<GraspRule> ParseGraspRule(const std::string& name) {
  for (GraspRule rule : {GraspRule::kNarrowSide, GraspRule::kPrincipalAxes})
    if (name == GraspRuleName(rule)) return rule;
  return Fail("unknown grasp rule '" + name + "' (known: narrow-side, principal-axes)");
}

Status GraspRuleOptions::Validate() const {
  if (!(max_opening_px >= 0) || !std::isfinite(max_opening_px))
    return Fail(fmt::format("grasp options: max_opening_px = {} must be >= 0 (0 = no limit)", max_opening_px));
  if (!(clearance_px >= 0) || !std::isfinite(clearance_px))
    return Fail(fmt::format("grasp options: clearance_px = {} must be >= 0", clearance_px));
  if (!(jaw_px > 0) || !std::isfinite(jaw_px))
    return Fail(fmt::format("grasp options: jaw_px = {} must be > 0", jaw_px));
  return {};
}

GraspOutcome DeriveGrasp(const Geometry& geometry, const GraspRuleOptions& options) {
  GraspOutcome outcome;
  const std::optional<Closing> closing =
      options.rule == GraspRule::kNarrowSide ? NarrowSide(geometry) : PrincipalAxes(geometry);
  if (!closing) {
    outcome.skip = GraspSkip::kUnsupported;
    return outcome;
  }
  outcome.needed_opening_px = closing->opening;
  outcome.ambiguous_axis = closing->ambiguous;
  const double opening = closing->opening + options.clearance_px;
  if (options.max_opening_px > 0 && opening > options.max_opening_px) {
    outcome.skip = GraspSkip::kTooWide;
    return outcome;
  }
  outcome.grasp = CanonicalGrasp(Grasp{closing->centre.x, closing->centre.y, opening, options.jaw_px, closing->angle_rad});
  return outcome;
}

void DeriveGrasps(Dataset& dataset, const GraspRuleOptions& options, Report& report) {
  int64_t derived = 0, kept = 0, too_wide = 0, unsupported = 0, ambiguous = 0;
  for (Sample& sample : dataset.samples) {
    for (Object& object : sample.objects) {
      if (!object.grasps.empty() && !options.replace_existing) {
        ++kept;
        continue;
      }
      const GraspOutcome outcome = DeriveGrasp(object.geometry, options);
      object.grasps.clear();
      if (outcome.grasp) {
        object.grasps.push_back(*outcome.grasp);
        ++derived;
        if (outcome.ambiguous_axis) ++ambiguous;
      } else if (outcome.skip == GraspSkip::kTooWide) {
        ++too_wide;
      } else {
        ++unsupported;
      }
    }
  }
  report.figures()["rule"] = GraspRuleName(options.rule);
  report.figures()["grasps_derived"] = derived;
  report.figures()["objects_too_wide"] = too_wide;
  if (derived) report.Count(fmt::format("grasps derived ({})", GraspRuleName(options.rule)), derived);
  if (kept) report.Count("objects kept their existing grasps", kept);
  if (too_wide)
    report.Count(fmt::format("objects wider than the gripper's maximum opening ({} px): no grasp", options.max_opening_px),
                 too_wide);
  if (unsupported) report.Count("objects without extent to grasp (empty shapes, grasps): no grasp", unsupported);
  if (ambiguous) report.Count("grasps on objects with no clear long axis (angle arbitrary)", ambiguous);
}

}  // namespace graspkit::annotate
