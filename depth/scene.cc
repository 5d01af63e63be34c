// SPDX-License-Identifier: MIT
#include "depth/scene.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"

namespace graspkit::depth {

namespace {

using Eigen::Vector3d;

double Draw(RandomStream& rng, const Span& s) { return s.lo == s.hi ? s.lo : rng.Uniform(s.lo, s.hi); }

Eigen::Matrix3d Yaw(double yaw) { return Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix(); }

double BowlRimRadius(const SolidShape& s) { return std::sqrt(s.height * (2 * s.sphere_radius - s.height)); }

// The solid's shape, drawn from its class.
SolidShape DrawShape(const ObjectClass& c, RandomStream& rng) {
  SolidShape s;
  s.kind = c.shape;
  switch (c.shape) {
    case SolidKind::kCylinder: s.radius = Draw(rng, c.radius), s.height = Draw(rng, c.height); break;
    case SolidKind::kBox:
      s.length = Draw(rng, c.length), s.width = Draw(rng, c.width), s.height = Draw(rng, c.height);
      if (s.width > s.length) std::swap(s.width, s.length);
      break;
    case SolidKind::kCup:
      s.radius = Draw(rng, c.radius), s.radius_top = Draw(rng, c.radius_top), s.height = Draw(rng, c.height);
      break;
    case SolidKind::kMug:
      s.radius = Draw(rng, c.radius), s.height = Draw(rng, c.height);
      s.handle_length = Draw(rng, c.handle_length), s.handle_width = Draw(rng, c.handle_width);
      s.handle_top = s.height * rng.Uniform(0.75, 0.9), s.handle_bottom = s.height * 0.2;
      break;
    case SolidKind::kBowl: s.sphere_radius = Draw(rng, c.sphere_radius), s.height = Draw(rng, c.height); break;
  }
  return s;
}

double FootprintRadius(const SolidShape& s, bool lying) {
  switch (s.kind) {
    case SolidKind::kCylinder: return lying ? std::hypot(s.height / 2, s.radius) : s.radius;
    case SolidKind::kBox: return std::hypot(s.length / 2, s.width / 2);
    case SolidKind::kCup: return std::max(s.radius, s.radius_top);
    case SolidKind::kMug: return s.radius + s.handle_length;
    case SolidKind::kBowl: return s.height >= s.sphere_radius ? s.sphere_radius : BowlRimRadius(s);
  }
  return 0;
}

// Height of the solid's top above the surface it rests on.
double OwnHeight(const SolidShape& s, bool lying) {
  if (s.kind == SolidKind::kCylinder && lying) return 2 * s.radius;
  return s.height;
}

// Places the solid with its lowest point at height `base_z` above (x, y).
Eigen::Isometry3d Pose(const SolidShape& s, bool lying, double x, double y, double base_z, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Yaw(yaw);
  switch (s.kind) {
    case SolidKind::kCylinder:
      if (lying) {
        t.linear() = Yaw(yaw) * Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix();
        t.translation() = Vector3d(x, y, base_z + s.radius);
      } else {
        t.translation() = Vector3d(x, y, base_z + s.height / 2);
      }
      break;
    case SolidKind::kBox: t.translation() = Vector3d(x, y, base_z + s.height / 2); break;
    default: t.translation() = Vector3d(x, y, base_z); break;
  }
  return t;
}

// The truth of the object's class rule (docs/depth.md "Grasp truth"): in the base frame,
// table normal up.
void SetTruth(SceneObject& o) {
  const Vector3d c = o.base_from_object.translation();
  const SolidShape& s = o.shape;
  o.approach = Vector3d(0, 0, -1);
  o.normal = Vector3d(0, 0, 1);
  switch (o.rule) {
    case GraspRuleKind::kTop:
    case GraspRuleKind::kCentroid:
      if (s.kind == SolidKind::kCylinder) o.grasp = c + Vector3d(0, 0, o.lying ? s.radius : s.height / 2);
      else if (s.kind == SolidKind::kBox) o.grasp = c + Vector3d(0, 0, s.height / 2);
      else o.grasp = o.base_from_object * Vector3d(0, 0, s.height);
      break;
    case GraspRuleKind::kHandle: {
      // The outer quarter of the object's extent along the handle, [r + L - W / 4, r + L]
      // with W = 2 r + L, at the handle's top: its centre.
      const double outer = s.radius + s.handle_length, extent = 2 * s.radius + s.handle_length;
      o.grasp = o.base_from_object * Vector3d(outer - extent / 8, 0, s.handle_top);
      break;
    }
    case GraspRuleKind::kRim:
      o.grasp = RimPointToward(o, Vector3d::Zero());  // nearest the robot base
      break;
  }
}

// Copies the pose and truth of `placed` into `o` (which keeps its id, class and colour).
void Place(SceneObject& o, const SceneObject& placed) {
  o.base_from_object = placed.base_from_object;
  o.grasp = placed.grasp, o.approach = placed.approach, o.normal = placed.normal;
  o.top_height = placed.top_height;
}

bool Overlaps(const std::vector<SceneObject>& placed, double x, double y, double radius, int except) {
  for (const SceneObject& p : placed) {
    if (p.id == except) continue;
    const Vector3d c = p.base_from_object.translation();
    if (std::hypot(c.x() - x, c.y() - y) < p.footprint_radius + radius + 0.005) return true;
  }
  return false;
}

}  // namespace

SceneObject PlaceObject(const SolidShape& shape, bool lying, const Vector3d& base, double yaw, GraspRuleKind rule) {
  SceneObject o;
  o.shape = shape;
  o.lying = lying;
  o.rule = rule;
  o.footprint_radius = FootprintRadius(shape, lying);
  o.base_from_object = Pose(shape, lying, base.x(), base.y(), base.z(), yaw);
  o.top_height = OwnHeight(shape, lying);
  SetTruth(o);
  return o;
}

Vector3d RimPointToward(const SceneObject& o, const Vector3d& toward) {
  const SolidShape& s = o.shape;
  const double rim = s.kind == SolidKind::kBowl ? BowlRimRadius(s) : s.radius_top;
  const Vector3d axis = o.base_from_object.translation();
  Vector3d dir = toward - axis;
  dir.z() = 0;
  if (dir.norm() < 1e-12) dir = Vector3d::UnitX();
  dir.normalize();
  return Vector3d(axis.x(), axis.y(), (o.base_from_object * Vector3d(0, 0, s.height)).z()) + rim * dir;
}

Scene MakeScene(const SceneConfig& config, const std::string& name) {
  RandomStream rng(config.seed, name);
  Scene scene;
  scene.name = name;
  double total_weight = 0;
  for (const ObjectClass& c : config.classes) total_weight += c.weight;
  const int count = static_cast<int>(rng.UniformInt(config.objects_lo, config.objects_hi));
  // The classes by weight; boxes are placed first so that later objects can go on them.
  std::vector<int> drawn;
  for (int n = 0; n < count; ++n) {
    double pick = rng.Uniform() * total_weight;
    int ci = 0;
    while (ci + 1 < static_cast<int>(config.classes.size()) && pick >= config.classes[ci].weight)
      pick -= config.classes[ci].weight, ++ci;
    drawn.push_back(ci);
  }
  std::stable_partition(drawn.begin(), drawn.end(),
                        [&](int ci) { return config.classes[ci].shape == SolidKind::kBox; });
  for (int ci : drawn) {
    const ObjectClass& oc = config.classes[ci];
    SceneObject o;
    o.id = static_cast<int>(scene.objects.size()) + 1;
    o.class_index = ci, o.class_name = oc.name, o.rule = oc.rule;
    o.shape = DrawShape(oc, rng);
    o.lying = oc.shape == SolidKind::kCylinder && rng.Bernoulli(oc.lying_p);
    for (int k = 0; k < 3; ++k)
      o.colour[k] = std::clamp(oc.colour[k] + static_cast<int>(rng.UniformInt(-oc.colour_jitter, oc.colour_jitter)), 0, 255);
    o.footprint_radius = FootprintRadius(o.shape, o.lying);
    const double yaw = rng.Uniform(-M_PI, M_PI);
    // On a free box, or on the table; a few tries each, then the object is left out.
    bool placed = false;
    if (oc.stackable && rng.Bernoulli(config.stack_p)) {
      std::vector<const SceneObject*> boxes;
      for (const SceneObject& p : scene.objects) {
        bool carries = false;
        for (const SceneObject& q : scene.objects) carries |= q.support == p.id;
        if (p.shape.kind == SolidKind::kBox && p.support == 0 && !carries) boxes.push_back(&p);
      }
      if (!boxes.empty()) {
        const SceneObject& box = *boxes[rng.UniformInt(0, static_cast<int64_t>(boxes.size()) - 1)];
        const Vector3d bc = box.base_from_object.translation();
        const double base_z = bc.z() + box.shape.height / 2;
        // Its centre on the middle half of the box's top, so that it rests on it.
        const Vector3d offset = box.base_from_object.linear() *
                                Vector3d(rng.Uniform(-0.25, 0.25) * box.shape.length,
                                         rng.Uniform(-0.25, 0.25) * box.shape.width, 0);
        const double x = bc.x() + offset.x(), y = bc.y() + offset.y();
        // A stacked box must fit on its support (no overhang that would tip it).
        const bool fits = o.shape.kind != SolidKind::kBox ||
                          (o.shape.length <= box.shape.length && o.shape.width <= box.shape.width);
        if (fits && !Overlaps(scene.objects, x, y, o.footprint_radius, box.id)) {
          Place(o, PlaceObject(o.shape, o.lying, Vector3d(x, y, base_z), yaw, o.rule));
          o.support = box.id;
          o.top_height += box.top_height;
          placed = true;
        }
      }
    }
    for (int attempt = 0; !placed && attempt < 30; ++attempt) {
      const double x = config.area_centre_m.x() + rng.Uniform(-0.5, 0.5) * config.area_size_m.x();
      const double y = config.area_centre_m.y() + rng.Uniform(-0.5, 0.5) * config.area_size_m.y();
      if (Overlaps(scene.objects, x, y, o.footprint_radius, 0)) continue;
      Place(o, PlaceObject(o.shape, o.lying, Vector3d(x, y, config.table_z_m), yaw, o.rule));
      placed = true;
    }
    if (!placed) continue;
    scene.objects.push_back(o);
  }
  return scene;
}

}  // namespace graspkit::depth
