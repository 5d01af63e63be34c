// SPDX-License-Identifier: MIT
#include "depth/depth_noise.h"

#include <cmath>

namespace graspkit::depth {

double AxialSigma(const SensorNoise& noise, double z) {
  const double d = z - noise.sigma_ref_m;
  return noise.sigma_base_m + noise.sigma_quad * d * d;
}

void ApplySensorNoise(cv::Mat& depth, const cv::Mat& shadow, const SensorNoise& noise, double fx, RandomStream& rng) {
  const cv::Mat clean = depth.clone();
  const int rows = depth.rows, cols = depth.cols;
  const double fb = fx * noise.baseline_m;
  for (int r = 0; r < rows; ++r) {
    float* out = depth.ptr<float>(r);
    const float* z = clean.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      double v = z[c];
      if (!(v > 0)) continue;
      if (!shadow.empty() && shadow.at<uchar>(r, c)) {
        out[c] = 0;
        continue;
      }
      // The neighbour with the largest jump decides whether this is an edge pixel.
      double jump = 0, other = v;
      const int dr[4] = {-1, 1, 0, 0}, dc[4] = {0, 0, -1, 1};
      for (int k = 0; k < 4; ++k) {
        const int rr = r + dr[k], cc = c + dc[k];
        if (rr < 0 || rr >= rows || cc < 0 || cc >= cols) continue;
        const double n = clean.at<float>(rr, cc);
        if (n > 0 && std::abs(n - v) > jump) jump = std::abs(n - v), other = n;
      }
      if (jump > noise.edge_threshold_m) {
        const double u = rng.Uniform();
        if (u < noise.edge_missing_p) {
          out[c] = 0;
          continue;
        }
        if (u < noise.edge_missing_p + noise.flying_p) v += (other - v) * rng.Uniform(0.2, 0.8);
      }
      v += rng.Normal(0, AxialSigma(noise, v));
      if (noise.disparity_step_px > 0 && fb > 0 && v > 0) {
        const double disparity = std::round(fb / v / noise.disparity_step_px) * noise.disparity_step_px;
        v = disparity > 0 ? fb / disparity : 0;
      }
      if (noise.dropout_p > 0 && rng.Bernoulli(noise.dropout_p)) v = 0;
      out[c] = v > 0 ? static_cast<float>(v) : 0.0f;
    }
  }
}

}  // namespace graspkit::depth
