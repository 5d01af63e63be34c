// SPDX-License-Identifier: MIT
// An object's depth points as grasp estimation holds them (grasp_estimate.cc and the
// helpers it calls: height_histogram.h, outline_fits.h, upper_face.h).
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core/types.hpp>

namespace graspkit::depth {

constexpr double kAboveTable = 0.005;  // points lower than this are table, not object

// Indices of an object's points: 32 bits, and not zeroed on resize (the lists are filled
// by advancing a cursor over a buffer sized for all, so zeroing it first is wasted).
template <typename T>
struct NoInitAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = NoInitAllocator<U>;
  };
  NoInitAllocator() = default;
  template <typename U>
  NoInitAllocator(const NoInitAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using Index = std::vector<uint32_t, NoInitAllocator<uint32_t>>;

// Coordinates in the table plane: two unit vectors orthogonal to `up`.
struct PlaneBasis {
  Eigen::Vector3d e1, e2;
  explicit PlaneBasis(const Eigen::Vector3d& up) {
    e1 = up.unitOrthogonal();
    e2 = up.cross(e1);
  }
  Eigen::Vector2d Of(const Eigen::Vector3d& p) const { return {e1.dot(p), e2.dot(p)}; }
  Eigen::Vector3d Direction(const Eigen::Vector2d& d) const { return d.x() * e1 + d.y() * e2; }
};

// The object's valid points above the table, with their pixels.
struct Points {
  std::vector<Eigen::Vector3d> p;
  std::vector<double> h;     // height above the table
  std::vector<Eigen::Vector2d> uv;  // position in the table plane
  std::vector<cv::Point> pixel;
  size_t size() const { return p.size(); }
};

// Every pixel's camera-frame point in single precision, a coordinate per array (z = 0:
// no reading), so that a pass over all of them runs four at a time.
struct PixelPoints {
  std::unique_ptr<float[]> x, y, z;  // not initialised: every element is written first
  size_t size;
  explicit PixelPoints(size_t n) : x(new float[n]), y(new float[n]), z(new float[n]), size(n) {}

  // The least and largest of direction . p over the points whose height is at least
  // `from` (NaN heights never are).
  void Extent(const float* heights, float from, const Eigen::Vector3d& direction, double& lo, double& hi) const;
};

}  // namespace graspkit::depth
