// SPDX-License-Identifier: MIT
#include "augment/transform.h"

#include <algorithm>

#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::augment {

namespace {

std::vector<Point> OutlinePoints(const Geometry& geometry) {
  switch (KindOf(geometry)) {
    case GeometryKind::kBox: { const auto c = Corners(std::get<Box>(geometry)); return {c.begin(), c.end()}; }
    case GeometryKind::kRotatedBox: { const auto c = Corners(std::get<RotatedBox>(geometry)); return {c.begin(), c.end()}; }
    case GeometryKind::kPolygon: return AllPoints(std::get<Polygon>(geometry));
    case GeometryKind::kMask: { const auto c = Corners(rle::BoundingBox(std::get<Mask>(geometry))); return {c.begin(), c.end()}; }
    case GeometryKind::kCircle: return AllPoints(PolygonOf(std::get<Circle>(geometry), 16));
    default: return {};  // lines, points and grasps have no area to keep
  }
}

}  // namespace

PlanContext::PlanContext(cv::Size source_size, const std::vector<Object>& objects, Report& report)
    : size_(source_size), objects_(objects), report_(report) {
  plan_.source_size = source_size;
}

void PlanContext::Add(GeometricStep step) {
  if (have_outlines_) {
    for (ConvexRegion& outline : outlines_)
      if (!outline.empty()) outline = Intersect(MapRegion(step.dst_from_src, outline), CanvasRegion(step.size));
  }
  size_ = step.size;
  plan_.steps.push_back(std::move(step));
}

void PlanContext::Add(PhotometricStep step) { plan_.steps.push_back(std::move(step)); }

void PlanContext::EnsureOutlines() {
  if (have_outlines_) return;
  have_outlines_ = true;
  cv::Size size = plan_.source_size;
  for (const Object& object : objects_) {
    ConvexRegion outline = ConvexHull(OutlinePoints(object.geometry));
    if (outline.size() >= 3) outline = Intersect(outline, CanvasRegion(size));
    else outline.clear();
    outlines_.push_back(std::move(outline));
  }
  for (const Step& step : plan_.steps) {
    if (const auto* g = std::get_if<GeometricStep>(&step)) {
      for (ConvexRegion& outline : outlines_)
        if (!outline.empty()) outline = Intersect(MapRegion(g->dst_from_src, outline), CanvasRegion(g->size));
    }
  }
}

double PlanContext::WorstVisibilityIn(const cv::Rect& window) {
  EnsureOutlines();
  const ConvexRegion rect = {{double(window.x), double(window.y)},
                             {double(window.x + window.width), double(window.y)},
                             {double(window.x + window.width), double(window.y + window.height)},
                             {double(window.x), double(window.y + window.height)}};
  double worst = 1.0;
  for (const ConvexRegion& outline : outlines_) {
    const double area = outline.empty() ? 0 : SignedArea(outline);
    if (area <= 0) continue;
    const ConvexRegion kept = Intersect(outline, rect);
    worst = std::min(worst, kept.empty() ? 0.0 : SignedArea(kept) / area);
  }
  return worst;
}

ParamList Transform::Params(bool in_one_of) const {
  ParamList list;
  auto* self = const_cast<Transform*>(this);  // the list points at the members; readers only read
  list.Number("p", &self->p, 0, 1, "probability that the transform is applied");
  if (in_one_of) list.Number("weight", &self->weight, 0, 1e9, "relative chance of being the one chosen");
  self->Describe(list);
  return list;
}

Status Transform::Validate(const std::string& where, bool in_one_of) const {
  GRASPKIT_RETURN_IF_ERROR(Params(in_one_of).Validate(where + "."));
  GRASPKIT_RETURN_IF_ERROR(Check(where));
  if (const auto* kids = children()) {
    for (size_t i = 0; i < kids->size(); ++i)
      GRASPKIT_RETURN_IF_ERROR((*kids)[i]->Validate(where + ".transforms[" + std::to_string(i) + "]", type() == "one_of"));
  }
  return {};
}

}  // namespace graspkit::augment
