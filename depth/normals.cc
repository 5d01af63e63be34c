// SPDX-License-Identifier: MIT
#include "depth/normals.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <tbb/parallel_for.h>

namespace graspkit::depth {

namespace {

// The unit eigenvector of symmetric `a` for eigenvalue `lambda`: the longest cross product
// of two rows of (a - lambda I), which is orthogonal to both and so spans its null space.
Eigen::Vector3d EigenvectorOf(const Eigen::Matrix3d& a, double lambda) {
  Eigen::Matrix3d m = a;
  m.diagonal().array() -= lambda;
  const Eigen::Vector3d r0 = m.row(0).transpose(), r1 = m.row(1).transpose(), r2 = m.row(2).transpose();
  const Eigen::Vector3d c01 = r0.cross(r1), c02 = r0.cross(r2), c12 = r1.cross(r2);
  const double n01 = c01.squaredNorm(), n02 = c02.squaredNorm(), n12 = c12.squaredNorm();
  Eigen::Vector3d best = c01;
  double best_n = n01;
  if (n02 > best_n) best = c02, best_n = n02;
  if (n12 > best_n) best = c12, best_n = n12;
  if (best_n > 1e-24) return best / std::sqrt(best_n);
  // A repeated eigenvalue: every vector orthogonal to the longest row is an eigenvector.
  Eigen::Vector3d longest = r0;
  if (r1.squaredNorm() > longest.squaredNorm()) longest = r1;
  if (r2.squaredNorm() > longest.squaredNorm()) longest = r2;
  return longest.squaredNorm() > 0 ? longest.unitOrthogonal() : Eigen::Vector3d::UnitZ();
}

// Eigenvalues of symmetric `a`, ascending, by the trigonometric solution of the cubic.
Eigen::Vector3d Eigenvalues(const Eigen::Matrix3d& a) {
  const double p1 = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
  const double q = a.trace() / 3;
  if (p1 == 0) {
    Eigen::Vector3d d = a.diagonal();
    std::sort(d.data(), d.data() + 3);
    return d;
  }
  const double d0 = a(0, 0) - q, d1 = a(1, 1) - q, d2 = a(2, 2) - q;
  const double p = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2 * p1) / 6);
  Eigen::Matrix3d b = a;
  b.diagonal().array() -= q;
  b /= p;
  const double r = std::clamp(b.determinant() / 2, -1.0, 1.0);
  const double phi = std::acos(r) / 3;
  const double e_max = q + 2 * p * std::cos(phi);
  const double e_min = q + 2 * p * std::cos(phi + 2 * M_PI / 3);
  return {e_min, 3 * q - e_max - e_min, e_max};
}

}  // namespace

// The smallest eigenvalue `lambda0` and its unit eigenvector `n` of a symmetric positive
// semi-definite matrix given by its six entries, in scalars (the organised path runs it
// for every pixel). The entries are scaled to unit size first, as PCL's eigen33 does, so
// tiny neighbourhoods keep precision. Newton's method on the characteristic polynomial p
// from below: p is convex and decreasing left of its smallest root, so the steps rise to
// it without overshooting, in one or two steps when that root is well apart from the next
// (a surface patch). False when a near-double root makes it slow (an edge), for the closed
// form to take over. The eigenvector is the longest cross product of two rows of
// (a - lambda0 I).
inline bool NewtonNormal(double a00, double a01, double a02, double a11, double a12, double a22, double* n,
                         double& lambda0) {
  const double scale = std::max({std::abs(a00), std::abs(a01), std::abs(a02), std::abs(a11), std::abs(a12), std::abs(a22)});
  if (!(scale > 0) || !std::isfinite(scale)) return false;
  const double inv = 1.0 / scale;
  a00 *= inv, a01 *= inv, a02 *= inv, a11 *= inv, a12 *= inv, a22 *= inv;
  const double c2 = a00 + a11 + a22;
  const double m00 = a11 * a22 - a12 * a12, m01 = a01 * a22 - a12 * a02, m02 = a01 * a12 - a11 * a02;
  const double c1 = m00 + a00 * a22 - a02 * a02 + a00 * a11 - a01 * a01;
  const double c0 = a00 * m00 - a01 * m01 + a02 * m02;
  double x = std::min(0.0, c0);
  bool converged = false;
  for (int iteration = 0; iteration < 8 && !converged; ++iteration) {
    const double p = ((c2 - x) * x - c1) * x + c0;
    const double dp = (2 * c2 - 3 * x) * x - c1;
    if (!(dp < 0)) return false;
    const double step = -p / dp;
    x += step;
    converged = std::abs(step) <= 1e-15 * c2;
  }
  if (!converged) return false;
  // Rows of (a - x I); their longest cross product spans its null space.
  const double r00 = a00 - x, r11 = a11 - x, r22 = a22 - x;
  const double u0 = a01 * a12 - a02 * r11, u1 = a02 * a01 - r00 * a12, u2 = r00 * r11 - a01 * a01;  // r0 x r1
  const double v0 = a01 * r22 - a02 * a12, v1 = a02 * a02 - r00 * r22, v2 = r00 * a12 - a01 * a02;  // r0 x r2
  const double w0 = r11 * r22 - a12 * a12, w1 = a12 * a02 - a01 * r22, w2 = a01 * a12 - r11 * a02;  // r1 x r2
  const double nu = u0 * u0 + u1 * u1 + u2 * u2, nv = v0 * v0 + v1 * v1 + v2 * v2, nw = w0 * w0 + w1 * w1 + w2 * w2;
  double best = nu, b0 = u0, b1 = u1, b2 = u2;
  if (nv > best) best = nv, b0 = v0, b1 = v1, b2 = v2;
  if (nw > best) best = nw, b0 = w0, b1 = w1, b2 = w2;
  if (!(best > 1e-24)) return false;
  const double norm = 1.0 / std::sqrt(best);
  n[0] = b0 * norm, n[1] = b1 * norm, n[2] = b2 * norm;
  lambda0 = x * scale;
  return true;
}

bool SmallestEigenvector(const Eigen::Matrix3d& covariance, Eigen::Vector3d& normal, Eigen::Vector3d& eigenvalues) {
  // Scaled to unit size first, as PCL's eigen33 does, so tiny neighbourhoods keep precision.
  const double scale = covariance.cwiseAbs().maxCoeff();
  if (!(scale > 0) || !std::isfinite(scale)) return false;
  const Eigen::Matrix3d& c = covariance;
  double n[3], smallest = 0;
  if (NewtonNormal(c(0, 0), c(0, 1), c(0, 2), c(1, 1), c(1, 2), c(2, 2), n, smallest)) {
    // The other two from the trace and the sum of the principal minors.
    const double rest = c.trace() - smallest;
    const double product = c(0, 0) * c(1, 1) - c(0, 1) * c(0, 1) + c(0, 0) * c(2, 2) - c(0, 2) * c(0, 2) +
                           c(1, 1) * c(2, 2) - c(1, 2) * c(1, 2) - smallest * rest;
    const double disc = std::sqrt(std::max(0.0, rest * rest - 4 * product));
    eigenvalues = Eigen::Vector3d(smallest, (rest - disc) / 2, (rest + disc) / 2);
    normal = Eigen::Vector3d(n[0], n[1], n[2]);
    return true;
  }
  // The closed form, on the matrix scaled to unit size.
  const Eigen::Matrix3d a = covariance * (1.0 / scale);
  eigenvalues = Eigenvalues(a);
  normal = EigenvectorOf(a, eigenvalues[0]);
  eigenvalues *= scale;
  return normal.squaredNorm() > 0;
}

namespace {

// The weighted moments of points(i) for i in [0, n), shifted by the first point (as PCL's
// computeMeanAndCovarianceMatrix does) for precision; then the normal.
template <typename PointAt, typename WeightAt>
PcaResult Pca(size_t n, PointAt point, WeightAt weight, const Eigen::Vector3d& viewpoint) {
  PcaResult result;
  if (n < 3) return result;
  const Eigen::Vector3d k = point(0);
  double total = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (size_t i = 0; i < n; ++i) {
    const double w = weight(i);
    const Eigen::Vector3d d = point(i) - k;
    total += w;
    sum += w * d;
    xx += w * d.x() * d.x(), xy += w * d.x() * d.y(), xz += w * d.x() * d.z();
    yy += w * d.y() * d.y(), yz += w * d.y() * d.z(), zz += w * d.z() * d.z();
  }
  Eigen::Matrix3d outer;
  outer << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  if (!(total > 0)) return result;
  const Eigen::Vector3d mean = sum / total;
  const Eigen::Matrix3d covariance = outer / total - mean * mean.transpose();
  result.centroid = k + mean;
  Eigen::Vector3d normal, lambda;
  if (!SmallestEigenvector(covariance, normal, lambda)) return result;
  if (normal.dot(viewpoint - result.centroid) < 0) normal = -normal;
  result.normal = normal;
  result.eigenvalues = lambda;
  const double trace = lambda.sum();
  result.curvature = trace > 0 ? lambda[0] / trace : 0;
  result.valid = true;
  return result;
}

}  // namespace

PcaResult PcaNormal(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& viewpoint,
                    const std::vector<double>* weights) {
  return Pca(
      points.size(), [&](size_t i) -> const Eigen::Vector3d& { return points[i]; },
      [&](size_t i) { return weights ? (*weights)[i] : 1.0; }, viewpoint);
}

PcaResult PcaNormal(const std::vector<Eigen::Vector3d>& points, const uint32_t* index, size_t count,
                    const Eigen::Vector3d& viewpoint) {
  return Pca(
      count, [&](size_t i) -> const Eigen::Vector3d& { return points[index[i]]; }, [](size_t) { return 1.0; },
      viewpoint);
}

cv::Mat PointCloud(const cv::Mat& depth_m, const CameraRays& rays) {
  cv::Mat points(depth_m.size(), CV_32FC3);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* z = depth_m.ptr<float>(r);
    cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      const double zc = z[c];
      const Eigen::Vector2d ray = rays.Ray(c, r);
      p[c] = zc > 0 ? cv::Vec3f(static_cast<float>(ray.x() * zc), static_cast<float>(ray.y() * zc), z[c])
                    : cv::Vec3f(0, 0, 0);
    }
  }
  return points;
}

cv::Mat OrganizedNormals(const cv::Mat& points, int radius) {
  CV_Assert(points.type() == CV_32FC3 && radius >= 1);
  const int rows = points.rows, cols = points.cols;
  constexpr int kChannels = 10;  // n, x, y, z, xx, xy, xz, yy, yz, zz
  // One shift for the whole image keeps the moments small (and the separable sums exact
  // enough): the mean of the valid points.
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  int64_t valid = 0;
  for (int r = 0; r < rows; ++r) {
    const cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
    for (int c = 0; c < cols; ++c) {
      if (p[c][2] > 0) shift += Eigen::Vector3d(p[c][0], p[c][1], p[c][2]), ++valid;
    }
  }
  if (valid > 0) shift /= static_cast<double>(valid);
  // The 10 moments of row `r`'s points, zero where there is no point.
  auto row_moments = [&](int r, double* m) {
    const cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
    for (int c = 0; c < cols; ++c, m += kChannels) {
      if (!(p[c][2] > 0)) {
        std::fill(m, m + kChannels, 0.0);
        continue;
      }
      const double x = p[c][0] - shift.x(), y = p[c][1] - shift.y(), z = p[c][2] - shift.z();
      m[0] = 1, m[1] = x, m[2] = y, m[3] = z;
      m[4] = x * x, m[5] = x * y, m[6] = x * z, m[7] = y * y, m[8] = y * z, m[9] = z * z;
    }
  };
  cv::Mat out(rows, cols, CV_32FC4);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const size_t stride = static_cast<size_t>(cols) * kChannels;
  // Blocks of rows, each starting its window afresh: large enough that the restart is cheap.
  const int grain = std::max(16, rows / 8);
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, grain), [&](const tbb::blocked_range<int>& range) {
    // Sums over the window's rows, per column, slid down the block: a row in, a row out.
    // The moments of a row are made when it enters the window and again when it leaves
    // (cheaper than keeping every row's).
    std::vector<double> column_sums(stride, 0.0), row(stride);
    const int first = range.begin();
    for (int rr = std::max(0, first - radius); rr <= std::min(rows - 1, first + radius); ++rr) {
      row_moments(rr, row.data());
      for (size_t i = 0; i < stride; ++i) column_sums[i] += row[i];
    }
    for (int r = first; r < range.end(); ++r) {
      if (r > first) {
        if (r + radius < rows) {
          row_moments(r + radius, row.data());
          for (size_t i = 0; i < stride; ++i) column_sums[i] += row[i];
        }
        if (r - radius - 1 >= 0) {
          row_moments(r - radius - 1, row.data());
          for (size_t i = 0; i < stride; ++i) column_sums[i] -= row[i];
        }
      }
      const cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
      cv::Vec4f* o = out.ptr<cv::Vec4f>(r);
      // The window's sums slid along the row the same way.
      double s[kChannels] = {};
      for (int cc = 0; cc <= std::min(cols - 1, radius); ++cc)
        for (int k = 0; k < kChannels; ++k) s[k] += column_sums[cc * kChannels + k];
      for (int c = 0; c < cols; ++c) {
        if (c > 0) {
          if (c + radius < cols)
            for (int k = 0; k < kChannels; ++k) s[k] += column_sums[(c + radius) * kChannels + k];
          if (c - radius - 1 >= 0)
            for (int k = 0; k < kChannels; ++k) s[k] -= column_sums[(c - radius - 1) * kChannels + k];
        }
        o[c] = cv::Vec4f(nan, nan, nan, nan);
        if (!(p[c][2] > 0)) continue;
        const double n = std::round(s[0]);  // a count: exact despite the sliding
        if (n < 3) continue;
        const double inv_n = 1.0 / n;
        const double mx = s[1] * inv_n, my = s[2] * inv_n, mz = s[3] * inv_n;
        const double c00 = s[4] * inv_n - mx * mx, c11 = s[7] * inv_n - my * my, c22 = s[9] * inv_n - mz * mz;
        double fast[3], lambda0 = 0;
        if (NewtonNormal(c00, s[5] * inv_n - mx * my, s[6] * inv_n - mx * mz, c11, s[8] * inv_n - my * mz, c22, fast,
                         lambda0)) {
          const double trace = c00 + c11 + c22;
          const double fast_curvature = trace > 0 ? lambda0 / trace : 0;
          // Towards the camera centre (the viewpoint is the origin of the camera frame).
          const double sign = fast[0] * p[c][0] + fast[1] * p[c][1] + fast[2] * p[c][2] > 0 ? -1.0 : 1.0;
          o[c] = cv::Vec4f(static_cast<float>(sign * fast[0]), static_cast<float>(sign * fast[1]),
                           static_cast<float>(sign * fast[2]), static_cast<float>(fast_curvature));
          continue;
        }
        Eigen::Matrix3d cov;
        cov(0, 0) = s[4] / n - mx * mx;
        cov(0, 1) = cov(1, 0) = s[5] / n - mx * my;
        cov(0, 2) = cov(2, 0) = s[6] / n - mx * mz;
        cov(1, 1) = s[7] / n - my * my;
        cov(1, 2) = cov(2, 1) = s[8] / n - my * mz;
        cov(2, 2) = s[9] / n - mz * mz;
        Eigen::Vector3d normal, lambda;
        if (!SmallestEigenvector(cov, normal, lambda)) continue;
        // Towards the camera centre (the viewpoint is the origin of the camera frame).
        if (normal.dot(Eigen::Vector3d(p[c][0], p[c][1], p[c][2])) > 0) normal = -normal;
        const double trace = lambda.sum();
        o[c] = cv::Vec4f(static_cast<float>(normal.x()), static_cast<float>(normal.y()), static_cast<float>(normal.z()),
                         static_cast<float>(trace > 0 ? lambda[0] / trace : 0));
      }
    }
  });
  return out;
}

}  // namespace graspkit::depth
