// SPDX-License-Identifier: MIT
#include "depth/object_points.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core/hal/intrin.hpp>

namespace graspkit::depth {

void PixelPoints::Extent(const float* heights, float from, const Eigen::Vector3d& direction, double& lo, double& hi) const {
  const float dx = static_cast<float>(direction.x()), dy = static_cast<float>(direction.y()),
              dz = static_cast<float>(direction.z());
  float l = INFINITY, h = -INFINITY;
  size_t i = 0;
#if CV_SIMD128
  const cv::v_float32x4 vdx = cv::v_setall_f32(dx), vdy = cv::v_setall_f32(dy), vdz = cv::v_setall_f32(dz),
                        vfrom = cv::v_setall_f32(from), inf = cv::v_setall_f32(INFINITY), ninf = cv::v_setall_f32(-INFINITY);
  cv::v_float32x4 vl = inf, vh = ninf;
  for (; i + 4 <= size; i += 4) {
    const cv::v_float32x4 a = vdx * cv::v_load(x.get() + i) + vdy * cv::v_load(y.get() + i) + vdz * cv::v_load(z.get() + i);
    const cv::v_float32x4 in = cv::v_load(heights + i) >= vfrom;
    vl = cv::v_min(vl, cv::v_select(in, a, inf)), vh = cv::v_max(vh, cv::v_select(in, a, ninf));
  }
  l = cv::v_reduce_min(vl), h = cv::v_reduce_max(vh);
#endif
  for (; i < size; ++i) {
    if (!(heights[i] >= from)) continue;
    const float a = dx * x[i] + dy * y[i] + dz * z[i];
    l = std::min(l, a), h = std::max(h, a);
  }
  lo = std::min(lo, static_cast<double>(l)), hi = std::max(hi, static_cast<double>(h));
}

}  // namespace graspkit::depth
