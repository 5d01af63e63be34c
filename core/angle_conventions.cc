// SPDX-License-Identifier: MIT
#include "core/angle_conventions.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "core/geometry_ops.h"

namespace graspkit {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHalfPi = std::numbers::pi / 2;

double Radians(double degrees) { return degrees * (kPi / 180); }
double Degrees(double radians) { return radians * (180 / kPi); }

// Rotates the box's frame by quarter turns until its angle lies in [lo, lo + pi/2) (or
// (lo, lo + pi/2] with `open_low`), swapping w and h for each odd quarter turn. The
// rectangle covered is unchanged.
RotatedBox ToQuarterRange(RotatedBox box, double lo, bool open_low) {
  double wrapped = WrapAngle(box.angle_rad, lo, kHalfPi);
  if (open_low && wrapped == lo) wrapped += kHalfPi;
  const long long quarter_turns = std::llround((wrapped - box.angle_rad) / kHalfPi);
  if (quarter_turns % 2 != 0) std::swap(box.w, box.h);
  box.angle_rad = wrapped;
  return box;
}

Point Mean(const std::array<Point, 4>& p) { return (p[0] + p[1] + p[2] + p[3]) / 4; }

}  // namespace

RotatedBox Canonical(RotatedBox box) {
  if (box.w < box.h) {
    std::swap(box.w, box.h);
    box.angle_rad += kHalfPi;
  }
  box.angle_rad = WrapAngle(box.angle_rad, -kHalfPi, kPi);
  return box;
}

RotatedBox FromRoLabelImg(double cx, double cy, double w, double h, double angle_rad) {
  return Canonical(RotatedBox{cx, cy, w, h, angle_rad});
}

RotatedBox ToRoLabelImg(const RotatedBox& box) {
  RotatedBox out = Canonical(box);
  out.angle_rad = WrapAngle(out.angle_rad, 0, kPi);
  return out;
}

RotatedBox FromOpenCv(const cv::RotatedRect& rect) {
  return Canonical(RotatedBox{rect.center.x, rect.center.y, rect.size.width, rect.size.height,
                              Radians(rect.angle)});
}

cv::RotatedRect ToOpenCv(const RotatedBox& box) {
  const RotatedBox c = Canonical(box);
  // Degrees computed in double and wrapped again: float rounding must not leave [-90, 90).
  double degrees = WrapAngle(Degrees(c.angle_rad), -90, 180);
  if (static_cast<float>(degrees) >= 90.0f) degrees = -90;
  return cv::RotatedRect(cv::Point2f(static_cast<float>(c.cx), static_cast<float>(c.cy)),
                         cv::Size2f(static_cast<float>(c.w), static_cast<float>(c.h)),
                         static_cast<float>(degrees));
}

RotatedBox ToMmrotate(const RotatedBox& box, MmrotateVersion version) {
  switch (version) {
    case MmrotateVersion::kOc: return ToQuarterRange(box, 0, /*open_low=*/true);
    case MmrotateVersion::kLe90: return Canonical(box);
    case MmrotateVersion::kLe135: {
      RotatedBox out = Canonical(box);
      out.angle_rad = WrapAngle(out.angle_rad, -kPi / 4, kPi);
      return out;
    }
  }
  return Canonical(box);
}

RotatedBox FromMmrotate(const RotatedBox& box, MmrotateVersion) { return Canonical(box); }

RotatedBox ToUltralytics(const RotatedBox& box) {
  return ToQuarterRange(box, 0, /*open_low=*/false);
}

RotatedBox FromUltralytics(const RotatedBox& box) { return Canonical(box); }

RotatedBox ToDetectron2(const RotatedBox& box) {
  RotatedBox out = Canonical(box);
  out.angle_rad = WrapAngle(-Degrees(out.angle_rad), -180, 360);
  return out;
}

RotatedBox FromDetectron2(double cx, double cy, double w, double h, double angle_deg_ccw) {
  return Canonical(RotatedBox{cx, cy, w, h, -Radians(angle_deg_ccw)});
}

RotatedBox FromDatumaro(double cx, double cy, double w, double h, double angle_deg) {
  return Canonical(RotatedBox{cx, cy, w, h, Radians(angle_deg)});
}

RotatedBox ToDatumaro(const RotatedBox& box) {
  RotatedBox out = Canonical(box);
  out.angle_rad = Degrees(out.angle_rad);
  return out;
}

RotatedBox FromCornersKeepingStart(const std::array<Point, 4>& corners) {
  const Point centre = Mean(corners);
  const Point e0 = corners[1] - corners[0];
  const Point e1 = corners[2] - corners[1];
  return RotatedBox{centre.x, centre.y, std::hypot(e0.x, e0.y), std::hypot(e1.x, e1.y),
                    std::atan2(e0.y, e0.x)};
}

Grasp CanonicalGrasp(Grasp grasp) {
  grasp.angle_rad = WrapAngle(grasp.angle_rad, -kHalfPi, kPi);
  return grasp;
}

Grasp GraspFromCornell(const std::array<Point, 4>& corners) {
  const RotatedBox r = FromCornersKeepingStart(corners);
  return CanonicalGrasp(Grasp{r.cx, r.cy, r.w, r.h, r.angle_rad});
}

std::array<Point, 4> CornellCorners(const Grasp& grasp) { return Corners(grasp); }

Grasp GraspFromJacquard(double x, double y, double theta_deg, double opening, double jaw) {
  return CanonicalGrasp(Grasp{x, y, opening, jaw, Radians(theta_deg)});
}

std::array<double, 5> ToJacquard(const Grasp& grasp) {
  const Grasp g = CanonicalGrasp(grasp);
  return {g.cx, g.cy, Degrees(g.angle_rad), g.opening, g.jaw};
}

double ToGgcnnAngle(const Grasp& grasp) { return WrapAngle(-grasp.angle_rad, -kHalfPi, kPi); }

double FromGgcnnAngle(double angle_rad_ccw) { return WrapAngle(-angle_rad_ccw, -kHalfPi, kPi); }

std::array<double, 2> EncodeGraspAngle(double angle_rad) {
  return {std::sin(2 * angle_rad), std::cos(2 * angle_rad)};
}

double DecodeGraspAngle(double sin2, double cos2) {
  return WrapAngle(std::atan2(sin2, cos2) / 2, -kHalfPi, kPi);
}

}  // namespace graspkit
