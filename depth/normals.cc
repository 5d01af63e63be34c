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

bool SmallestEigenvector(const Eigen::Matrix3d& covariance, Eigen::Vector3d& normal, Eigen::Vector3d& eigenvalues) {
  // Scaled to unit size first, as PCL's eigen33 does, so tiny neighbourhoods keep precision.
  const double scale = covariance.cwiseAbs().maxCoeff();
  if (!(scale > 0) || !std::isfinite(scale)) return false;
  const Eigen::Matrix3d a = covariance / scale;
  const Eigen::Vector3d lambda = Eigenvalues(a);
  normal = EigenvectorOf(a, lambda[0]);
  eigenvalues = lambda * scale;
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
  const double scale = covariance.cwiseAbs().maxCoeff();
  result.major_axis = EigenvectorOf(covariance / scale, lambda[2] / scale);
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

PcaResult PcaNormal(const std::vector<Eigen::Vector3d>& points, const std::vector<size_t>& index,
                    const Eigen::Vector3d& viewpoint) {
  return Pca(
      index.size(), [&](size_t i) -> const Eigen::Vector3d& { return points[index[i]]; }, [](size_t) { return 1.0; },
      viewpoint);
}

cv::Mat PointCloud(const cv::Mat& depth_m, const std::vector<double>& rays) {
  cv::Mat points(depth_m.size(), CV_32FC3);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* z = depth_m.ptr<float>(r);
    cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
    const double* ray = rays.data() + 2 * static_cast<size_t>(r) * depth_m.cols;
    for (int c = 0; c < depth_m.cols; ++c) {
      const double zc = z[c];
      p[c] = zc > 0 ? cv::Vec3f(static_cast<float>(ray[2 * c] * zc), static_cast<float>(ray[2 * c + 1] * zc), z[c])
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
  std::vector<double> moments(static_cast<size_t>(rows) * cols * kChannels, 0.0);
  tbb::parallel_for(0, rows, [&](int r) {
    const cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
    double* m = moments.data() + static_cast<size_t>(r) * cols * kChannels;
    for (int c = 0; c < cols; ++c, m += kChannels) {
      if (!(p[c][2] > 0)) continue;
      const double x = p[c][0] - shift.x(), y = p[c][1] - shift.y(), z = p[c][2] - shift.z();
      m[0] = 1, m[1] = x, m[2] = y, m[3] = z;
      m[4] = x * x, m[5] = x * y, m[6] = x * z, m[7] = y * y, m[8] = y * z, m[9] = z * z;
    }
  });
  cv::Mat out(rows, cols, CV_32FC4);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, 16), [&](const tbb::blocked_range<int>& range) {
    std::vector<double> column_sums(static_cast<size_t>(cols) * kChannels);
    for (int r = range.begin(); r < range.end(); ++r) {
      const int r0 = std::max(0, r - radius), r1 = std::min(rows - 1, r + radius);
      std::fill(column_sums.begin(), column_sums.end(), 0.0);
      for (int rr = r0; rr <= r1; ++rr) {
        const double* m = moments.data() + static_cast<size_t>(rr) * cols * kChannels;
        for (size_t i = 0; i < column_sums.size(); ++i) column_sums[i] += m[i];
      }
      const cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
      cv::Vec4f* o = out.ptr<cv::Vec4f>(r);
      for (int c = 0; c < cols; ++c) {
        o[c] = cv::Vec4f(nan, nan, nan, nan);
        if (!(p[c][2] > 0)) continue;
        double s[kChannels] = {};
        const int c0 = std::max(0, c - radius), c1 = std::min(cols - 1, c + radius);
        for (int cc = c0; cc <= c1; ++cc) {
          const double* m = column_sums.data() + static_cast<size_t>(cc) * kChannels;
          for (int k = 0; k < kChannels; ++k) s[k] += m[k];
        }
        if (s[0] < 3) continue;
        const double n = s[0];
        const double mx = s[1] / n, my = s[2] / n, mz = s[3] / n;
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
