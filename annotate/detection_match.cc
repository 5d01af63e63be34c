// SPDX-License-Identifier: MIT
#include "annotate/detection_match.h"

#include <algorithm>
#include <numeric>
#include <optional>

#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::annotate {
namespace {

double BoxIou(const Box& a, const Box& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const double h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  if (w <= 0 || h <= 0) return 0;
  const double inter = w * h;
  const double uni = a.Area() + b.Area() - inter;
  return uni > 0 ? inter / uni : 0;
}

// The geometry as a mask of the image size; nullopt for kinds without area.
std::optional<Mask> MaskOf(const Geometry& g, int width, int height) {
  switch (KindOf(g)) {
    case GeometryKind::kBox: return rle::FromBox(std::get<Box>(g), height, width);
    case GeometryKind::kRotatedBox: return rle::FromPolygon(PolygonOf(std::get<RotatedBox>(g)), height, width);
    case GeometryKind::kPolygon: return rle::FromPolygon(std::get<Polygon>(g), height, width);
    case GeometryKind::kMask: {
      const Mask& m = std::get<Mask>(g);
      if (m.width == width && m.height == height) return m;
      return rle::FromBox(rle::BoundingBox(m), height, width);
    }
    case GeometryKind::kCircle: return rle::FromPolygon(PolygonOf(std::get<Circle>(g), 64), height, width);
    case GeometryKind::kGrasp: {
      const auto c = Corners(std::get<Grasp>(g));
      return rle::FromPolygon(Polygon{{{c.begin(), c.end()}}}, height, width);
    }
    case GeometryKind::kPolyline:
    case GeometryKind::kPointSet: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

double GeometryIou(const Geometry& a, const Geometry& b, int width, int height) {
  if (KindOf(a) == GeometryKind::kBox && KindOf(b) == GeometryKind::kBox)
    return BoxIou(std::get<Box>(a), std::get<Box>(b));
  if (width > 0 && height > 0) {
    const std::optional<Mask> ma = MaskOf(a, width, height), mb = MaskOf(b, width, height);
    if (ma && mb) {
      const double inter = rle::IntersectionArea(*ma, *mb);
      const double uni = rle::Area(*ma) + rle::Area(*mb) - inter;
      return uni > 0 ? inter / uni : 0;
    }
  }
  return BoxIou(BoundingBox(a), BoundingBox(b));
}

DetectionMatch MatchDetections(const std::vector<Object>& truth, const std::vector<Object>& detections,
                               double iou_threshold, int width, int height) {
  DetectionMatch match;
  match.truth_of_detection.assign(detections.size(), -1);
  match.detection_of_truth.assign(truth.size(), -1);
  match.iou_of_detection.assign(detections.size(), 0);
  std::vector<size_t> order(detections.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return detections[a].score.value_or(0) > detections[b].score.value_or(0);
  });
  for (size_t d : order) {
    int best = -1;
    for (size_t t = 0; t < truth.size(); ++t) {
      if (match.detection_of_truth[t] >= 0 || truth[t].category_id != detections[d].category_id) continue;
      const double iou = GeometryIou(truth[t].geometry, detections[d].geometry, width, height);
      if (iou >= iou_threshold && (best < 0 || iou > match.iou_of_detection[d])) {
        best = static_cast<int>(t);
        match.iou_of_detection[d] = iou;
      }
    }
    if (best >= 0) {
      match.truth_of_detection[d] = best;
      match.detection_of_truth[best] = static_cast<int>(d);
    } else {
      match.iou_of_detection[d] = 0;
    }
  }
  return match;
}

}  // namespace graspkit::annotate
