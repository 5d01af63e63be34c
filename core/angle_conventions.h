// SPDX-License-Identifier: MIT
// Rotated-box and grasp angle conventions of the tools graspkit talks to, converted to
// and from graspkit's canonical RotatedBox (mmrotate le90: w >= h, angle in
// [-pi/2, pi/2), radians, clockwise on screen) and Grasp (closing direction, radians,
// clockwise, [-pi/2, pi/2)). See shared research formats.md sections 7 and 12.2.
#pragma once

#include <array>

#include <opencv2/core/types.hpp>

#include "core/geometry.h"

namespace graspkit {

// Brings any (cx, cy, w, h, angle) with the clockwise-radian meaning into canonical form:
// swaps w and h (adding pi/2) when w < h, then wraps the angle to [-pi/2, pi/2).
// The rectangle covered is unchanged.
RotatedBox Canonical(RotatedBox box);

// roLabelImg <robndbox>: radians, clockwise, angle in [0, pi), w = the edge drawn
// horizontally (not necessarily the long one). From: any such box. To: w >= h kept from
// the canonical box, angle wrapped to [0, pi).
RotatedBox FromRoLabelImg(double cx, double cy, double w, double h, double angle_rad);
RotatedBox ToRoLabelImg(const RotatedBox& box);  // fields in roLabelImg's meaning

// OpenCV RotatedRect: degrees, clockwise on screen; the returned range of minAreaRect
// changed across versions, so From accepts any angle, To returns angle in [-90, 90)
// degrees with width >= height.
RotatedBox FromOpenCv(const cv::RotatedRect& rect);
cv::RotatedRect ToOpenCv(const RotatedBox& box);

// mmrotate angle versions: oc = (0, pi/2] with w and h swapped as needed (OpenCV >= 4.5.1
// style); le90 = long edge, [-pi/2, pi/2); le135 = long edge, [-pi/4, 3pi/4).
enum class MmrotateVersion { kOc, kLe90, kLe135 };
RotatedBox ToMmrotate(const RotatedBox& box, MmrotateVersion version);
RotatedBox FromMmrotate(const RotatedBox& box, MmrotateVersion version);

// Ultralytics xywhr (current releases): radians, clockwise, angle in [0, pi/2), w and h
// swapped when needed (not long-edge).
RotatedBox ToUltralytics(const RotatedBox& box);
RotatedBox FromUltralytics(const RotatedBox& xywhr);  // any range: canonicalises

// detectron2 RotatedBoxes: degrees, counter-clockwise on screen, [-180, 180).
RotatedBox ToDetectron2(const RotatedBox& box);   // angle field in degrees, CCW
RotatedBox FromDetectron2(double cx, double cy, double w, double h, double angle_deg_ccw);

// Datumaro RotatedBbox: degrees, clockwise, (-180, 180], w = |p0 p1|, no normalisation.
RotatedBox FromDatumaro(double cx, double cy, double w, double h, double angle_deg);
RotatedBox ToDatumaro(const RotatedBox& box);  // angle field in degrees, CW, [-90, 90)

// A rectangle from four corners in order, keeping the start vertex: w = |p0 p1|,
// h = |p1 p2|, angle = direction of p0 -> p1, centre = mean of the corners. Not
// canonicalised (the start vertex and head direction survive in angle in (-pi, pi]).
RotatedBox FromCornersKeepingStart(const std::array<Point, 4>& corners);

// Grasps. Cornell rectangles: four corners, edge p0 -> p1 is the grasp axis (its length
// is the opening), p1 -> p2 the jaw (GG-CNN's reading). Jacquard lines: x;y;theta;w;h
// with theta in degrees, clockwise on screen as stored (y down), w = opening, h = jaw.
// GG-CNN's internal angle is counter-clockwise: ToGgcnnAngle / FromGgcnnAngle.
Grasp CanonicalGrasp(Grasp grasp);  // wraps angle to [-pi/2, pi/2)
Grasp GraspFromCornell(const std::array<Point, 4>& corners);
std::array<Point, 4> CornellCorners(const Grasp& grasp);
Grasp GraspFromJacquard(double x, double y, double theta_deg, double opening, double jaw);
std::array<double, 5> ToJacquard(const Grasp& grasp);  // x, y, theta_deg, opening, jaw
double ToGgcnnAngle(const Grasp& grasp);              // radians, CCW on screen
double FromGgcnnAngle(double angle_rad_ccw);          // back to graspkit's CW [-pi/2, pi/2)
// (sin 2 theta, cos 2 theta): the 180-degree-symmetric encoding grasp networks regress.
std::array<double, 2> EncodeGraspAngle(double angle_rad);
double DecodeGraspAngle(double sin2, double cos2);  // back to [-pi/2, pi/2)

}  // namespace graspkit
