// SPDX-License-Identifier: MIT
#include "depth/solids.h"

#include <cmath>

namespace graspkit::depth {

namespace {

using Eigen::Vector3d;

struct Best {
  double t = INFINITY;
  Vector3d normal;
  int part = 0;
  void Offer(double t_new, const Vector3d& n, int p) {
    if (t_new < t) t = t_new, normal = n, part = p;
  }
};

// Both roots of a t^2 + b t + c = 0 (NaN when none).
void Roots(double a, double b, double c, double& t0, double& t1) {
  t0 = t1 = NAN;
  if (std::abs(a) < 1e-300) {
    if (std::abs(b) > 0) t0 = -c / b;
    return;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return;
  // The numerically stable pair (no cancellation in either root).
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  t0 = q / a;
  t1 = q != 0 ? c / q : t0;
}

// A disc of `radius` in the plane z = z0.
void Disc(double z0, double radius, const Vector3d& o, const Vector3d& d, double t_min, int part, Best& best) {
  if (d.z() == 0) return;
  const double t = (z0 - o.z()) / d.z();
  if (!(t > t_min) || t >= best.t) return;
  const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
  if (x * x + y * y <= radius * radius) best.Offer(t, Vector3d(0, 0, 1), part);
}

// The lateral surface x^2 + y^2 = (r0 + k z)^2 for z in [z0, z1] (a cylinder when k = 0).
void Lateral(double r0, double k, double z0, double z1, const Vector3d& o, const Vector3d& d, double t_min, int part,
             Best& best) {
  const double rz = r0 + k * o.z();
  const double a = d.x() * d.x() + d.y() * d.y() - k * k * d.z() * d.z();
  const double b = 2 * (o.x() * d.x() + o.y() * d.y() - k * d.z() * rz);
  const double c = o.x() * o.x() + o.y() * o.y() - rz * rz;
  double roots[2];
  Roots(a, b, c, roots[0], roots[1]);
  for (double t : roots) {
    if (!(t > t_min) || t >= best.t) continue;
    const Vector3d p = o + t * d;
    if (p.z() < z0 || p.z() > z1) continue;
    best.Offer(t, Vector3d(p.x(), p.y(), -k * (r0 + k * p.z())).normalized(), part);
  }
}

// An axis-aligned box [lo, hi] by the slab method.
void Slab(const Vector3d& lo, const Vector3d& hi, const Vector3d& o, const Vector3d& d, double t_min, int part,
          Best& best) {
  double t_near = -INFINITY, t_far = INFINITY;
  int axis_near = 0, axis_far = 0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) {
      if (o[i] < lo[i] || o[i] > hi[i]) return;
      continue;
    }
    double ta = (lo[i] - o[i]) / d[i], tb = (hi[i] - o[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    if (ta > t_near) t_near = ta, axis_near = i;
    if (tb < t_far) t_far = tb, axis_far = i;
  }
  if (t_near > t_far) return;
  const double t = t_near > t_min ? t_near : t_far;
  const int axis = t_near > t_min ? axis_near : axis_far;
  if (!(t > t_min) || t >= best.t) return;
  Vector3d n = Vector3d::Zero();
  n[axis] = 1;
  best.Offer(t, n, part);
}

// The sphere |p - c| = radius where z <= z_max.
void SphereShell(const Vector3d& c, double radius, double z_max, const Vector3d& o, const Vector3d& d, double t_min,
                 int part, Best& best) {
  const Vector3d oc = o - c;
  double roots[2];
  Roots(d.squaredNorm(), 2 * oc.dot(d), oc.squaredNorm() - radius * radius, roots[0], roots[1]);
  for (double t : roots) {
    if (!(t > t_min) || t >= best.t) continue;
    const Vector3d p = o + t * d;
    if (p.z() > z_max) continue;
    best.Offer(t, (p - c) / radius, part);
  }
}

}  // namespace

const char* SolidKindName(SolidKind kind) {
  switch (kind) {
    case SolidKind::kCylinder: return "cylinder";
    case SolidKind::kBox: return "box";
    case SolidKind::kCup: return "cup";
    case SolidKind::kMug: return "mug";
    case SolidKind::kBowl: return "bowl";
  }
  return "?";
}

std::optional<RayHit> IntersectSolid(const SolidShape& s, const Vector3d& o, const Vector3d& d, double t_min) {
  Best best;
  switch (s.kind) {
    case SolidKind::kCylinder:
      Lateral(s.radius, 0, -s.height / 2, s.height / 2, o, d, t_min, 0, best);
      Disc(s.height / 2, s.radius, o, d, t_min, 1, best);
      Disc(-s.height / 2, s.radius, o, d, t_min, 1, best);
      break;
    case SolidKind::kBox: {
      const Vector3d half(s.length / 2, s.width / 2, s.height / 2);
      Slab(-half, half, o, d, t_min, 0, best);
      if (best.t < INFINITY && best.normal.z() != 0) best.part = 1;
      break;
    }
    case SolidKind::kCup:
      Lateral(s.radius, (s.radius_top - s.radius) / s.height, 0, s.height, o, d, t_min, 0, best);
      Disc(0, s.radius, o, d, t_min, 1, best);
      break;
    case SolidKind::kMug:
      Lateral(s.radius, 0, 0, s.height, o, d, t_min, 0, best);
      Disc(0, s.radius, o, d, t_min, 1, best);
      // The handle block starts inside the wall so that it meets the body without a gap.
      Slab(Vector3d(s.radius * 0.9, -s.handle_width / 2, s.handle_bottom),
           Vector3d(s.radius + s.handle_length, s.handle_width / 2, s.handle_top), o, d, t_min, 2, best);
      break;
    case SolidKind::kBowl:
      SphereShell(Vector3d(0, 0, s.sphere_radius), s.sphere_radius, s.height, o, d, t_min, 0, best);
      break;
  }
  if (!(best.t < INFINITY)) return std::nullopt;
  RayHit hit{best.t, best.normal, best.part};
  if (hit.normal.dot(d) > 0) hit.normal = -hit.normal;
  return hit;
}

void SolidBounds(const SolidShape& s, Vector3d& centre, Vector3d& half) {
  switch (s.kind) {
    case SolidKind::kCylinder:
      centre = Vector3d::Zero(), half = Vector3d(s.radius, s.radius, s.height / 2);
      return;
    case SolidKind::kBox:
      centre = Vector3d::Zero(), half = Vector3d(s.length / 2, s.width / 2, s.height / 2);
      return;
    case SolidKind::kCup: {
      const double r = std::max(s.radius, s.radius_top);
      centre = Vector3d(0, 0, s.height / 2), half = Vector3d(r, r, s.height / 2);
      return;
    }
    case SolidKind::kMug: {
      const double x_hi = s.radius + s.handle_length;
      centre = Vector3d((x_hi - s.radius) / 2, 0, s.height / 2);
      half = Vector3d((x_hi + s.radius) / 2, std::max(s.radius, s.handle_width / 2), s.height / 2);
      return;
    }
    case SolidKind::kBowl: {
      const double rim = std::sqrt(std::max(0.0, s.height * (2 * s.sphere_radius - s.height)));
      const double r = s.height >= s.sphere_radius ? s.sphere_radius : rim;
      centre = Vector3d(0, 0, s.height / 2), half = Vector3d(r, r, s.height / 2);
      return;
    }
  }
}

}  // namespace graspkit::depth
