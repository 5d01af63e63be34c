// SPDX-License-Identifier: MIT
#include "augment/platform.h"

#include <cmath>
#include <numbers>

namespace graspkit::augment {

namespace {

constexpr double kDegree = std::numbers::pi / 180;

bool InView(Point p, cv::Size view, double margin) {
  return p.x >= margin && p.y >= margin && p.x <= view.width - margin && p.y <= view.height - margin;
}

}  // namespace

const char* PlatformName(PlatformKind kind) { return kind == PlatformKind::kConveyor ? "conveyor" : "turntable"; }

Homography Motion::At(double t_s) const {
  if (kind == PlatformKind::kConveyor) return Translation(velocity_px_s.x * t_s, velocity_px_s.y * t_s);
  return Rotation(omega_rad_s * t_s, centre);
}

Motion DrawMotion(const PlatformOptions& options, cv::Size view, RandomStream& rng) {
  Motion motion;
  motion.kind = options.kind;
  if (options.kind == PlatformKind::kConveyor) {
    const ConveyorOptions& c = options.conveyor;
    const double direction = (c.direction_deg + rng.Uniform(-c.direction_jitter_deg, c.direction_jitter_deg)) * kDegree;
    const double speed = rng.Uniform(c.speed_cm_s.lo, c.speed_cm_s.hi) * options.px_per_cm;
    motion.velocity_px_s = {speed * std::cos(direction), speed * std::sin(direction)};
    return motion;
  }
  const TurntableOptions& t = options.turntable;
  motion.centre = t.centre_px ? *t.centre_px : Point{view.width / 2.0, view.height / 2.0};
  const bool clockwise = t.direction == TurnDirection::kEither ? rng.Bernoulli(0.5) : t.direction == TurnDirection::kClockwise;
  motion.omega_rad_s = rng.Uniform(t.speed_deg_s.lo, t.speed_deg_s.hi) * kDegree * (clockwise ? 1 : -1);
  return motion;
}

bool DrawStart(const PlatformOptions& options, const Motion& motion, cv::Size view, const std::vector<double>& times_s,
               double margin_px, RandomStream& rng, Point& start) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    if (options.kind == PlatformKind::kConveyor) {
      start = {rng.Uniform(margin_px, view.width - margin_px), rng.Uniform(margin_px, view.height - margin_px)};
    } else {
      const double r = rng.Uniform(options.turntable.radius_cm.lo, options.turntable.radius_cm.hi) * options.px_per_cm;
      const double a = rng.Uniform(0, 2 * std::numbers::pi);
      start = motion.centre + Point{r * std::cos(a), r * std::sin(a)};
    }
    bool inside = true;
    for (double t : times_s) inside = inside && InView(Apply(motion.At(t), start), view, margin_px);
    if (inside) return true;
  }
  return false;
}

}  // namespace graspkit::augment
