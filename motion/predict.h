// SPDX-License-Identifier: MIT
// Future grasp points of moving objects from their last observations (graspkit predict):
// physics baselines, each from the observed centres (and grasp angles) at known times:
//   cv      constant velocity: least-squares line through the centres; angle constant
//           (the circular mean of the observed angles, which are 180-degree periodic).
//   ca      constant acceleration: least-squares parabola per axis (constant velocity
//           with fewer than 3 observations); angle turning at its least-squares rate.
//   kalman  a constant-velocity Kalman filter (white-noise acceleration) run over the
//           observations, then predicted ahead; angle as cv.
//   circle  a turntable: objects observed together (one sample, one platform) share the
//           centre and the angular rate; the centre from algebraic circle fits (Kasa) of
//           each object, refined geometrically (Gauss-Newton over the centre and one
//           radius per object), or given; the rate by least squares over the unwrapped
//           angles about it; points advance along each object's circle and the grasp
//           angle turns by the same rotation. Falls back to cv when the points are
//           (nearly) on a line.
// Pixels in the view's frame, y down; angles in radians, clockwise on screen.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"

namespace graspkit::motion {

enum class PredictMethod { kConstantVelocity, kConstantAcceleration, kKalman, kCircle };

struct Observation {
  double t_s = 0;
  Point p;
  double angle_rad = NAN;  // NaN: no angle observed
};

struct PredictItem {
  std::string id, class_name;
  std::string group;                  // items of one group ride one platform (circle pools them)
  std::vector<Observation> observed;  // in time order, at least 1
  std::vector<double> future_t_s;     // the times to predict
};

struct PredictedStep {
  Point p;
  double angle_rad = NAN;
};

struct PredictOptions {
  PredictMethod method = PredictMethod::kConstantVelocity;
  std::optional<Point> turntable_centre;   // circle: a known centre instead of the fitted one
  bool centre_from_all = false;            // circle: one centre fitted to every item (one turntable), rates per group
  std::optional<double> belt_direction_rad;  // cv, ca, kalman: motion only along this direction
  double observation_noise_px = 1.0;       // kalman: std of an observed centre, > 0
  double acceleration_noise = 10.0;        // kalman: white-noise acceleration, px / s^2, > 0
  Status Validate() const;
};

// One list of predicted steps per item (item order). Items of one group must be adjacent.
std::vector<std::vector<PredictedStep>> PredictPhysics(const std::vector<PredictItem>& items, const PredictOptions& options);

// One turntable's centre fitted to every item (concentric circles, one radius per item:
// algebraic, then geometric); nothing when the points cannot fix it (too few, on a line).
std::optional<Point> FitTurntableCentre(const std::vector<const PredictItem*>& items);

const char* PredictMethodName(PredictMethod method);
Result<PredictMethod> ParsePredictMethod(const std::string& name);  // cv | ca | kalman | circle

}  // namespace graspkit::motion
