// SPDX-License-Identifier: MIT
#include "augment/pipeline.h"

#include <algorithm>

#include <fmt/format.h>

#include "augment/fuse.h"
#include "core/geometry_ops.h"

namespace graspkit::augment {

namespace {

struct Tracked {
  Object object;
  double visibility = 1.0;
};

bool HasArea(GeometryKind kind) {
  return kind == GeometryKind::kBox || kind == GeometryKind::kRotatedBox || kind == GeometryKind::kPolygon ||
         kind == GeometryKind::kMask || kind == GeometryKind::kCircle;
}

double ShorterSide(const Geometry& geometry) {
  if (const auto* r = std::get_if<RotatedBox>(&geometry)) return std::min(r->w, r->h);
  const Box box = BoundingBox(geometry);
  return std::min(box.Width(), box.Height());
}

std::string BoxSource(const Object& object, BoxRule rule) {
  const GeometryKind kind = KindOf(object.geometry);
  if (kind == GeometryKind::kBox)
    return rule == BoxRule::kCorners ? "boxes mapped by their four corners" : "boxes mapped by their inscribed ellipse";
  return fmt::format("boxes re-derived from the object's {}", KindName(kind));
}

}  // namespace

ParamList ConfigParams(const PipelineConfig& config) {
  auto& c = const_cast<PipelineConfig&>(config);  // the list points at the fields; readers only read
  ParamList list;
  list.Unsigned("seed", &c.seed, "global seed of the per-image random streams");
  list.Integer("copies", &c.copies, 0, 10000, "augmented outputs per input image");
  list.Flag("keep_original", &c.keep_original, "also write every input image unchanged");
  list.Number("min_visibility", &c.min_visibility, 0, 1, "objects keeping less of their area are dropped");
  list.Number("min_size", &c.min_size_px, 0, 1e6, "objects whose box's shorter side ends below this (pixels) are dropped");
  list.Enum("box_rule", &c.box_rule, {{"corners", BoxRule::kCorners}, {"ellipse", BoxRule::kEllipse}},
            "how plain boxes follow rotations: enclose the corners or the inscribed ellipse");
  list.Integer("jpeg_quality", &c.jpeg_quality, 1, 100, "quality of JPEG outputs");
  return list;
}

Status PipelineConfig::Validate() const {
  GRASPKIT_RETURN_IF_ERROR(ConfigParams(*this).Validate(""));
  if (copies == 0 && !keep_original) return FailAt("copies", "must be at least 1 unless keep_original is true, got 0");
  for (size_t i = 0; i < transforms.size(); ++i)
    GRASPKIT_RETURN_IF_ERROR(transforms[i]->Validate("transforms[" + std::to_string(i) + "]"));
  return {};
}

Result<Pipeline> Pipeline::Create(PipelineConfig config) {
  GRASPKIT_RETURN_IF_ERROR(config.Validate());
  return Pipeline(std::move(config));
}

Plan Pipeline::Draw(cv::Size size, const std::vector<Object>& objects, RandomStream& rng, Report& report) const {
  PlanContext context(size, objects, report);
  for (const auto& transform : config_.transforms) transform->MaybeDraw(rng, context);
  return context.Finish();
}

Augmented Pipeline::Run(const Plan& plan, const cv::Mat& image, const std::vector<Object>& objects, Report& report) const {
  GRASPKIT_CHECK(!image.empty(), "an image to augment");
  GRASPKIT_CHECK(image.size() == plan.source_size, "the plan drawn for this image's size");
  Augmented out;
  out.image = image;
  bool owned = false;  // out.image still shares the caller's pixels
  std::vector<Tracked> alive;
  for (const Object& o : objects) alive.push_back({o, 1.0});
  const ObjectWarpOptions warp_options{config_.box_rule};
  bool moved = false;

  FusedWarp group(image.size());
  auto flush = [&] {
    if (group.empty()) return;
    out.image = group.Apply(out.image);
    owned = true;
    moved = true;
    std::vector<Tracked> kept;
    for (Tracked& t : alive) {
      WarpedObject w = WarpObject(t.object, group.warp(), warp_options, report);
      const double visibility = t.visibility * w.visibility;
      if (w.visibility <= 0 || visibility < config_.min_visibility) {
        report.Count(w.visibility <= 0 ? "objects dropped (left the image)" : "objects dropped (visibility below min_visibility)");
        continue;
      }
      kept.push_back({std::move(w.object), visibility});
    }
    alive = std::move(kept);
    group = FusedWarp(group.size());
  };

  for (const Step& step : plan.steps) {
    if (const auto* g = std::get_if<GeometricStep>(&step)) {
      if (!group.TryAdd(*g)) {
        flush();
        group.TryAdd(*g);
      }
    } else {
      flush();
      if (!owned) out.image = out.image.clone(), owned = true;
      std::get<PhotometricStep>(step).apply(out.image);
    }
    std::visit([&](const auto& s) { out.applied.push_back(s.what); }, step);
  }
  flush();

  for (Tracked& t : alive) {
    if (HasArea(KindOf(t.object.geometry)) && ShorterSide(t.object.geometry) < config_.min_size_px) {
      report.Count("objects dropped (smaller than min_size)");
      continue;
    }
    if (t.visibility < 1 - 1e-9) {
      t.object.truncated = true;
      report.Count("objects cut by the image border (marked truncated)");
    }
    if (moved) report.Count(BoxSource(t.object, config_.box_rule));
    out.objects.push_back(std::move(t.object));
  }
  return out;
}

Augmented Pipeline::Apply(const cv::Mat& image, const std::vector<Object>& objects, RandomStream& rng, Report& report) const {
  return Run(Draw(image.size(), objects, rng, report), image, objects, report);
}

}  // namespace graspkit::augment
