// SPDX-License-Identifier: MIT
#include "depth/depth_noise.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace graspkit::depth {

double AxialSigma(const SensorNoise& noise, double z) {
  const double d = z - noise.sigma_ref_m;
  return noise.sigma_base_m + noise.sigma_quad * d * d;
}

namespace {

// Standard normal quantiles at (k + 0.5) / 4096, k = 0..4095, for drawing a Gaussian from
// 32 random bits by table lookup (an inverse-CDF sampler, interpolated): a third of the
// cost of the polar method, the same on every platform, tails cut at 3.7 sigma.
const std::array<double, 4097>& NormalTable() {
  static const std::array<double, 4097> table = [] {
    std::array<double, 4097> t{};
    for (int k = 0; k <= 4096; ++k) {
      const double p = std::clamp((k + 0.5) / 4097.0, 1e-12, 1 - 1e-12);
      // Acklam's rational approximation of the normal quantile, refined by one Halley step.
      static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
      static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
      static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
      static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
      double x;
      if (p < 0.02425) {
        const double q = std::sqrt(-2 * std::log(p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
      } else if (p <= 1 - 0.02425) {
        const double q = p - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
      } else {
        const double q = std::sqrt(-2 * std::log(1 - p));
        x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
      }
      const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
      const double u = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
      t[k] = x - u / (1 + x * u / 2);
    }
    return t;
  }();
  return table;
}

// A standard normal draw from 32 random bits: 12 pick the table interval, 20 the point in it.
double NormalFromBits(uint32_t bits) {
  const std::array<double, 4097>& t = NormalTable();
  const uint32_t k = bits >> 20;
  const double f = (bits & 0xFFFFF) * (1.0 / 1048576.0);
  return t[k] + f * (t[k + 1] - t[k]);
}

// SplitMix64: the per-pixel bits, seeded once from the scene's stream (a tenth of
// mt19937_64's cost per draw, the same sequence everywhere).
struct PixelBits {
  uint64_t state;
  uint64_t Next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
};

}  // namespace

void ApplySensorNoise(cv::Mat& depth, const cv::Mat& shadow, const SensorNoise& noise, double fx, RandomStream& rng) {
  const cv::Mat clean = depth.clone();
  const int rows = depth.rows, cols = depth.cols;
  const double fb = fx * noise.baseline_m;
  const double inverse_step = noise.disparity_step_px > 0 ? 1.0 / noise.disparity_step_px : 0;
  PixelBits pixel_bits{rng.Next()};
  for (int r = 0; r < rows; ++r) {
    float* out = depth.ptr<float>(r);
    const float* z = clean.ptr<float>(r);
    const float* up = clean.ptr<float>(std::max(0, r - 1));
    const float* down = clean.ptr<float>(std::min(rows - 1, r + 1));
    const uchar* shadowed = shadow.empty() ? nullptr : shadow.ptr<uchar>(r);
    for (int c = 0; c < cols; ++c) {
      double v = z[c];
      if (!(v > 0)) continue;
      if (shadowed && shadowed[c]) {
        out[c] = 0;
        continue;
      }
      // The neighbour with the largest jump decides whether this is an edge pixel.
      double jump = 0, other = v;
      const float neighbours[4] = {r > 0 ? up[c] : 0.0f, r + 1 < rows ? down[c] : 0.0f, c > 0 ? z[c - 1] : 0.0f,
                                   c + 1 < cols ? z[c + 1] : 0.0f};
      for (float n : neighbours)
        if (n > 0 && std::abs(n - v) > jump) jump = std::abs(n - v), other = n;
      if (jump > noise.edge_threshold_m) {
        const double u = (pixel_bits.Next() >> 11) * 0x1.0p-53;
        if (u < noise.edge_missing_p) {
          out[c] = 0;
          continue;
        }
        if (u < noise.edge_missing_p + noise.flying_p) v += (other - v) * (0.2 + 0.6 * ((pixel_bits.Next() >> 11) * 0x1.0p-53));
      }
      // One 64-bit draw per pixel: the high half for the axial noise, the low for dropout.
      const uint64_t bits = pixel_bits.Next();
      v += AxialSigma(noise, v) * NormalFromBits(static_cast<uint32_t>(bits >> 32));
      if (noise.disparity_step_px > 0 && fb > 0 && v > 0) {
        const double disparity = std::floor(fb / v * inverse_step + 0.5) * noise.disparity_step_px;
        v = disparity > 0 ? fb / disparity : 0;
      }
      if (noise.dropout_p > 0 && (bits & 0xFFFFFFFFu) * (1.0 / 4294967296.0) < noise.dropout_p) v = 0;
      out[c] = v > 0 ? static_cast<float>(v) : 0.0f;
    }
  }
}

}  // namespace graspkit::depth
