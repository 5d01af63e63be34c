// SPDX-License-Identifier: MIT
#include "infer/overlap.h"

#include <cmath>

#include "core/geometry_ops.h"
#include "infer/box_iou.h"
#include "infer/dota_poly_iou.h"

namespace graspkit::infer {
namespace {

template <size_t N>
std::vector<Point> ToVector(const std::array<Point, N>& corners) {
  return std::vector<Point>(corners.begin(), corners.end());
}

}  // namespace

std::vector<Point> OutlineOf(const Geometry& geometry) {
  if (const Polygon* p = std::get_if<Polygon>(&geometry); p && !p->rings.empty()) return p->rings.front();
  if (const RotatedBox* r = std::get_if<RotatedBox>(&geometry)) return ToVector(Corners(*r));
  if (const Grasp* g = std::get_if<Grasp>(&geometry)) return ToVector(Corners(*g));
  return ToVector(Corners(EnclosingBox(geometry)));
}

Box EnclosingBox(const Geometry& geometry) {
  if (const Box* b = std::get_if<Box>(&geometry)) return *b;
  return BoundingBox(geometry);
}

double PairIou(const Geometry& a, const Geometry& b, IouType type) {
  if (type == IouType::kBbox) {
    const Box x = EnclosingBox(a), y = EnclosingBox(b);
    return CocoBoxIou(Xywh{x.x0, x.y0, x.Width(), x.Height()}, Xywh{y.x0, y.y0, y.Width(), y.Height()},
                      /*crowd=*/false);
  }
  const std::vector<Point> p = OutlineOf(a), q = OutlineOf(b);
  if (!(DotaBoxPrefilterIou(BoundingBox(p), BoundingBox(q)) > 0)) return 0;
  const double iou = DotaPolygonIou(p, q);
  return std::isnan(iou) ? 0.0 : iou;  // two empty outlines
}

}  // namespace graspkit::infer
