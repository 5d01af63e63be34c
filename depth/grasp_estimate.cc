// SPDX-License-Identifier: MIT
#include "depth/grasp_estimate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include "depth/normals.h"

namespace graspkit::depth {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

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

constexpr double kAboveTable = 0.005;  // points lower than this are table, not object
constexpr int kInteriorErosionPx = 2;  // a face's interior: its band pixels this far from the band's edge

// The q-quantile of `values` (nearest rank).
double Quantile(std::vector<double> values, double q) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * static_cast<double>(values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

// Quantiles of an object's heights to a tenth of a millimetre from one counting pass
// (sorting thousands of heights per object cost more than the rest of a grasp).
class HeightHistogram {
 public:
  // Bins from kAboveTable up, filled by Add (the common case: one pass with the heights);
  // when a height is beyond them, overflow() tells the caller to build it again from all
  // heights with their range.
  HeightHistogram() : lo_(kAboveTable), counts_(kFixedBins, 0) {}
  // The heights in [from, ...) of `heights` (NaN = none), whose range is [lo, hi].
  HeightHistogram(const std::vector<float>& heights, double lo, double hi, double from) : lo_(lo) {
    counts_.assign(static_cast<size_t>((hi - lo) * kPerBin) + 2, 0);
    for (float h : heights)
      if (h >= from) ++counts_[static_cast<size_t>(std::max(0.0, (h - lo_) * kPerBin))], ++total_;
  }
  // The fixed bins' fill loop: `Count(h)` per height at or above kAboveTable (in locals,
  // so that the loop keeps its counters in registers), then `Close()`.
  class Filler {
   public:
    explicit Filler(HeightHistogram& h) : histogram_(h), bins_(h.counts_.data()), size_(h.counts_.size()) {}
    void Count(float h) {
      // Truncated through int as the four-at-a-time path does; beyond int: overflow.
      const float scaled = (h - static_cast<float>(kAboveTable)) * static_cast<float>(kPerBin);
      const size_t bin = scaled < 2e9f ? static_cast<size_t>(static_cast<int>(scaled)) : SIZE_MAX;
      if (bin < size_) ++bins_[bin];
      else overflow_ = true;
    }
    // The same for a bin computed by the caller as Count computes it.
    void CountBin(int bin) {
      if (static_cast<size_t>(bin) < size_) ++bins_[bin];
      else overflow_ = true;
    }
    // `counted`: how many heights were given (kept out of the loop: a counter there,
    // in memory beside the bins, chained every iteration on the one before).
    void Close(size_t counted) { histogram_.total_ = counted, histogram_.overflow_ = overflow_; }

   private:
    HeightHistogram& histogram_;
    uint32_t* bins_;
    size_t size_;
    bool overflow_ = false;
  };
  bool overflow() const { return overflow_; }
  // The centre of the bin holding the nearest-rank q-quantile.
  double Quantile(double q) const {
    const size_t rank = std::min(total_ - 1, static_cast<size_t>(q * static_cast<double>(total_ - 1) + 0.5));
    size_t seen = 0;
    for (size_t b = 0; b < counts_.size(); ++b) {
      seen += counts_[b];
      if (seen > rank) return lo_ + (static_cast<double>(b) + 0.5) / kPerBin;
    }
    return lo_ + static_cast<double>(counts_.size()) / kPerBin;
  }

  static constexpr double kPerBin = 10000;  // bins of a tenth of a millimetre

 private:
  static constexpr size_t kFixedBins = 5000;  // up to half a metre above the table
  double lo_ = 0;
  size_t total_ = 0;
  bool overflow_ = false;
  std::vector<uint32_t> counts_;
};

// Coordinates in the table plane: two unit vectors orthogonal to `up`.
struct PlaneBasis {
  Vector3d e1, e2;
  explicit PlaneBasis(const Vector3d& up) {
    e1 = up.unitOrthogonal();
    e2 = up.cross(e1);
  }
  Vector2d Of(const Vector3d& p) const { return {e1.dot(p), e2.dot(p)}; }
  Vector3d Direction(const Vector2d& d) const { return d.x() * e1 + d.y() * e2; }
};

// The object's valid points above the table, with their pixels.
struct Points {
  std::vector<Vector3d> p;
  std::vector<double> h;     // height above the table
  std::vector<Vector2d> uv;  // position in the table plane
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
  void Extent(const float* heights, float from, const Vector3d& direction, double& lo, double& hi) const {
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
};

// 2-D principal axes of the points `index` of `uv`: the centre and the major axis (unit).
void Axes2d(const std::vector<Vector2d>& uv, const Index& index, Vector2d& centre, Vector2d& major) {
  // Shifted by the first point for precision, sums in scalars (this runs on every point).
  const Vector2d k = uv[index.front()];
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (size_t i : index) {
    const double x = uv[i].x() - k.x(), y = uv[i].y() - k.y();
    sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
  }
  const double n = static_cast<double>(index.size());
  const double mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cxy = sxy / n - mx * my, cyy = syy / n - my * my;
  centre = k + Vector2d(mx, my);
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);  // the major axis of a 2 x 2 covariance
  major = Vector2d(std::cos(angle), std::sin(angle));
}

// The circle through the points `index` of `uv` (Kasa's algebraic fit).
bool FitCircle(const std::vector<Vector2d>& uv, const Index& index, Vector2d& centre, double& radius) {
  const Vector2d k = uv[index.front()];  // shifted for conditioning
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0, sz = 0;
  for (size_t i : index) {
    const double x = uv[i].x() - k.x(), y = uv[i].y() - k.y(), z = x * x + y * y;
    sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y, sxz += x * z, syz += y * z, sz += z;
  }
  Eigen::Matrix3d a;
  a << sxx, sxy, sx, sxy, syy, sy, sx, sy, static_cast<double>(index.size());
  const Vector3d x = a.ldlt().solve(Vector3d(sxz, syz, sz));
  if (!x.allFinite()) return false;
  // |d|^2 = A dx + B dy + C: centre (A / 2, B / 2), r^2 = C + |centre|^2.
  const Vector2d cc(x[0] / 2, x[1] / 2);
  const double rr = x[2] + cc.squaredNorm();
  if (!(rr > 0)) return false;
  centre = k + cc;
  radius = std::sqrt(rr);
  return true;
}

// FitCircle, then again without the points more than `tolerance` off the circle (a
// handle whose top reaches the rim's band, a neighbour's edge), twice.
bool FitCircleRobust(const std::vector<Vector2d>& uv, Index index, Vector2d& centre, double& radius,
                     double tolerance = 0.003) {
  if (index.size() < 3 || !FitCircle(uv, index, centre, radius)) return false;
  for (int round = 0; round < 2; ++round) {
    Index kept;
    for (size_t i : index)
      if (std::abs((uv[i] - centre).norm() - radius) <= tolerance) kept.push_back(i);
    if (kept.size() < 3 || kept.size() == index.size()) break;
    index = std::move(kept);
    if (!FitCircle(uv, index, centre, radius)) return false;
  }
  return true;
}

// Each image row's outermost points of `index`, as indices into `points`: only they can
// be hull vertices (the image-to-plane map keeps convexity). Points in row-major order
// (ObjectRegion's pixels are) have them as each row's first and last; any other order
// takes them by comparison.
Index RowExtremes(const Points& points, const Index& index) {
  Index extremes;
  bool row_major = true;
  size_t first = index.front(), last = first;
  for (size_t k = 1; k < index.size() && row_major; ++k) {
    const size_t i = index[k];
    const cv::Point& p = points.pixel[i];
    const cv::Point& q = points.pixel[last];
    if (p.y == q.y) {
      row_major = p.x > q.x;
    } else if (p.y > q.y) {
      extremes.push_back(first);
      if (last != first) extremes.push_back(last);
      first = i;
    } else {
      row_major = false;
    }
    last = i;
  }
  if (row_major) {
    extremes.push_back(first);
    if (last != first) extremes.push_back(last);
    return extremes;
  }
  int row_lo = INT32_MAX, row_hi = INT32_MIN;
  for (size_t i : index) row_lo = std::min(row_lo, points.pixel[i].y), row_hi = std::max(row_hi, points.pixel[i].y);
  std::vector<std::pair<int, int>> per_row(row_hi - row_lo + 1, {-1, -1});  // leftmost, rightmost point per row
  for (size_t i : index) {
    auto& [left, right] = per_row[points.pixel[i].y - row_lo];
    if (left < 0 || points.pixel[i].x < points.pixel[left].x) left = static_cast<int>(i);
    if (right < 0 || points.pixel[i].x > points.pixel[right].x) right = static_cast<int>(i);
  }
  extremes.clear();
  for (const auto& [left, right] : per_row)
    for (int i : {left, right})
      if (i >= 0) extremes.push_back(static_cast<size_t>(i));
  return extremes;
}

// The area centroid of the convex hull of the points `index`: Andrew's monotone chain
// over the rows' extremes, ordered along the direction the rows advance in the plane
// (they arrive in row order, so the insertion sort has almost nothing to move).
Vector2d HullCentroid(const Points& points, const Index& index, const Vector2d& fallback) {
  const Vector2d origin = points.uv[index.front()];  // offsets keep the cross products' digits
  std::vector<Vector2d> q;
  for (size_t i : RowExtremes(points, index)) q.push_back(points.uv[i] - origin);
  if (q.size() < 3) return fallback;
  Vector2d along = q.back() - q.front();
  if (along.squaredNorm() < 1e-18) along = Vector2d::UnitX();
  const Vector2d across(-along.y(), along.x());
  auto before = [&](const Vector2d& a, const Vector2d& b) {
    const double ka = along.dot(a), kb = along.dot(b);
    return ka < kb || (ka == kb && across.dot(a) < across.dot(b));
  };
  for (size_t i = 1; i < q.size(); ++i)
    for (size_t j = i; j > 0 && before(q[j], q[j - 1]); --j) std::swap(q[j], q[j - 1]);
  auto cross = [](const Vector2d& o, const Vector2d& a, const Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Vector2d> hull(2 * q.size());
  size_t n = 0;
  for (size_t i = 0; i < q.size(); ++i) {  // one side
    while (n >= 2 && cross(hull[n - 2], hull[n - 1], q[i]) <= 0) --n;
    hull[n++] = q[i];
  }
  for (size_t i = q.size() - 1, side = n + 1; i-- > 0;) {  // the other
    while (n >= side && cross(hull[n - 2], hull[n - 1], q[i]) <= 0) --n;
    hull[n++] = q[i];
  }
  --n;  // the first point closes the chain
  double area2 = 0, cx = 0, cy = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vector2d& a = hull[i];
    const Vector2d& b = hull[(i + 1) % n];
    const double c = a.x() * b.y() - b.x() * a.y();
    area2 += c, cx += (a.x() + b.x()) * c, cy += (a.y() + b.y()) * c;
  }
  if (std::abs(area2) < 1e-14) return fallback;
  return origin + Vector2d(cx / (3 * area2), cy / (3 * area2));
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

double NormaliseHalfTurn(double angle) {  // to [-pi/2, pi/2)
  angle = std::fmod(angle + M_PI / 2, M_PI);
  if (angle < 0) angle += M_PI;
  return angle - M_PI / 2;
}

// A face (a top, a crest, a handle's top) found in a band: the points of the band away
// from its edge (the walls that dip into the band lie at its edge) give the height
// profile across the surface's minor axis, a parabola (flat for a face, peaked for a
// crest); the band points on that profile, within the noise, are the face.
struct Face {
  bool valid = false;
  Index interior, points, sample;  // sample: a checkerboard half of the interior
  Vector2d minor = Vector2d::UnitX(), origin = Vector2d::Zero();
  Vector3d profile = Vector3d::Zero();  // h(s) = p0 + p1 s + p2 s^2, s along minor from origin
  double noise = 0;                     // RMS residual of the interior about the profile
  double half_width = 0;                // half the interior's extent across (along minor)

  double HeightAt(const Vector2d& uv) const {
    const double s = minor.dot(uv - origin);
    return profile[0] + s * (profile[1] + s * profile[2]);
  }
};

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

}  // namespace

GraspEstimate EstimateGrasp(const cv::Mat& depth, const CameraRays& rays, const ObjectRegion& region,
                            const TablePlane& table, GraspRuleKind rule, const RuleSet& rules, const Vector3d& toward) {
  GraspEstimate g;
  const size_t count = region.pixels.size();
  g.heights.resize(count);
  const PlaneBasis basis(table.up);
  // Every pixel's point and height first, in single precision and one array per
  // coordinate (the width and the kept points read them from there); full points only
  // for the pixels the rule looks at: the upper band, or, for a handle, the whole object.
  PixelPoints cloud(count);
  double h_lo = INFINITY, h_hi = -INFINITY;
  int above = 0;
  HeightHistogram histogram;
  HeightHistogram::Filler fill(histogram);
  const float up_x = static_cast<float>(table.up.x()), up_y = static_cast<float>(table.up.y()),
              up_z = static_cast<float>(table.up.z()), offset = static_cast<float>(table.offset);
  // Without distortion a ray is affine in the pixel, computed here in single precision
  // the same way for one pixel and for four along a row.
  const bool affine = !rays.distorted();
  const float cx = static_cast<float>(rays.camera().cx), cy = static_cast<float>(rays.camera().cy);
  const float inv_fx = static_cast<float>(1.0 / rays.camera().fx), inv_fy = static_cast<float>(1.0 / rays.camera().fy);
  float* heights = g.heights.data();
  float lo = INFINITY, hi = -INFINITY;
  auto count_height = [&](float h) {  // the statistics of one pixel's height (NaN: no reading)
    if (!(h >= static_cast<float>(kAboveTable))) return;
    ++above, lo = std::min(lo, h), hi = std::max(hi, h);
    fill.Count(h);
  };
#if CV_SIMD128
  const cv::v_int32x4 lane(0, 1, 2, 3);
  const cv::v_float32x4 v_cx = cv::v_setall_f32(cx), v_inv_fx = cv::v_setall_f32(inv_fx), v_up_x = cv::v_setall_f32(up_x),
                        v_up_y = cv::v_setall_f32(up_y), v_up_z = cv::v_setall_f32(up_z), v_offset = cv::v_setall_f32(offset),
                        zero = cv::v_setzero_f32(), nan = cv::v_setall_f32(std::numeric_limits<float>::quiet_NaN()),
                        v_above = cv::v_setall_f32(static_cast<float>(kAboveTable)),
                        v_per_bin = cv::v_setall_f32(static_cast<float>(HeightHistogram::kPerBin)),
                        v_inf = cv::v_setall_f32(INFINITY), v_ninf = cv::v_setall_f32(-INFINITY);
  cv::v_float32x4 v_lo = v_inf, v_hi = v_ninf;
#endif
  for (size_t i = 0; i < count;) {
    const cv::Point px = region.pixels[i];
#if CV_SIMD128
    // Four pixels in a row side by side (a mask's region is row-major): one load of depth.
    if (affine && i + 4 <= count) {
      const int* four = &region.pixels[i].x;
      const cv::v_int32x4 xy01 = cv::v_load(four), xy23 = cv::v_load(four + 4);
      const cv::v_int32x4 want01(px.x, px.y, px.x + 1, px.y), want23(px.x + 2, px.y, px.x + 3, px.y);
      if (cv::v_check_all((xy01 == want01) & (xy23 == want23))) {
        const cv::v_float32x4 z = cv::v_load(depth.ptr<float>(px.y) + px.x);
        const cv::v_float32x4 ray_x = (cv::v_cvt_f32(cv::v_setall_s32(px.x) + lane) - v_cx) * v_inv_fx;
        const cv::v_float32x4 ray_y = cv::v_setall_f32((static_cast<float>(px.y) - cy) * inv_fy);
        const cv::v_float32x4 x = ray_x * z, y = ray_y * z;
        const cv::v_float32x4 h = v_up_x * x + v_up_y * y + v_up_z * z + v_offset;
        const cv::v_float32x4 valid = z > zero;
        cv::v_store(cloud.x.get() + i, x), cv::v_store(cloud.y.get() + i, y);
        cv::v_store(cloud.z.get() + i, cv::v_select(valid, z, zero));
        cv::v_store(heights + i, cv::v_select(valid, h, nan));
        const cv::v_float32x4 counted = (h >= v_above) & valid;  // as count_height
        const int lanes = cv::v_signmask(counted);
        if (lanes != 0) {
          above += __builtin_popcount(lanes);
          v_lo = cv::v_min(v_lo, cv::v_select(counted, h, v_inf)), v_hi = cv::v_max(v_hi, cv::v_select(counted, h, v_ninf));
          alignas(16) int bins[4];
          cv::v_store_aligned(bins, cv::v_trunc((h - v_above) * v_per_bin));
          for (int k = 0; k < 4; ++k)
            if (lanes & (1 << k)) fill.CountBin(bins[k]);
        }
        i += 4;
        continue;
      }
    }
#endif
    const float z = depth.ptr<float>(px.y)[px.x];
    float ray_x, ray_y;
    if (affine) {
      ray_x = (static_cast<float>(px.x) - cx) * inv_fx, ray_y = (static_cast<float>(px.y) - cy) * inv_fy;
    } else {
      const Vector2d ray = rays.Ray(px.x, px.y);
      ray_x = static_cast<float>(ray.x()), ray_y = static_cast<float>(ray.y());
    }
    const bool valid = z > 0;
    const float x = ray_x * z, y = ray_y * z;
    const float h = up_x * x + up_y * y + up_z * z + offset;
    cloud.x[i] = x, cloud.y[i] = y, cloud.z[i] = valid ? z : 0.0f;
    heights[i] = valid ? h : std::numeric_limits<float>::quiet_NaN();
    count_height(heights[i]);
    ++i;
  }
#if CV_SIMD128
  lo = std::min(lo, cv::v_reduce_min(v_lo)), hi = std::max(hi, cv::v_reduce_max(v_hi));
#endif
  h_lo = lo, h_hi = hi;
  fill.Close(above);
  g.points = above;
  if (g.points < rules.min_points) {
    g.why_not = fmt::format("{} valid depth points above the table (at least {} needed)", g.points, rules.min_points);
    return g;
  }
  if (histogram.overflow()) histogram = HeightHistogram(g.heights, h_lo, h_hi, kAboveTable);
  const double object_top = histogram.Quantile(0.99);
  g.low_height_m = histogram.Quantile(0.05);
  const float keep_from = static_cast<float>(rule == GraspRuleKind::kHandle ? kAboveTable : object_top - rules.band_m);
  const float band_from = static_cast<float>(object_top - rules.band_m);
  // The kept pixels' indices, taken without a branch per pixel (kept and dropped pixels
  // interleave unpredictably; a missing reading's NaN height is never kept).
  Index keep(count + 1);
  size_t kept = 0;
  for (size_t i = 0; i < count; ++i) keep[kept] = static_cast<uint32_t>(i), kept += heights[i] >= keep_from;
  Points all;
  all.p.resize(kept), all.h.resize(kept), all.uv.resize(kept), all.pixel.resize(kept);
  Index object_band(kept + 1);
  size_t in_band = 0;
  for (size_t k = 0; k < kept; ++k) {
    const uint32_t i = keep[k];
    const Vector3d p(cloud.x[i], cloud.y[i], cloud.z[i]);
    all.p[k] = p, all.h[k] = table.Height(p), all.uv[k] = basis.Of(p), all.pixel[k] = region.pixels[i];
    object_band[in_band] = k;
    in_band += heights[i] >= band_from;
  }
  object_band.resize(in_band);
  const double pixel_m = all.p[0].z() / rays.camera().fx;  // about one pixel's footprint
  auto band_of = [&](const Index& from, double top) {
    Index band;
    for (size_t i : from)
      if (all.h[i] >= top - rules.band_m) band.push_back(i);
    return band;
  };
  Face object_face = FindFace(all, object_band, depth);
  // The object's own upper surface, for the pick order (a mug's handle is its grasp, its
  // rim its top).
  g.top_height_m = object_top;
  g.mean_height_m = object_face.valid ? object_face.HeightAt(object_face.origin)
                                      : RimHeight(all, object_band, object_top, rules.band_m);

  // The rule's part of the object: all of it, or the handle's outer quarter.
  double band_top = object_top;
  Index band = object_band;
  // The rule's face: the object's own, or (a handle) found again in the handle's part.
  Face handle_face;
  Face& face = rule == GraspRuleKind::kHandle ? handle_face : object_face;
  Index handle_part;  // the handle's outer quarter
  if (rule == GraspRuleKind::kHandle) {
    // The body: the rim's circle. The handle: what lies outside it; its direction: the
    // mean of those points. The rule's part: the outer quarter of the object's extent
    // along that direction.
    Vector2d body;
    double body_r = 0;
    if (!FitCircleRobust(all.uv, OnSurfaceOnly(depth, all, object_band), body, body_r)) {
      g.why_not = "the mug's rim does not fit a circle";
      return g;
    }
    // The handle: the densest direction of the points outside the rim (flying pixels
    // and noise make a thin ring all round, dropped as such; the handle is one compact
    // cluster).
    constexpr int kSectors = 36;
    std::array<int, kSectors> sector{};
    Index outside;
    for (size_t i = 0; i < all.size(); ++i) {
      const Vector2d d = all.uv[i] - body;
      // Well clear of the wall (whose visible side, smeared by noise, would outvote a
      // handle), which still leaves most of a handle at least 0.7 radius long.
      if (d.norm() <= body_r * 1.25 || !OnSurface(depth, all.pixel[i], 0.008)) continue;
      outside.push_back(i);
      const int k = static_cast<int>(std::floor((std::atan2(d.y(), d.x()) + M_PI) / (2 * M_PI) * kSectors)) % kSectors;
      ++sector[k];
    }
    int best_sector = 0, best_count = -1;
    for (int k = 0; k < kSectors; ++k) {
      const int count = sector[(k + kSectors - 1) % kSectors] + sector[k] + sector[(k + 1) % kSectors];
      if (count > best_count) best_count = count, best_sector = k;
    }
    if (best_count < 3) {
      g.why_not = "no handle outside the mug's rim";
      return g;
    }
    const double sector_angle = (best_sector + 0.5) / kSectors * 2 * M_PI - M_PI;
    Vector2d out_sum = Vector2d::Zero();
    for (size_t i : outside) {
      const Vector2d d = all.uv[i] - body;
      const double off = std::remainder(std::atan2(d.y(), d.x()) - sector_angle, 2 * M_PI);
      if (std::abs(off) <= 1.5 * 2 * M_PI / kSectors) out_sum += d.normalized();
    }
    const Vector2d dir = out_sum.normalized();
    // The object's extent along it: from the far side of the rim's circle to the
    // handle's end (the points beside the handle's axis, robust to a few flying pixels).
    std::vector<double> along_handle;
    for (size_t i : outside) {
      const Vector2d d = all.uv[i] - body;
      const double s = dir.dot(d), lateral = std::abs(dir.x() * d.y() - dir.y() * d.x());
      if (s > 0 && lateral < 0.5 * body_r) along_handle.push_back(s);
    }
    if (along_handle.size() < 3) {
      g.why_not = "no handle outside the mug's rim";
      return g;
    }
    // The extreme pixel centres lie on average half a pixel inside the handle's end.
    const double hi = Quantile(along_handle, 0.995) + pixel_m / 2, lo = -body_r;
    const double start = hi - (hi - lo) / 4;
    Index& quarter = handle_part;
    std::vector<double> quarter_h;
    for (size_t i = 0; i < all.size(); ++i)
      if (dir.dot(all.uv[i] - body) >= start) quarter.push_back(i), quarter_h.push_back(all.h[i]);
    if (quarter.size() < 3) {
      g.why_not = "too few depth points in the handle's outer quarter";
      return g;
    }
    band_top = Quantile(quarter_h, 0.99);
    band = band_of(quarter, band_top);
    handle_face = FindFace(all, band, depth);
  }
  if (band.size() < 3) {
    g.why_not = "too few depth points on the upper surface";
    return g;
  }
  if (rule == GraspRuleKind::kHandle && !face.valid) {
    // A handle's top too thin or too holey for an interior: all its band is its face.
    face.valid = true;
    face.interior = face.points = face.sample = band;
    double mean = 0;
    for (size_t i : band) mean += all.h[i];
    face.profile = Vector3d(mean / static_cast<double>(band.size()), 0, 0);
  }
  const bool ring = rule == GraspRuleKind::kRim || !face.valid;
  // A rim is all depth edge: its flying pixels would pull the circle outwards.
  if (ring) band = OnSurfaceOnly(depth, all, band);
  if (band.size() < 3) {
    g.why_not = "too few depth points on the rim";
    return g;
  }
  const Index& surface = ring ? band : face.points;
  g.surface_points = static_cast<int>(surface.size());
  // Normal and curvature from the face's interior (no wall, no edge); a rim's from its ring.
  const Index& normal_points = ring ? band : face.sample;
  const PcaResult pca = PcaNormal(all.p, normal_points.data(), normal_points.size());
  g.normal = pca.valid ? pca.normal : table.up;
  g.curvature = pca.curvature;
  double mean_z = 0, spread = 0;
  const Index& depth_points = ring ? surface : face.sample;
  for (size_t i : depth_points) mean_z += all.p[i].z();
  g.mean_depth_m = mean_z / static_cast<double>(depth_points.size());
  if (!ring) {
    g.height_spread_m = face.noise;
  } else {
    double mean_h = 0;
    for (size_t i : surface) mean_h += all.h[i];
    mean_h /= static_cast<double>(surface.size());
    for (size_t i : surface) spread += (all.h[i] - mean_h) * (all.h[i] - mean_h);
    g.height_spread_m = std::sqrt(spread / static_cast<double>(surface.size()));
  }

  Vector2d centre, surface_major, rim_centre = Vector2d::Zero();
  if (ring) {
    Axes2d(all.uv, surface, centre, surface_major);
  } else {
    centre = face.origin;  // the interior's axes, found with the face
    surface_major = Vector2d(face.minor.y(), -face.minor.x());
  }
  double height = 0;
  if (ring) {
    // A rim: its circle's centre (a partial arc from an oblique view still has the right
    // centre), at the rim's height.
    double radius = 0;
    if (!FitCircleRobust(all.uv, surface, centre, radius)) {
      g.why_not = "the rim's points do not fit a circle";
      return g;
    }
    height = RimHeight(all, surface, band_top, rules.band_m);
    if (rule == GraspRuleKind::kRim) {
      // The rim's edge: the outermost of its points (the wall below the rim curves in);
      // the rim point nearest `toward`, in the table plane.
      std::vector<double> radial;
      for (size_t i : surface) radial.push_back((all.uv[i] - centre).norm());
      radius = Quantile(radial, 0.95);
      rim_centre = centre;
      Vector2d dir = basis.Of(toward) - centre;
      if (dir.norm() < 1e-9) dir = Vector2d(1, 0);
      centre += radius * dir.normalized();
    }
  } else {
    // The centre of the face's outline (its convex hull in the table plane): neither the
    // denser sampling of the near side of an oblique view nor an object resting on the
    // middle of a box's top moves it. Its height: the profile's there.
    centre = HullCentroid(all, face.points, centre);
    height = face.HeightAt(centre);
    if (face.profile[2] < 0) {
      const double vertex = -face.profile[1] / (2 * face.profile[2]);
      const double s = face.minor.dot(centre - face.origin);
      if (std::abs(vertex - s) < 0.01) height = face.profile[0] + vertex * (face.profile[1] + vertex * face.profile[2]);
    }
  }
  // A curved face (a lying cylinder's crest: its profile drops by over a millimetre
  // across the interior) has its normal at the grasp point, from the interior within
  // 6 mm of it (wider on noisy depth: ten times the face's noise); a flat face keeps the
  // normal of its whole interior (noise averaged).
  if (!ring) {
    const double half = face.half_width;
    if (std::abs(face.profile[2]) * half * half > 0.001) {
      Index near;
      double reach_pos = 0, reach_neg = 0;
      for (size_t i : face.interior) {
        if ((all.uv[i] - centre).norm() > std::max(0.006, 10 * face.noise)) continue;
        near.push_back(i);
        const double s = face.minor.dot(all.uv[i] - centre);
        reach_pos = std::max(reach_pos, s), reach_neg = std::max(reach_neg, -s);
      }
      // Symmetric across the crest: an oblique view keeps more of one flank, which would
      // tilt the normal of a curved patch.
      const double reach = std::min(reach_pos, reach_neg);
      Index patch;
      for (size_t i : near)
        if (std::abs(face.minor.dot(all.uv[i] - centre)) <= reach) patch.push_back(i);
      const PcaResult local = PcaNormal(all.p, patch.data(), patch.size());
      if (patch.size() >= 10 && local.valid) g.normal = local.normal, g.curvature = local.curvature;
    }
  }
  // The point above `centre` in the table plane, at `height`.
  g.point = basis.Direction(centre) + (height - table.offset) * table.up;
  g.approach = rule == GraspRuleKind::kCentroid ? Vector3d(-g.normal) : Vector3d(-table.up);

  // The closing direction: across a rotated box; radially across a rim's wall; else
  // across the surface's main axis (a top face's long side, a crest, a handle). The
  // opening: the object's extent along it (for a rim, of the points within 1 cm).
  Vector3d closing;
  if (region.closing_angle_rad) {
    const Vector2d pixel = rays.Project(g.point);
    const Vector2d step = pixel + 10.0 * Vector2d(std::cos(*region.closing_angle_rad), std::sin(*region.closing_angle_rad));
    const Vector2d r = rays.RayAt(step);
    const Vector3d ray(r.x(), r.y(), 1.0);
    const double t = table.up.dot(g.point) / table.up.dot(ray);
    closing = t * ray - g.point;
    closing -= closing.dot(table.up) * table.up;
  } else if (rule == GraspRuleKind::kRim) {
    closing = basis.Direction(basis.Of(g.point) - rim_centre);
  } else {
    closing = table.up.cross(basis.Direction(surface_major));
  }
  if (closing.norm() < 1e-12) closing = basis.e1;
  g.closing = closing.normalized();
  // Over every pixel of the object (closing . p = z (closing . ray)); a handle's over the
  // handle's quarter.
  const Vector2d grasp_uv = basis.Of(g.point);
  double narrow = INFINITY, wide = -INFINITY;
  for (size_t i : handle_part) {
    const double a = g.closing.dot(all.p[i]);
    narrow = std::min(narrow, a), wide = std::max(wide, a);
  }
  if (handle_part.empty() && rule == GraspRuleKind::kRim) {
    for (size_t i = 0; i < count; ++i) {
      if (!(g.heights[i] >= kAboveTable)) continue;
      const Vector3d p(cloud.x[i], cloud.y[i], cloud.z[i]);
      if ((basis.Of(p) - grasp_uv).norm() >= 0.01) continue;
      const double a = g.closing.dot(p);
      narrow = std::min(narrow, a), wide = std::max(wide, a);
    }
  } else if (handle_part.empty()) {
    cloud.Extent(g.heights.data(), static_cast<float>(kAboveTable), g.closing, narrow, wide);
  }
  // The outermost pixel centres lie half a pixel inside the silhouette on each side.
  g.width_m = wide >= narrow ? wide - narrow + pixel_m : 0.0;
  g.pixel = rays.Project(g.point);
  const Vector2d ahead = rays.Project(g.point + 0.01 * g.closing);
  g.yaw_rad = NormaliseHalfTurn(std::atan2(ahead.y() - g.pixel.y(), ahead.x() - g.pixel.x()));
  g.found = true;
  return g;
}

}  // namespace graspkit::depth
