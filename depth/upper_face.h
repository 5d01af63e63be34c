// SPDX-License-Identifier: MIT
// An object's upper surface from its depth points (object_points.h): the face of a band
// of heights (a top, a crest, a handle's top) with its height profile, a rim's height,
// and the readings that lie on a surface (not flying pixels).
#pragma once

#include <opencv2/core/mat.hpp>

#include "depth/object_points.h"

namespace graspkit::depth {

// A face (a top, a crest, a handle's top) found in a band: the points of the band away
// from its edge (the walls that dip into the band lie at its edge) give the height
// profile across the surface's minor axis, a parabola (flat for a face, peaked for a
// crest); the band points on that profile, within the noise, are the face.
struct Face {
  bool valid = false;
  Index interior, points, sample;  // sample: a checkerboard half of the interior
  Eigen::Vector2d minor = Eigen::Vector2d::UnitX(), origin = Eigen::Vector2d::Zero();
  Eigen::Vector3d profile = Eigen::Vector3d::Zero();  // h(s) = p0 + p1 s + p2 s^2, s along minor from origin
  double noise = 0;                     // RMS residual of the interior about the profile
  double half_width = 0;                // half the interior's extent across (along minor)

  double HeightAt(const Eigen::Vector2d& uv) const {
    const double s = minor.dot(uv - origin);
    return profile[0] + s * (profile[1] + s * profile[2]);
  }
};

// The face of `band` (indices into `all`), found on `depth` (for the missing readings
// inside it); invalid when the band has no interior (a rim seen from above).
Face FindFace(const Points& all, const Index& band, const cv::Mat& depth);

// A rim's height: its wall points spread evenly over the band below it, so the mean of
// the upper half of the band lies a quarter band below the rim.
double RimHeight(const Points& all, const Index& band, double top, double band_m);

// Whether the reading at `px` lies on a surface: at least three of its eight neighbours
// read within `tolerance` of it. A flying pixel (a depth edge's mix of its two sides)
// has none; deprojected, it lands outside the object, where a handle is looked for.
bool OnSurface(const cv::Mat& depth, cv::Point px, double tolerance);

// The points `index` that OnSurface keeps (8 mm), or all of them when fewer than 3 are.
Index OnSurfaceOnly(const cv::Mat& depth, const Points& all, const Index& index);

}  // namespace graspkit::depth
