// SPDX-License-Identifier: MIT
#include "depth/grasp_estimate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <opencv2/core/hal/intrin.hpp>

#include "depth/height_histogram.h"
#include "depth/normals.h"
#include "depth/object_points.h"
#include "depth/outline_fits.h"
#include "depth/upper_face.h"

namespace graspkit::depth {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// The q-quantile of `values` (nearest rank).
double Quantile(std::vector<double> values, double q) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * static_cast<double>(values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

double NormaliseHalfTurn(double angle) {  // to [-pi/2, pi/2)
  angle = std::fmod(angle + M_PI / 2, M_PI);
  if (angle < 0) angle += M_PI;
  return angle - M_PI / 2;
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
