// SPDX-License-Identifier: MIT
// The mask and polygon IoU models of the COCO matcher.
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/geometry_ops.h"
#include "core/rle.h"
#include "infer/box_iou.h"
#include "infer/dota_poly_iou.h"
#include "infer/iou_model.h"
#include "infer/overlap.h"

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
  r.mask = MaskOf(*o.geometry, image.height, image.width);
  r.box = XywhOf(rle::BoundingBox(r.mask));
  r.area = rle::Area(r.mask);
  return r;
}

class MaskIouModel final : public IouModel {
 public:
  MaskIouModel(const EvalSet& set, std::vector<RasterisedMask> truths, std::vector<RasterisedMask> detections)
      : truths_(std::move(truths)), detections_(std::move(detections)) {
    for (size_t g = 0; g < truths_.size(); ++g) {
      const Object& o = *set.truths[g].object;
      truth_area_.push_back(o.area ? *o.area : truths_[g].area);
      crowd_.push_back(o.iscrowd);
    }
  }
  double TruthArea(int truth) const override { return truth_area_[truth]; }
  double DetectionArea(int detection) const override { return detections_[detection].area; }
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

 private:
  std::vector<RasterisedMask> truths_, detections_;
  std::vector<double> truth_area_;
  std::vector<char> crowd_;
};

struct Outline {
  std::vector<Point> ring;
  Box box;
  double area = 0;
};

Outline OutlineEntry(const EvalObject& o) {
  Outline out;
  out.ring = OutlineOf(*o.geometry);
  out.box = BoundingBox(out.ring);
  out.area = std::fabs(SignedArea(out.ring));
  return out;
}

class PolygonIouModel final : public IouModel {
 public:
  explicit PolygonIouModel(const EvalSet& set) {
    truths_.resize(set.truths.size());
    detections_.resize(set.detections.size());
    tbb::parallel_for(size_t(0), truths_.size(), [&](size_t i) { truths_[i] = OutlineEntry(set.truths[i]); });
    tbb::parallel_for(size_t(0), detections_.size(), [&](size_t i) { detections_[i] = OutlineEntry(set.detections[i]); });
    for (size_t g = 0; g < truths_.size(); ++g) {
      const Object& o = *set.truths[g].object;
      truth_area_.push_back(o.area ? *o.area : truths_[g].area);
      crowd_.push_back(o.iscrowd);
    }
  }
  double TruthArea(int truth) const override { return truth_area_[truth]; }
  double DetectionArea(int detection) const override { return detections_[detection].area; }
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

 private:
  std::vector<Outline> truths_, detections_;
  std::vector<double> truth_area_;
  std::vector<char> crowd_;
};

}  // namespace

Result<std::unique_ptr<IouModel>> MakeMaskIouModel(const EvalSet& set) {
  auto sized = [&](const EvalObject& o) -> Status {
    const Sample& s = *set.images[o.image];
    if ((s.height <= 0 || s.width <= 0) && !std::holds_alternative<Mask>(*o.geometry))
      return Fail(fmt::format("image '{}' has no size, needed to rasterise its {} for segm IoU", s.Stem(),
                              KindName(KindOf(*o.geometry))));
    return {};
  };
  for (const EvalObject& o : set.truths) GRASPKIT_RETURN_IF_ERROR(sized(o));
  for (const EvalObject& o : set.detections) GRASPKIT_RETURN_IF_ERROR(sized(o));
  std::vector<RasterisedMask> truths(set.truths.size()), detections(set.detections.size());
  tbb::parallel_for(size_t(0), truths.size(),
                    [&](size_t i) { truths[i] = Rasterise(set.truths[i], *set.images[set.truths[i].image]); });
  tbb::parallel_for(size_t(0), detections.size(), [&](size_t i) {
    detections[i] = Rasterise(set.detections[i], *set.images[set.detections[i].image]);
  });
  return std::unique_ptr<IouModel>(std::make_unique<MaskIouModel>(set, std::move(truths), std::move(detections)));
}

std::unique_ptr<IouModel> MakePolygonIouModel(const EvalSet& set) { return std::make_unique<PolygonIouModel>(set); }

Result<std::unique_ptr<IouModel>> MakeIouModel(const EvalSet& set, IouType type) {
  switch (type) {
    case IouType::kBbox: return MakeBoxIouModel(set);
    case IouType::kSegm: return MakeMaskIouModel(set);
    case IouType::kRbox:
    case IouType::kPolygon: return MakePolygonIouModel(set);
  }
  return Fail("unknown IoU type");
}

}  // namespace graspkit::infer
