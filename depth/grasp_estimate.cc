// SPDX-License-Identifier: MIT
#include "depth/grasp_estimate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "depth/normals.h"

namespace graspkit::depth {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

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
  void Add(double h) {
    const size_t bin = static_cast<size_t>(std::max(0.0, (h - lo_) * kPerBin));
    if (bin >= counts_.size()) {
      overflow_ = true;
      return;
    }
    ++counts_[bin], ++total_;
  }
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

 private:
  static constexpr double kPerBin = 10000;  // bins of a tenth of a millimetre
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

// 2-D principal axes of the points `index` of `uv`: the centre and the major axis (unit).
void Axes2d(const std::vector<Vector2d>& uv, const std::vector<size_t>& index, Vector2d& centre, Vector2d& major) {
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
bool FitCircle(const std::vector<Vector2d>& uv, const std::vector<size_t>& index, Vector2d& centre, double& radius) {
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
bool FitCircleRobust(const std::vector<Vector2d>& uv, std::vector<size_t> index, Vector2d& centre, double& radius,
                     double tolerance = 0.003) {
  if (index.size() < 3 || !FitCircle(uv, index, centre, radius)) return false;
  for (int round = 0; round < 2; ++round) {
    std::vector<size_t> kept;
    for (size_t i : index)
      if (std::abs((uv[i] - centre).norm() - radius) <= tolerance) kept.push_back(i);
    if (kept.size() < 3 || kept.size() == index.size()) break;
    index = std::move(kept);
    if (!FitCircle(uv, index, centre, radius)) return false;
  }
  return true;
}

// The area centroid of the convex hull of the points `index`. Only each image row's
// outermost points can be hull vertices (the image-to-plane map keeps convexity), so the
// hull is taken over those.
Vector2d HullCentroid(const Points& points, const std::vector<size_t>& index, const Vector2d& fallback) {
  int row_lo = INT32_MAX, row_hi = INT32_MIN;
  for (size_t i : index) row_lo = std::min(row_lo, points.pixel[i].y), row_hi = std::max(row_hi, points.pixel[i].y);
  std::vector<std::pair<int, int>> extremes(row_hi - row_lo + 1, {-1, -1});  // leftmost, rightmost point per row
  for (size_t i : index) {
    auto& [left, right] = extremes[points.pixel[i].y - row_lo];
    if (left < 0 || points.pixel[i].x < points.pixel[left].x) left = static_cast<int>(i);
    if (right < 0 || points.pixel[i].x > points.pixel[right].x) right = static_cast<int>(i);
  }
  const Vector2d origin = points.uv[index.front()];  // floats hold millimetre offsets exactly enough
  std::vector<cv::Point2f> candidates;
  for (const auto& [left, right] : extremes) {
    for (int i : {left, right}) {
      if (i < 0) continue;
      const Vector2d q = points.uv[i] - origin;
      candidates.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
    }
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(candidates, hull);
  double area2 = 0, cx = 0, cy = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const cv::Point2f& a = hull[i];
    const cv::Point2f& b = hull[(i + 1) % hull.size()];
    const double cross = static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
    area2 += cross, cx += (a.x + b.x) * cross, cy += (a.y + b.y) * cross;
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

std::vector<size_t> OnSurfaceOnly(const cv::Mat& depth, const Points& all, const std::vector<size_t>& index) {
  std::vector<size_t> kept;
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
  std::vector<size_t> interior, points, sample;  // sample: a checkerboard half of the interior
  Vector2d minor = Vector2d::UnitX(), origin = Vector2d::Zero();
  Vector3d profile = Vector3d::Zero();  // h(s) = p0 + p1 s + p2 s^2, s along minor from origin
  double noise = 0;                     // RMS residual of the interior about the profile
  double half_width = 0;                // half the interior's extent across (along minor)

  double HeightAt(const Vector2d& uv) const {
    const double s = minor.dot(uv - origin);
    return profile[0] + s * (profile[1] + s * profile[2]);
  }
};

Face FindFace(const Points& all, const std::vector<size_t>& band, const cv::Mat& depth) {
  const cv::Size image(depth.cols, depth.rows);
  Face face;
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
  for (size_t i : band) {
    const cv::Point& p = all.pixel[i];
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const cv::Rect box = cv::Rect(x0 - 1, y0 - 1, x1 - x0 + 3, y1 - y0 + 3) & cv::Rect(cv::Point(0, 0), image);
  // A band pixel is interior when its (2 k + 1)^2 square is all band or no reading (a
  // missing reading inside a face must not eat its interior): counted on an integral image.
  cv::Mat mask = depth(box) <= 0, sums;  // 255 where there is no reading
  for (size_t i : band) mask.at<uchar>(all.pixel[i] - box.tl()) = 255;
  cv::integral(mask, sums, CV_32S);
  constexpr int k = kInteriorErosionPx, side = 2 * k + 1;
  for (size_t i : band) {
    const cv::Point p = all.pixel[i] - box.tl();
    if (p.x < k || p.y < k || p.x + k >= mask.cols || p.y + k >= mask.rows) continue;
    const int inside = sums.at<int>(p.y + k + 1, p.x + k + 1) - sums.at<int>(p.y - k, p.x + k + 1) -
                       sums.at<int>(p.y + k + 1, p.x - k) + sums.at<int>(p.y - k, p.x - k);
    if (inside == 255 * side * side) face.interior.push_back(i);
  }
  // A rim seen from above has no interior: its band is a ring of wall.
  if (face.interior.size() < std::max<size_t>(10, band.size() / 10)) return face;
  // The statistics below average: half of the interior (a checkerboard) is as good.
  std::vector<size_t> sample;
  sample.reserve(face.interior.size() / 2 + 1);
  for (size_t i : face.interior)
    if (((all.pixel[i].x + all.pixel[i].y) & 1) == 0) sample.push_back(i);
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
  for (size_t i : band)
    if (all.h[i] >= face.HeightAt(all.uv[i]) - tolerance) face.points.push_back(i);
  face.valid = face.points.size() >= 3;
  return face;
}

// A rim's height: its wall points spread evenly over the band below it, so the mean of
// the upper half of the band lies a quarter band below the rim.
double RimHeight(const Points& all, const std::vector<size_t>& band, double top, double band_m) {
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
  // Heights of every pixel first (one dot product each); full points only for the pixels
  // the rule looks at: the upper band, or, for a handle, the whole object.
  double h_lo = INFINITY, h_hi = -INFINITY;
  int above = 0;
  HeightHistogram histogram;
  for (size_t i = 0; i < count; ++i) {
    const cv::Point& px = region.pixels[i];
    const float z = depth.at<float>(px.y, px.x);
    if (!(z > 0)) {
      g.heights[i] = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    const Vector2d ray = rays.Ray(px.x, px.y);
    const double h = z * (table.up.x() * ray.x() + table.up.y() * ray.y() + table.up.z()) + table.offset;
    g.heights[i] = static_cast<float>(h);
    if (h < kAboveTable) continue;
    ++above, h_lo = std::min(h_lo, h), h_hi = std::max(h_hi, h);
    histogram.Add(h);
  }
  g.points = above;
  if (g.points < rules.min_points) {
    g.why_not = fmt::format("{} valid depth points above the table (at least {} needed)", g.points, rules.min_points);
    return g;
  }
  if (histogram.overflow()) histogram = HeightHistogram(g.heights, h_lo, h_hi, kAboveTable);
  const double object_top = histogram.Quantile(0.99);
  g.low_height_m = histogram.Quantile(0.05);
  const double keep_from = rule == GraspRuleKind::kHandle ? kAboveTable : object_top - rules.band_m;
  Points all;
  std::vector<size_t> object_band;
  // Written for every pixel and kept by advancing the index or not: band and non-band
  // pixels interleave unpredictably, and a branch per pixel cost more than the arithmetic.
  all.p.resize(count + 1), all.h.resize(count + 1), all.uv.resize(count + 1), all.pixel.resize(count + 1);
  object_band.resize(count + 1);
  size_t kept = 0, in_band = 0;
  const double band_from = object_top - rules.band_m;
  for (size_t i = 0; i < count; ++i) {
    const cv::Point& px = region.pixels[i];
    const float z = depth.at<float>(px.y, px.x);
    const Vector2d ray = rays.Ray(px.x, px.y);
    const Vector3d p(ray.x() * z, ray.y() * z, z);
    const double h = table.Height(p);
    all.p[kept] = p, all.h[kept] = h, all.uv[kept] = basis.Of(p), all.pixel[kept] = px;
    const bool keep = z > 0 && h >= keep_from;
    object_band[in_band] = kept;
    in_band += keep && h >= band_from;
    kept += keep;
  }
  all.p.resize(kept), all.h.resize(kept), all.uv.resize(kept), all.pixel.resize(kept);
  object_band.resize(in_band);
  const double pixel_m = all.p[0].z() / rays.camera().fx;  // about one pixel's footprint
  auto band_of = [&](const std::vector<size_t>& from, double top) {
    std::vector<size_t> band;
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
  std::vector<size_t> band = object_band;
  // The rule's face: the object's own, or (a handle) found again in the handle's part.
  Face handle_face;
  Face& face = rule == GraspRuleKind::kHandle ? handle_face : object_face;
  std::vector<size_t> handle_part;  // the handle's outer quarter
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
    std::vector<size_t> outside;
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
    std::vector<size_t>& quarter = handle_part;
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
  const std::vector<size_t>& surface = ring ? band : face.points;
  g.surface_points = static_cast<int>(surface.size());
  // Normal and curvature from the face's interior (no wall, no edge); a rim's from its ring.
  const PcaResult pca = PcaNormal(all.p, ring ? band : face.sample);
  g.normal = pca.valid ? pca.normal : table.up;
  g.curvature = pca.curvature;
  double mean_z = 0, spread = 0;
  const std::vector<size_t>& depth_points = ring ? surface : face.sample;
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
      std::vector<size_t> near;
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
      std::vector<size_t> patch;
      for (size_t i : near)
        if (std::abs(face.minor.dot(all.uv[i] - centre)) <= reach) patch.push_back(i);
      const PcaResult local = PcaNormal(all.p, patch);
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
  for (size_t i = 0; i < count && handle_part.empty(); ++i) {
    if (!(g.heights[i] >= kAboveTable)) continue;
    const cv::Point& px = region.pixels[i];
    const double z = depth.at<float>(px.y, px.x);
    const Vector2d ray = rays.Ray(px.x, px.y);
    const Vector3d p(ray.x() * z, ray.y() * z, z);
    if (rule == GraspRuleKind::kRim && (basis.Of(p) - grasp_uv).norm() >= 0.01) continue;
    const double a = g.closing.dot(p);
    narrow = std::min(narrow, a), wide = std::max(wide, a);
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
