// SPDX-License-Identifier: MIT
// The two Kalman filters on boxes that SORT and ByteTrack use, with their published
// noise settings, so that `graspkit track --method sort|bytetrack` behaves as those
// trackers do.
#pragma once

#include <Eigen/Core>

#include "core/geometry.h"

namespace graspkit::motion {

// SORT (Bewley et al. 2016, sort.py): state [u, v, s, r, u', v', s'] = centre, area,
// aspect (w / h, constant), and the velocities of centre and area; one step per frame.
class SortFilter {
 public:
  explicit SortFilter(const Box& box);
  void Predict();  // the area's rate is zeroed first when it would make the area negative
  void Update(const Box& box);
  Box State() const;  // the state as a box; NaN sides when the area went negative

 private:
  Eigen::Matrix<double, 7, 1> x_;
  Eigen::Matrix<double, 7, 7> p_;
};

// ByteTrack's (and DeepSORT's) filter: state [x, y, a, h, x', y', a', h'] = centre,
// aspect, height and their velocities, noise scaled by the height (1/20 position, 1/160
// velocity).
class ByteFilter {
 public:
  explicit ByteFilter(const Box& box);
  // `lost`: the height's velocity is zeroed first, as ByteTrack does for lost tracks.
  void Predict(bool lost);
  void Update(const Box& box);
  Box State() const;

 private:
  Eigen::Matrix<double, 8, 1> x_;
  Eigen::Matrix<double, 8, 8> p_;
};

}  // namespace graspkit::motion
