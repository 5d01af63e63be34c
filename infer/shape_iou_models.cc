// SPDX-License-Identifier: MIT
// The mask and polygon IoU models of the COCO matcher.
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "core/geometry_ops.h"
#include "core/rle.h"
#include "infer/box_iou.h"
#include "infer/dota_poly_iou.h"
#include "infer/overlap.h"
#include "infer/shape_model.h"

namespace graspkit::infer {
namespace {

Xywh XywhOf(const Box& b) { return Xywh{b.x0, b.y0, b.Width(), b.Height()}; }

Mask MaskOf(const Geometry& g, int height, int width) {
  if (const Mask* m = std::get_if<Mask>(&g)) return *m;
  if (const Polygon* p = std::get_if<Polygon>(&g)) return rle::FromPolygon(*p, height, width);
  if (const Box* b = std::get_if<Box>(&g)) return rle::FromBox(*b, height, width);
  return rle::FromRing(OutlineOf(g), height, width);
}

struct RasterisedMask {
  Mask mask;
  Xywh box;  // the pixels' extent, as rleToBbox
  double area = 0;
};

RasterisedMask Rasterise(const EvalObject& o, const Sample& image) {
  RasterisedMask r;
  Geometry scratch;
  r.mask = MaskOf(GeometryOf(o, scratch), image.height, image.width);
  r.box = XywhOf(rle::BoundingBox(r.mask));
  r.area = rle::Area(r.mask);
  return r;
}

class MaskIouModel final : public ShapeIouModel<RasterisedMask> {
 public:
  using ShapeIouModel::ShapeIouModel;
  void Compute(std::span<const int> detections, std::span<const int> truths, double* out) const override {
    for (int d : detections) {
      const RasterisedMask& dm = detections_[d];
      for (int g : truths) {
        const RasterisedMask& gm = truths_[g];
        double& o = *out++;
        o = CocoBoxIou(dm.box, gm.box, /*crowd=*/false);  // rleIou's prefilter
        if (!(o > 0)) continue;
        if (dm.mask.height != gm.mask.height || dm.mask.width != gm.mask.width) {
          o = -1;
          continue;
        }
        const double inter = rle::IntersectionArea(dm.mask, gm.mask);
        const double uni = inter == 0 ? 1 : crowd_[g] ? dm.area : dm.area + gm.area - inter;
        o = inter / uni;
      }
    }
  }
};

struct Outline {
  std::vector<Point> ring;
  Box box;
  double area = 0;
};

Outline OutlineEntry(const EvalObject& o) {
  Outline out;
  Geometry scratch;
  out.ring = OutlineOf(GeometryOf(o, scratch));
  out.box = BoundingBox(out.ring);
  out.area = std::fabs(SignedArea(out.ring));
  return out;
}

class PolygonIouModel final : public ShapeIouModel<Outline> {
 public:
  using ShapeIouModel::ShapeIouModel;
  void Compute(std::span<const int> detections, std::span<const int> truths, double* out) const override {
    for (int d : detections) {
      const Outline& p = detections_[d];
      for (int g : truths) {
        const Outline& q = truths_[g];
        double& o = *out++;
        o = CocoBoxIou(XywhOf(p.box), XywhOf(q.box), false) > 0 ? DotaPolygonIou(q.ring, p.ring) : 0;
        if (std::isnan(o)) o = 0;
        // A crowd region: intersection over the detection's area (inter from the IoU).
        if (crowd_[g] && o > 0) o = o * (p.area + q.area) / (1 + o) / p.area;
      }
    }
  }
};

}  // namespace

Result<std::unique_ptr<IouModel>> MakeMaskIouModel(const EvalSet& set) {
  auto sized = [&](const EvalObject& o) -> Status {
    const Sample& s = *set.images[o.image];
    Geometry scratch;
    const Geometry& g = GeometryOf(o, scratch);
    if ((s.height <= 0 || s.width <= 0) && !std::holds_alternative<Mask>(g))
      return Fail(fmt::format("image '{}' has no size, needed to rasterise its {} for segm IoU", s.Stem(),
                              KindName(KindOf(g))));
    return {};
  };
  for (const EvalObject& o : set.truths) GRASPKIT_RETURN_IF_ERROR(sized(o));
  for (const EvalObject& o : set.detections) GRASPKIT_RETURN_IF_ERROR(sized(o));
  auto rasterise = [&](const EvalObject& o) { return Rasterise(o, *set.images[o.image]); };
  return std::unique_ptr<IouModel>(std::make_unique<MaskIouModel>(
      set, BuildShapes<RasterisedMask>(set.truths, rasterise), BuildShapes<RasterisedMask>(set.detections, rasterise)));
}

std::unique_ptr<IouModel> MakePolygonIouModel(const EvalSet& set) {
  return std::make_unique<PolygonIouModel>(set, BuildShapes<Outline>(set.truths, OutlineEntry),
                                           BuildShapes<Outline>(set.detections, OutlineEntry));
}

Result<std::unique_ptr<IouModel>> MakeIouModel(const EvalSet& set, IouType type, const std::vector<double>& sigmas) {
  switch (type) {
    case IouType::kKeypoints: return MakeOksIouModel(set, sigmas);
    case IouType::kBbox: return MakeBoxIouModel(set);
    case IouType::kSegm: return MakeMaskIouModel(set);
    case IouType::kRbox:
    case IouType::kPolygon: return MakePolygonIouModel(set);
  }
  return Fail("unknown IoU type");
}

}  // namespace graspkit::infer
