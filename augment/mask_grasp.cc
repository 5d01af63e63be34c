// SPDX-License-Identifier: MIT
#include "augment/mask_grasp.h"

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "core/angle_conventions.h"

namespace graspkit::augment {

std::optional<MomentGrasp> GraspFromMask(const cv::Mat& bits, Point origin) {
  const cv::Moments m = cv::moments(bits, /*binaryImage=*/true);
  if (m.m00 <= 0) return std::nullopt;
  // Variances of the pixel squares: those of their centres plus 1/12 (a unit square's own).
  const double xx = m.mu20 / m.m00 + 1.0 / 12, yy = m.mu02 / m.m00 + 1.0 / 12, xy = m.mu11 / m.m00;
  const double spread = std::sqrt((xx - yy) * (xx - yy) + 4 * xy * xy);
  const double major = (xx + yy + spread) / 2, minor = std::max((xx + yy - spread) / 2, 0.0);
  // In the y-down pixel frame atan2 measures clockwise on screen.
  const double major_angle = 0.5 * std::atan2(2 * xy, xx - yy);
  MomentGrasp out;
  out.grasp = CanonicalGrasp({origin.x + m.m10 / m.m00 + 0.5, origin.y + m.m01 / m.m00 + 0.5, std::sqrt(12 * minor), 0,
                              major_angle + std::numbers::pi / 2});
  out.elongation = minor > 0 ? std::sqrt(major / minor) : INFINITY;
  return out;
}

}  // namespace graspkit::augment
