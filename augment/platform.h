// SPDX-License-Identifier: MIT
// The platforms objects move on in mask sequences, in image coordinates (pixels of the
// rendered view, y down; angles clockwise on screen) with the scale given in pixels per
// centimetre: a conveyor moves everything on it at one constant velocity; a turntable
// turns everything on it about its centre at one angular speed, so an object's pose, and
// its grasp angle, turn with it.
#pragma once

#include <optional>

#include <opencv2/core/types.hpp>

#include "augment/params.h"
#include "augment/projective.h"
#include "core/random.h"

namespace graspkit::augment {

enum class PlatformKind { kConveyor, kTurntable };
enum class TurnDirection { kClockwise, kCounterClockwise, kEither };

struct ConveyorOptions {
  double direction_deg = 0;         // travel direction, clockwise from +x, [-360, 360]
  double direction_jitter_deg = 0;  // each sample's direction within +- this, [0, 180]
  Range speed_cm_s{3, 6};           // each sample's speed, drawn uniformly, [0, 1000]
};

struct TurntableOptions {
  std::optional<Point> centre_px;   // in the view; null = the view's centre
  Range radius_cm{2, 10};           // objects' centroids start this far from the centre, [0, 1000]
  Range speed_deg_s{20, 40};        // angular speed, drawn uniformly, [0, 3600]
  TurnDirection direction = TurnDirection::kEither;
};

struct PlatformOptions {
  PlatformKind kind = PlatformKind::kConveyor;
  double px_per_cm = 4;  // scale of the view, (0, 10000]
  ConveyorOptions conveyor;
  TurntableOptions turntable;
};

// One sample's platform motion.
struct Motion {
  PlatformKind kind = PlatformKind::kConveyor;
  Point velocity_px_s;   // conveyor
  Point centre;          // turntable
  double omega_rad_s = 0;  // turntable, clockwise positive

  // Maps where anything on the platform is at time 0 to where it is t_s seconds later.
  Homography At(double t_s) const;
};

// Draws the motion of one sample in a view of `view` pixels.
Motion DrawMotion(const PlatformOptions& options, cv::Size view, RandomStream& rng);

// Draws where an object's centroid is at time 0 such that it stays at least
// `margin_px` inside the view at every time in `times_s` (the input frames), trying up to
// 100 positions; returns false with the last one tried when none does.
bool DrawStart(const PlatformOptions& options, const Motion& motion, cv::Size view, const std::vector<double>& times_s,
               double margin_px, RandomStream& rng, Point& start);

const char* PlatformName(PlatformKind kind);  // "conveyor", "turntable"

}  // namespace graspkit::augment
