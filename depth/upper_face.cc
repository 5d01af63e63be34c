// SPDX-License-Identifier: MIT
#include "depth/upper_face.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Dense>

#include "depth/outline_fits.h"

namespace graspkit::depth {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

constexpr int kInteriorErosionPx = 2;  // a face's interior: its band pixels this far from the band's edge

// `out` = 255 where the (2 k + 1)^2 square about the pixel (k = kInteriorErosionPx) lies
// inside `mask` and is all 255 there (masks of 0 and 255), in two passes of a few
// vectorised ANDs per pixel (OpenCV's erode sets up more than it then spends on a face).
void ErodeSquare(const cv::Mat& mask, cv::Mat& out) {
  constexpr int k = kInteriorErosionPx;
  static_assert(k == 2, "the passes below are written out for a 5 x 5 square");
  // Sizes in locals: stores through uchar pointers may alias anything, a cv::Mat's
  // fields included, which would stop the loops from being vectorised.
  const int rows = mask.rows, cols = mask.cols;
  cv::Mat across(rows, cols, CV_8U, cv::Scalar(0));
  out.create(rows, cols, CV_8U);
  out.setTo(0);
  for (int y = 0; y < rows; ++y) {
    const uchar* m = mask.ptr<uchar>(y);
    uchar* a = across.ptr<uchar>(y);
    for (int x = k; x + k < cols; ++x) a[x] = m[x - 2] & m[x - 1] & m[x] & m[x + 1] & m[x + 2];
  }
  for (int y = k; y + k < rows; ++y) {
    const uchar *a0 = across.ptr<uchar>(y - 2), *a1 = across.ptr<uchar>(y - 1), *a2 = across.ptr<uchar>(y),
                *a3 = across.ptr<uchar>(y + 1), *a4 = across.ptr<uchar>(y + 2);
    uchar* o = out.ptr<uchar>(y);
    for (int x = 0; x < cols; ++x) o[x] = a0[x] & a1[x] & a2[x] & a3[x] & a4[x];
  }
}

}  // namespace

Face FindFace(const Points& all, const Index& band, const cv::Mat& depth) {
  const cv::Size image(depth.cols, depth.rows);
  Face face;
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
  for (size_t i : band) {
    const cv::Point& p = all.pixel[i];
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const cv::Rect box = cv::Rect(x0 - 1, y0 - 1, x1 - x0 + 3, y1 - y0 + 3) & cv::Rect(cv::Point(0, 0), image);
  // A band pixel is interior when its (2 k + 1)^2 square is all band or no reading (a
  // missing reading inside a face must not eat its interior): the mask eroded by that
  // square, with nothing outside the box.
  cv::Mat mask(box.size(), CV_8U), eroded;  // 255 where there is no reading
  const int box_rows = box.height, box_cols = box.width;
  for (int y = 0; y < box_rows; ++y) {
    const float* d = depth.ptr<float>(box.y + y) + box.x;
    uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < box_cols; ++x) m[x] = d[x] > 0 ? 0 : 255;
  }
  uchar* const mask_origin = mask.data - box.y * mask.step[0] - box.x;  // pixel (x, y) at origin + y * step + x
  const size_t mask_step = mask.step[0];
  for (size_t i : band) mask_origin[all.pixel[i].y * mask_step + all.pixel[i].x] = 255;
  ErodeSquare(mask, eroded);
  const uchar* const eroded_origin = eroded.data - box.y * eroded.step[0] - box.x;
  const size_t eroded_step = eroded.step[0];
  // Kept by advancing a cursor or not (interior and edge pixels interleave along a row).
  // The statistics below average: half of the interior (a checkerboard) is as good.
  face.interior.resize(band.size() + 1);
  Index sample(band.size() + 1);
  size_t inside = 0, sampled = 0;
  for (size_t i : band) {
    const cv::Point& p = all.pixel[i];
    const bool in = eroded_origin[p.y * eroded_step + p.x] != 0;
    face.interior[inside] = static_cast<uint32_t>(i), inside += in;
    sample[sampled] = static_cast<uint32_t>(i), sampled += in && ((p.x + p.y) & 1) == 0;
  }
  face.interior.resize(inside), sample.resize(sampled);
  // A rim seen from above has no interior: its band is a ring of wall.
  if (face.interior.size() < std::max<size_t>(10, band.size() / 10)) return face;
  if (sample.size() < 10) sample = face.interior;
  Vector2d major;
  Axes2d(all.uv, sample, face.origin, major);
  face.minor = Vector2d(-major.y(), major.x());
  // Least squares h = p0 + p1 s + p2 s^2 from the moments of s (scalars: every interior point).
  // Heights relative to the first point's, so that the residual below keeps its digits.
  const double h_ref = all.h[sample.front()];
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0, h0 = 0, h1 = 0, h2 = 0, hh = 0;
  double s_lo = INFINITY, s_hi = -INFINITY;
  for (size_t i : sample) {
    const Vector2d d = all.uv[i] - face.origin;
    const double s = face.minor.x() * d.x() + face.minor.y() * d.y(), s2 = s * s, h = all.h[i] - h_ref;
    m1 += s, m2 += s2, m3 += s2 * s, m4 += s2 * s2, h0 += h, h1 += s * h, h2 += s2 * h, hh += h * h;
    s_lo = std::min(s_lo, s), s_hi = std::max(s_hi, s);
  }
  Eigen::Matrix3d a;
  a << static_cast<double>(sample.size()), m1, m2, m1, m2, m3, m2, m3, m4;
  const Vector3d b(h0, h1, h2);
  face.profile = a.ldlt().solve(b);
  if (!face.profile.allFinite()) return face;
  // The least-squares residual sum of squares is h . h - profile . (X^T h).
  face.noise = std::sqrt(std::max(0.0, hh - face.profile.dot(b)) / static_cast<double>(sample.size()));
  face.profile[0] += h_ref;
  face.half_width = (s_hi - s_lo) / 2;
  face.sample = std::move(sample);
  const double tolerance = std::max(0.0005, 2.5 * face.noise);
  face.points.resize(band.size() + 1);
  size_t on_face = 0;
  for (size_t i : band) face.points[on_face] = i, on_face += all.h[i] >= face.HeightAt(all.uv[i]) - tolerance;
  face.points.resize(on_face);
  face.valid = face.points.size() >= 3;
  return face;
}

// A rim's height: its wall points spread evenly over the band below it, so the mean of
// the upper half of the band lies a quarter band below the rim.
double RimHeight(const Points& all, const Index& band, double top, double band_m) {
  double sum = 0;
  int n = 0;
  for (size_t i : band)
    if (all.h[i] >= top - band_m / 2) sum += all.h[i], ++n;
  return n > 0 ? sum / n + band_m / 4 : top;
}

// Whether the reading at `px` lies on a surface: at least three of its eight neighbours
// read within `tolerance` of it. A flying pixel (a depth edge's mix of its two sides)
// has none; deprojected, it lands outside the object, where a handle is looked for.
bool OnSurface(const cv::Mat& depth, cv::Point px, double tolerance) {
  const float z = depth.at<float>(px);
  int near = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if ((dx == 0 && dy == 0) || px.x + dx < 0 || px.y + dy < 0 || px.x + dx >= depth.cols || px.y + dy >= depth.rows) continue;
      const float n = depth.at<float>(px.y + dy, px.x + dx);
      near += n > 0 && std::abs(n - z) <= tolerance;
    }
  return near >= 3;
}

Index OnSurfaceOnly(const cv::Mat& depth, const Points& all, const Index& index) {
  Index kept;
  kept.reserve(index.size());
  for (size_t i : index)
    if (OnSurface(depth, all.pixel[i], 0.008)) kept.push_back(i);
  return kept.size() >= 3 ? kept : index;
}

}  // namespace graspkit::depth
