// SPDX-License-Identifier: MIT
#include "annotate/lint_geometry.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include "core/angle_conventions.h"
#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::annotate {
namespace {

constexpr double kPi = 3.14159265358979323846;
// px: coordinates this close past the border count as inside (labelling tools round to
// 4 decimals, and rotated corners pick up the rounding of cx, cy, w, h and angle).
constexpr double kEps = 1e-3;


// Named numbers of a geometry, to say which one is not finite.
std::vector<std::pair<std::string, double>> Numbers(const Geometry& g) {
  std::vector<std::pair<std::string, double>> out;
  auto points = [&](const std::vector<Point>& ps, const std::string& prefix) {
    for (size_t i = 0; i < ps.size(); ++i) {
      out.push_back({fmt::format("{}[{}].x", prefix, i), ps[i].x});
      out.push_back({fmt::format("{}[{}].y", prefix, i), ps[i].y});
    }
  };
  switch (KindOf(g)) {
    case GeometryKind::kBox: {
      const Box& b = std::get<Box>(g);
      out = {{"x0", b.x0}, {"y0", b.y0}, {"x1", b.x1}, {"y1", b.y1}};
      break;
    }
    case GeometryKind::kRotatedBox: {
      const RotatedBox& r = std::get<RotatedBox>(g);
      out = {{"cx", r.cx}, {"cy", r.cy}, {"w", r.w}, {"h", r.h}, {"angle", r.angle_rad}};
      break;
    }
    case GeometryKind::kPolygon: {
      const auto& rings = std::get<Polygon>(g).rings;
      for (size_t r = 0; r < rings.size(); ++r) points(rings[r], fmt::format("ring[{}]", r + 1));
      break;
    }
    case GeometryKind::kPolyline: points(std::get<Polyline>(g).points, "point"); break;
    case GeometryKind::kPointSet: points(std::get<PointSet>(g).points, "point"); break;
    case GeometryKind::kCircle: {
      const Circle& c = std::get<Circle>(g);
      out = {{"cx", c.centre.x}, {"cy", c.centre.y}, {"radius", c.radius}};
      break;
    }
    case GeometryKind::kGrasp: {
      const Grasp& r = std::get<Grasp>(g);
      out = {{"cx", r.cx}, {"cy", r.cy}, {"opening", r.opening}, {"jaw", r.jaw}, {"angle", r.angle_rad}};
      break;
    }
    case GeometryKind::kMask: break;
  }
  return out;
}

// Numbers(g) all finite, without building their names.
bool AllFinite(const Geometry& g) {
  auto finite = [](std::initializer_list<double> values) {
    for (double v : values)
      if (!std::isfinite(v)) return false;
    return true;
  };
  if (const Box* b = std::get_if<Box>(&g)) return finite({b->x0, b->y0, b->x1, b->y1});
  if (const RotatedBox* r = std::get_if<RotatedBox>(&g)) return finite({r->cx, r->cy, r->w, r->h, r->angle_rad});
  for (const auto& [name, value] : Numbers(g))
    if (!std::isfinite(value)) return false;
  return true;
}

std::string KindPhrase(GeometryKind kind) {
  switch (kind) {
    case GeometryKind::kBox: return "box";
    case GeometryKind::kRotatedBox: return "rotated box";
    case GeometryKind::kPolygon: return "polygon";
    case GeometryKind::kMask: return "mask";
    case GeometryKind::kPolyline: return "polyline";
    case GeometryKind::kPointSet: return "point set";
    case GeometryKind::kCircle: return "circle";
    case GeometryKind::kGrasp: return "grasp";
  }
  return "shape";
}

// "12.5 px past the right edge (x = 652.5, width 640)" for every side crossed; "" inside.
std::string Overshoot(const Box& e, const ShapeContext& c) {
  if (c.width <= 0 || c.height <= 0) return {};
  std::vector<std::string> sides;
  if (e.x0 < -kEps) sides.push_back(fmt::format("{:g} px past the left edge (x = {:g})", -e.x0, e.x0));
  if (e.y0 < -kEps) sides.push_back(fmt::format("{:g} px past the top edge (y = {:g})", -e.y0, e.y0));
  if (e.x1 > c.width + kEps)
    sides.push_back(fmt::format("{:g} px past the right edge (x = {:g}, width {})", e.x1 - c.width, e.x1, c.width));
  if (e.y1 > c.height + kEps)
    sides.push_back(fmt::format("{:g} px past the bottom edge (y = {:g}, height {})", e.y1 - c.height, e.y1, c.height));
  std::string out;
  for (const std::string& s : sides) out += (out.empty() ? "" : ", ") + s;
  return out;
}

bool IsCanonical(const RotatedBox& r) { return r.w >= r.h && r.angle_rad >= -kPi / 2 && r.angle_rad < kPi / 2; }

double Cross(Point o, Point a, Point b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

bool OnSegment(Point p, Point a, Point b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool SegmentsMeet(Point a, Point b, Point c, Point d) {
  const double d1 = Cross(c, d, a), d2 = Cross(c, d, b), d3 = Cross(a, b, c), d4 = Cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && OnSegment(a, c, d)) || (d2 == 0 && OnSegment(b, c, d)) || (d3 == 0 && OnSegment(c, a, b)) ||
         (d4 == 0 && OnSegment(d, a, b));
}

// Indices of vertices equal to their predecessor (the first compared with the last).
std::vector<size_t> RepeatedVertices(const std::vector<Point>& ring, bool closed) {
  std::vector<size_t> out;
  for (size_t i = 1; i < ring.size(); ++i)
    if (ring[i] == ring[i - 1]) out.push_back(i);
  if (closed && ring.size() > 1 && ring.front() == ring.back() && (out.empty() || out.back() != ring.size() - 1))
    out.push_back(ring.size() - 1);
  return out;
}

std::vector<Point> WithoutRepeats(const std::vector<Point>& ring, bool closed) {
  std::vector<Point> out;
  for (const Point& p : ring)
    if (out.empty() || !(p == out.back())) out.push_back(p);
  if (closed && out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// Sutherland-Hodgman clip of a ring to [0, W] x [0, H] (the clip window is convex).
std::vector<Point> ClipRing(const std::vector<Point>& ring, double w, double h) {
  std::vector<Point> out = ring;
  auto clip = [&](auto inside, auto cut) {
    std::vector<Point> in = std::move(out);
    out.clear();
    for (size_t i = 0; i < in.size(); ++i) {
      const Point& p = in[i];
      const Point& q = in[(i + 1) % in.size()];
      if (inside(p)) {
        out.push_back(p);
        if (!inside(q)) out.push_back(cut(p, q));
      } else if (inside(q)) {
        out.push_back(cut(p, q));
      }
    }
  };
  auto at_x = [](double x) {
    return [x](Point p, Point q) { return Point(x, p.y + (q.y - p.y) * (x - p.x) / (q.x - p.x)); };
  };
  auto at_y = [](double y) {
    return [y](Point p, Point q) { return Point(p.x + (q.x - p.x) * (y - p.y) / (q.y - p.y), y); };
  };
  clip([](Point p) { return p.x >= 0; }, at_x(0));
  clip([w](Point p) { return p.x <= w; }, at_x(w));
  clip([](Point p) { return p.y >= 0; }, at_y(0));
  clip([h](Point p) { return p.y <= h; }, at_y(h));
  return WithoutRepeats(out, /*closed=*/true);
}

Point Clamp(Point p, const ShapeContext& c) {
  return {std::clamp(p.x, 0.0, static_cast<double>(c.width)), std::clamp(p.y, 0.0, static_cast<double>(c.height))};
}

// Set pixels of a mask that lie outside a width x height image.
int64_t MaskPixelsOutside(const Mask& m, const ShapeContext& c) {
  if (m.width <= c.width && m.height <= c.height) return 0;
  const cv::Mat pixels = rle::Decode(m);
  const int64_t all = cv::countNonZero(pixels);
  const cv::Rect in = cv::Rect(0, 0, m.width, m.height) & cv::Rect(0, 0, c.width, c.height);
  return all - (in.empty() ? 0 : cv::countNonZero(pixels(in)));
}

class Checker {
 public:
  Checker(const ShapeContext& context, const Place& place, std::vector<Finding>& out)
      : c_(context), place_(place), out_(out) {}

  void Add(Severity severity, const std::string& code, const std::string& message, bool fixable,
           const std::string& sub_place = {}) {
    out_.push_back(Finding{severity, code, std::string(place_.file), std::string(place_.where) + sub_place, message, fixable});
  }

  // False when the geometry is not finite (nothing else is worth checking then).
  bool CheckFinite(const Geometry& g, const std::string& sub_place) {
    if (AllFinite(g)) return true;  // the common case, without naming every number
    for (const auto& [name, value] : Numbers(g)) {
      if (std::isfinite(value)) continue;
      Add(Severity::kError, "not-finite", fmt::format("{} has a non-finite number: {} = {}", KindPhrase(KindOf(g)), name, value),
          true, sub_place);
      return false;
    }
    return true;
  }

  void CheckOutside(const Geometry& g, bool fixable, const std::string& sub_place) {
    const std::string overshoot = Overshoot(BoundingBox(g), c_);
    if (!overshoot.empty())
      Add(Severity::kError, "outside-image", KindPhrase(KindOf(g)) + " extends beyond the image: " + overshoot, fixable,
          sub_place);
  }

  void CheckRing(const std::vector<Point>& ring, size_t index, size_t rings) {
    const std::string name = rings > 1 ? fmt::format("polygon ring {}", index + 1) : std::string("polygon");
    const std::vector<Point> clean = WithoutRepeats(ring, true);
    if (clean.size() < 3) {
      Add(Severity::kError, "too-few-points", fmt::format("{} has {} distinct points (at least 3 needed)", name, clean.size()), true);
      return;
    }
    for (size_t i : RepeatedVertices(ring, true))
      Add(Severity::kWarning, "repeated-vertex",
          fmt::format("{} repeats vertex {} at ({:g}, {:g})", name, i + 1, ring[i].x, ring[i].y), true);
    size_t a = 0, b = 0;
    if (RingSelfIntersects(clean, &a, &b)) {
      Add(Severity::kError, "self-intersecting",
          fmt::format("{} crosses itself (edges {} and {} meet)", name, a + 1, b + 1), false);
      return;
    }
    if (std::abs(SignedArea(clean)) <= kEps) {
      Add(Severity::kError, "degenerate-shape", name + " has no area (its vertices are collinear)", true);
      return;
    }
    if (c_.clockwise_quadrilaterals && clean.size() == 4 && SignedArea(clean) < 0)
      Add(Severity::kWarning, "counter-clockwise",
          name + " runs counter-clockwise; DOTA lists the vertices clockwise from the head", true);
  }

  void CheckGrasp(const Grasp& g, const std::string& sub_place) {
    if (!CheckFinite(g, sub_place)) return;
    if (!(g.opening > 0) || !(g.jaw > 0)) {
      Add(Severity::kError, "degenerate-shape", fmt::format("grasp has no area (opening {:g}, jaw {:g})", g.opening, g.jaw),
          true, sub_place);
      return;
    }
    if (c_.width > 0 && (g.cx < 0 || g.cy < 0 || g.cx > c_.width || g.cy > c_.height))
      Add(Severity::kError, "outside-image",
          fmt::format("grasp centre ({:g}, {:g}) lies outside the {}x{} image", g.cx, g.cy, c_.width, c_.height), false,
          sub_place);
  }

  void Check(const Object& object) {
    const Geometry& g = object.geometry;
    if (CheckFinite(g, "")) CheckShape(g);
    for (size_t k = 0; k < object.grasps.size(); ++k) CheckGrasp(object.grasps[k], fmt::format(" grasp[{}]", k + 1));
  }

 private:
  void CheckShape(const Geometry& g) {
    switch (KindOf(g)) {
      case GeometryKind::kBox: {
        const Box& b = std::get<Box>(g);
        if (!(b.Width() > 0) || !(b.Height() > 0)) {
          Add(Severity::kError, "degenerate-shape",
              fmt::format("box has no area ({:g} x {:g} px: x0 {:g}, y0 {:g}, x1 {:g}, y1 {:g})", b.Width(), b.Height(),
                          b.x0, b.y0, b.x1, b.y1),
              true);
          return;
        }
        Box inside = b;
        if (c_.voc_one_based && (b.x0 == -1 || b.y0 == -1)) {
          const std::string which = b.x0 == -1 && b.y0 == -1 ? "xmin 0 and ymin 0" : b.x0 == -1 ? "xmin 0" : "ymin 0";
          Add(Severity::kWarning, "voc-zero-based",
              which + " cannot occur in 1-based VOC coordinates: the file looks 0-based (read it with --voc-offset zero)",
              true);
          inside.x0 = std::max(inside.x0, 0.0);
          inside.y0 = std::max(inside.y0, 0.0);
        }
        CheckOutside(inside, true, "");
        return;
      }
      case GeometryKind::kRotatedBox: {
        const RotatedBox& r = std::get<RotatedBox>(g);
        if (!(std::min(r.w, r.h) >= 1)) {
          Add(Severity::kError, "thin-rotated-box", fmt::format("rotated box has a side below one pixel ({:g} x {:g} px)", r.w, r.h),
              true);
          return;
        }
        if (!IsCanonical(r))
          Add(Severity::kWarning, "angle-not-normalised",
              fmt::format("rotated box is not canonical (w {:g}, h {:g}, angle {:g} rad; expected w >= h and angle in "
                          "[-pi/2, pi/2))", r.w, r.h, r.angle_rad),
              true);
        CheckOutside(g, false, "");
        return;
      }
      case GeometryKind::kPolygon: {
        const auto& rings = std::get<Polygon>(g).rings;
        if (rings.empty()) {
          Add(Severity::kError, "too-few-points", "polygon has no points", true);
          return;
        }
        for (size_t r = 0; r < rings.size(); ++r) CheckRing(rings[r], r, rings.size());
        CheckOutside(g, true, "");
        return;
      }
      case GeometryKind::kMask: {
        const Mask& m = std::get<Mask>(g);
        if (!rle::Validate(m)) {
          Add(Severity::kError, "invalid-mask", rle::Validate(m).error().message, false);
          return;
        }
        if (rle::Area(m) <= 0) {
          Add(Severity::kError, "degenerate-shape", "mask has no pixels", true);
          return;
        }
        if (c_.width > 0 && (m.width != c_.width || m.height != c_.height)) {
          const int64_t outside = MaskPixelsOutside(m, c_);
          Add(Severity::kError, "outside-image",
              fmt::format("mask is {}x{} px but the image is {}x{} ({} mask pixels outside the image)", m.width, m.height,
                          c_.width, c_.height, outside),
              true);
        }
        return;
      }
      case GeometryKind::kPolyline: {
        const auto& points = std::get<Polyline>(g).points;
        if (WithoutRepeats(points, false).size() < 2) {
          Add(Severity::kError, "too-few-points",
              fmt::format("polyline has {} distinct points (at least 2 needed)", WithoutRepeats(points, false).size()), true);
          return;
        }
        for (size_t i : RepeatedVertices(points, false))
          Add(Severity::kWarning, "repeated-vertex",
              fmt::format("polyline repeats point {} at ({:g}, {:g})", i + 1, points[i].x, points[i].y), true);
        CheckOutside(g, true, "");
        return;
      }
      case GeometryKind::kPointSet: {
        const PointSet& ps = std::get<PointSet>(g);
        PointSet labelled;
        for (size_t i = 0; i < ps.points.size(); ++i)
          if (ps.visibility.empty() || ps.visibility[i] != 0) labelled.points.push_back(ps.points[i]);
        if (!labelled.points.empty()) CheckOutside(labelled, true, "");
        return;
      }
      case GeometryKind::kCircle: {
        const Circle& circle = std::get<Circle>(g);
        if (!(circle.radius > 0)) {
          Add(Severity::kError, "degenerate-shape", fmt::format("circle has no area (radius {:g})", circle.radius), true);
          return;
        }
        CheckOutside(g, false, "");
        return;
      }
      case GeometryKind::kGrasp: CheckGrasp(std::get<Grasp>(g), ""); return;
    }
  }

  const ShapeContext& c_;
  const Place& place_;
  std::vector<Finding>& out_;
};

bool Known(const ShapeContext& c) { return c.width > 0 && c.height > 0; }

// Repairs of one geometry; false = drop it.
bool RepairGeometry(Geometry& g, const ShapeContext& c, std::vector<std::string>& changes) {
  const std::string kind = KindPhrase(KindOf(g));
  for (const auto& [name, value] : Numbers(g)) {
    if (std::isfinite(value)) continue;
    changes.push_back(fmt::format("dropped the {}: {} = {}", kind, name, value));
    return false;
  }
  switch (KindOf(g)) {
    case GeometryKind::kBox: {
      Box& b = std::get<Box>(g);
      if (!(b.Width() > 0) || !(b.Height() > 0)) {
        changes.push_back("dropped the box: it has no area");
        return false;
      }
      if (Known(c) && !Overshoot(b, c).empty()) {
        changes.push_back("clipped the box to the image: it reached " + Overshoot(b, c));
        b = Box{std::max(b.x0, 0.0), std::max(b.y0, 0.0), std::min(b.x1, double(c.width)), std::min(b.y1, double(c.height))};
        if (!(b.Width() > 0) || !(b.Height() > 0)) {
          changes.push_back("dropped the box: nothing of it lies inside the image");
          return false;
        }
      }
      return true;
    }
    case GeometryKind::kRotatedBox: {
      RotatedBox& r = std::get<RotatedBox>(g);
      if (!(std::min(r.w, r.h) >= 1)) {
        changes.push_back(fmt::format("dropped the rotated box: a side is below one pixel ({:g} x {:g} px)", r.w, r.h));
        return false;
      }
      if (!IsCanonical(r)) {
        r = graspkit::Canonical(r);
        changes.push_back("normalised the rotated box (w >= h, angle in [-pi/2, pi/2))");
      }
      return true;
    }
    case GeometryKind::kPolygon: {
      auto& rings = std::get<Polygon>(g).rings;
      std::vector<std::vector<Point>> kept;
      for (size_t r = 0; r < rings.size(); ++r) {
        std::vector<Point> ring = WithoutRepeats(rings[r], true);
        if (ring.size() != rings[r].size())
          changes.push_back(fmt::format("removed {} repeated vertices of ring {}", rings[r].size() - ring.size(), r + 1));
        if (ring.size() < 3 || (std::abs(SignedArea(ring)) <= kEps && !RingSelfIntersects(ring))) {
          changes.push_back(fmt::format("dropped polygon ring {}: fewer than 3 points or no area", r + 1));
          continue;
        }
        if (c.clockwise_quadrilaterals && ring.size() == 4 && SignedArea(ring) < 0) {
          ring = {ring[0], ring[3], ring[2], ring[1]};
          changes.push_back("reordered the quadrilateral's vertices clockwise (head vertex kept first)");
        }
        if (Known(c) && !Overshoot(BoundingBox(ring), c).empty()) {
          changes.push_back(fmt::format("clipped polygon ring {} to the image: it reached {}", r + 1,
                                        Overshoot(BoundingBox(ring), c)));
          ring = ClipRing(ring, c.width, c.height);
          if (ring.size() < 3 || std::abs(SignedArea(ring)) <= kEps) {
            changes.push_back(fmt::format("dropped polygon ring {}: nothing of it lies inside the image", r + 1));
            continue;
          }
        }
        kept.push_back(std::move(ring));
      }
      rings = std::move(kept);
      return !rings.empty();
    }
    case GeometryKind::kMask: {
      Mask& m = std::get<Mask>(g);
      if (!rle::Validate(m)) return true;  // not repairable; kept as it is
      if (rle::Area(m) <= 0) {
        changes.push_back("dropped the mask: it has no pixels");
        return false;
      }
      if (Known(c) && (m.width != c.width || m.height != c.height)) {
        const cv::Mat pixels = rle::Decode(m);
        cv::Mat fitted = cv::Mat::zeros(c.height, c.width, CV_8U);
        const cv::Rect in = cv::Rect(0, 0, m.width, m.height) & cv::Rect(0, 0, c.width, c.height);
        if (!in.empty()) pixels(in).copyTo(fitted(in));
        changes.push_back(fmt::format("cropped the {}x{} mask to the {}x{} image", m.width, m.height, c.width, c.height));
        m = rle::Encode(fitted);
        if (rle::Area(m) <= 0) {
          changes.push_back("dropped the mask: nothing of it lies inside the image");
          return false;
        }
      }
      return true;
    }
    case GeometryKind::kPolyline: {
      auto& points = std::get<Polyline>(g).points;
      const std::vector<Point> clean = WithoutRepeats(points, false);
      if (clean.size() != points.size())
        changes.push_back(fmt::format("removed {} repeated points of the polyline", points.size() - clean.size()));
      points = clean;
      if (points.size() < 2) {
        changes.push_back("dropped the polyline: fewer than 2 distinct points");
        return false;
      }
      if (Known(c) && !Overshoot(BoundingBox(points), c).empty()) {
        changes.push_back("clamped the polyline to the image: it reached " + Overshoot(BoundingBox(points), c));
        for (Point& p : points) p = Clamp(p, c);
      }
      return true;
    }
    case GeometryKind::kPointSet: {
      PointSet& ps = std::get<PointSet>(g);
      int64_t moved = 0;
      for (size_t i = 0; Known(c) && i < ps.points.size(); ++i) {
        if (!ps.visibility.empty() && ps.visibility[i] == 0) continue;
        const Point clamped = Clamp(ps.points[i], c);
        moved += clamped == ps.points[i] ? 0 : 1;
        ps.points[i] = clamped;
      }
      if (moved) changes.push_back(fmt::format("clamped {} points to the image", moved));
      return true;
    }
    case GeometryKind::kCircle:
      if (!(std::get<Circle>(g).radius > 0)) {
        changes.push_back("dropped the circle: it has no area");
        return false;
      }
      return true;
    case GeometryKind::kGrasp: {
      const Grasp& grasp = std::get<Grasp>(g);
      if (!(grasp.opening > 0) || !(grasp.jaw > 0)) {
        changes.push_back("dropped the grasp: it has no area");
        return false;
      }
      return true;
    }
  }
  return true;
}

}  // namespace

bool RingSelfIntersects(const std::vector<Point>& ring, size_t* first, size_t* second) {
  const size_t n = ring.size();
  if (n < 4) return false;
  for (size_t i = 0; i < n; ++i) {
    const Point a = ring[i], b = ring[(i + 1) % n];
    const double ax0 = std::min(a.x, b.x), ax1 = std::max(a.x, b.x), ay0 = std::min(a.y, b.y), ay1 = std::max(a.y, b.y);
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      const Point c = ring[j], d = ring[(j + 1) % n];
      if (std::max(c.x, d.x) < ax0 || std::min(c.x, d.x) > ax1 || std::max(c.y, d.y) < ay0 || std::min(c.y, d.y) > ay1)
        continue;
      if (SegmentsMeet(a, b, c, d)) {
        if (first) *first = i;
        if (second) *second = j;
        return true;
      }
    }
  }
  return false;
}

void CheckObject(const Object& object, const ShapeContext& context, const Place& place, std::vector<Finding>& out) {
  Checker(context, place, out).Check(object);
}

bool RepairObject(Object& object, const ShapeContext& context, std::vector<std::string>& changes) {
  if (!RepairGeometry(object.geometry, context, changes)) return false;
  std::vector<Grasp> grasps;
  for (const Grasp& grasp : object.grasps) {
    Geometry g = grasp;
    if (RepairGeometry(g, context, changes)) grasps.push_back(std::get<Grasp>(g));
  }
  object.grasps = std::move(grasps);
  return true;
}

}  // namespace graspkit::annotate
