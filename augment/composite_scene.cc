// SPDX-License-Identifier: MIT
#include "augment/composite_scene.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "augment/mask_warp.h"
#include "augment/warp.h"
#include "core/geometry_ops.h"
#include "core/rle.h"

namespace graspkit::augment {

namespace {

cv::Rect PixelRect(const Box& box) {
  return {static_cast<int>(box.x0), static_cast<int>(box.y0), static_cast<int>(box.Width()), static_cast<int>(box.Height())};
}

bool Shows(const cv::Mat& visible, cv::Rect extent, Point p) {
  const cv::Point pixel(static_cast<int>(std::floor(p.x)) - extent.x, static_cast<int>(std::floor(p.y)) - extent.y);
  return pixel.x >= 0 && pixel.y >= 0 && pixel.x < visible.cols && pixel.y < visible.rows && visible.at<uint8_t>(pixel);
}

// Grasps whose centre is covered are dropped; covered keypoints become hidden (COCO 1).
void HideCovered(Object& object, const cv::Mat& visible, cv::Rect extent, Report& report) {
  std::vector<Grasp> kept;
  for (const Grasp& g : object.grasps) {
    if (Shows(visible, extent, {g.cx, g.cy})) {
      kept.push_back(g);
    } else {
      report.Count("grasps dropped (centre covered by a later object)");
    }
  }
  object.grasps = std::move(kept);
  if (!object.keypoints) return;
  PointSet& kp = *object.keypoints;
  for (size_t i = 0; i < kp.points.size() && i < kp.visibility.size(); ++i) {
    if (kp.visibility[i] == 2 && !Shows(visible, extent, kp.points[i])) {
      kp.visibility[i] = 1;
      report.Count("keypoints hidden (covered by a later object)");
    }
  }
}

}  // namespace

SceneStack::SceneStack(const cv::Mat& background, EdgeOptions edge)
    : canvas_(background.clone()), owner_(cv::Mat::zeros(background.size(), CV_8U)), edge_(edge) {
  GRASPKIT_CHECK(background.type() == CV_8UC3, "composite backgrounds are BGR 8-bit");
}

Placement SceneStack::Place(const Cutout& cutout, const Homography& canvas_from_cutout, Report& report) const {
  const Warp warp = Warp::Make(canvas_from_cutout, size());
  WarpedObject warped = WarpObject(cutout.object, warp, {}, report);
  Placement p;
  p.cutout = &cutout;
  p.canvas_from_cutout = canvas_from_cutout;
  p.label = std::move(warped.object);
  // A polygon's pixels are its pycocotools raster: exactly what its label rasterises to.
  if (const Polygon* polygon = std::get_if<Polygon>(&p.label.geometry)) {
    p.pixels = rle::FromPolygon(*polygon, canvas_.rows, canvas_.cols);
  } else {
    p.pixels = std::get<Mask>(p.label.geometry);
  }
  p.canvas_px = rle::Area(p.pixels);
  p.area_px = warped.visibility > 0 ? std::max(p.canvas_px, p.canvas_px / warped.visibility) : 0;
  p.extent = PixelRect(rle::BoundingBox(p.pixels));
  return p;
}

double SceneStack::MaxOverlap(const Placement& candidate) const {
  double worst = 0;
  for (const Placement& other : pasted_) {
    const double smaller = std::min(candidate.canvas_px, other.canvas_px);
    if (smaller <= 0 || (candidate.extent & other.extent).empty()) continue;
    worst = std::max(worst, rle::IntersectionArea(candidate.pixels, other.pixels) / smaller);
  }
  return worst;
}

void SceneStack::Paste(Placement placement, const cv::Mat& colours) {
  GRASPKIT_CHECK(pasted_.size() < 254, "a scene holds at most 254 objects");
  const int id = static_cast<int>(pasted_.size());
  if (!placement.empty()) {
    // The patch the blend works on: the object and the margin its blend reads. Poisson
    // blending solves over the whole patch, and a patch cut by the image border would
    // pin the object's cut edge to the scene: it gets a patch beyond the border, the
    // scene's edge pixels repeated there.
    const cv::Rect canvas(0, 0, canvas_.cols, canvas_.rows);
    const int margin = BlendMargin(edge_);
    cv::Rect patch = placement.extent + cv::Size(2 * margin, 2 * margin) - cv::Point(margin, margin);
    if (edge_.mode != EdgeMode::kPoisson) patch &= canvas;
    const cv::Rect inside = patch & canvas;
    const cv::Rect inside_patch = inside - patch.tl();
    const Warp local = Warp::Make(Translation(-patch.x, -patch.y) * placement.canvas_from_cutout, patch.size());
    const cv::Mat pixels = WarpImage(colours, local, Interpolation::kLinear, Border{BorderMode::kReplicate, {}});
    cv::Mat bits = cv::Mat::zeros(patch.size(), CV_8U);
    DecodeRegion(placement.pixels, inside).copyTo(bits(inside_patch));
    if (patch == inside) {
      cv::Mat dst = canvas_(patch);
      BlendInto(dst, pixels, bits, edge_);
    } else {
      cv::Mat dst;
      cv::copyMakeBorder(canvas_(inside), dst, inside_patch.y, patch.height - inside_patch.br().y, inside_patch.x,
                         patch.width - inside_patch.br().x, cv::BORDER_REPLICATE);
      // The object goes on beyond the border too, so it has no edge there to blend.
      const cv::Mat beyond = WarpImage(placement.cutout->mask, local, Interpolation::kNearest, Border{});
      BlendInto(dst, pixels, bits | beyond, edge_);
      dst(inside_patch).copyTo(canvas_(inside));
    }

    // What the new object lands on, pixel by pixel, then it owns those pixels.
    std::vector<double> under(pasted_.size() + 1, 0);
    const cv::Mat own_bits = bits(inside_patch);
    cv::Mat owner = owner_(inside);
    for (int y = 0; y < inside.height; ++y) {
      const uint8_t* b = own_bits.ptr<uint8_t>(y);
      uint8_t* o = owner.ptr<uint8_t>(y);
      for (int x = 0; x < inside.width; ++x) {
        if (!b[x]) continue;
        under[o[x]] += 1;
        o[x] = static_cast<uint8_t>(id + 1);
      }
    }
    for (size_t j = 1; j < under.size(); ++j)
      if (under[j] > 0) edges_.push_back({id, static_cast<int>(j) - 1, under[j]});
  }
  pasted_.push_back(std::move(placement));
}

Scene SceneStack::Finish(const SceneLabels& rules, Report& report) {
  Scene scene;
  scene.graph.edges = edges_;
  for (size_t k = 0; k < pasted_.size(); ++k) {
    const Placement& p = pasted_[k];
    StackedObject so;
    so.id = static_cast<int>(k);
    so.class_name = p.cutout->class_name;
    so.source = p.cutout->key;
    so.area_px = p.area_px;
    so.truncated = p.canvas_px < p.area_px - 0.5;
    cv::Mat visible;
    if (!p.empty()) {
      cv::compare(owner_(p.extent), static_cast<double>(k + 1), visible, cv::CMP_EQ);
      visible &= 1;
      so.visible_px = cv::countNonZero(visible);
    }
    so.visible_fraction = p.area_px > 0 ? so.visible_px / p.area_px : 0;
    if (so.visible_px == 0) {
      so.status = StackStatus::kDropped;
      report.Count(p.empty() ? "objects dropped (outside the image)" : "objects dropped (fully covered)");
    } else if (so.visible_fraction < rules.min_visible_fraction) {
      so.status = rules.occluded == OccludedPolicy::kDrop ? StackStatus::kDropped : StackStatus::kOccluded;
      report.Count(so.status == StackStatus::kDropped ? "objects dropped (visible fraction below min_visible_fraction)"
                                                      : "objects marked occluded (visible fraction below min_visible_fraction)");
    }
    if (so.status != StackStatus::kDropped) {
      Object label = p.label;
      const bool covered = so.visible_px < p.canvas_px;
      const Mask visible_mask = covered ? EncodePlaced(visible, p.extent.tl(), canvas_.rows, canvas_.cols) : p.pixels;
      const bool is_polygon = std::holds_alternative<Polygon>(label.geometry);
      if (covered) report.Count("objects partly covered (labels reduced to their visible part)");
      switch (rules.geometry) {
        case LabelGeometry::kKeep:
          if (covered) label.geometry = visible_mask;
          break;
        case LabelGeometry::kMask: label.geometry = visible_mask; break;
        case LabelGeometry::kPolygon:
          if (covered || !is_polygon) {
            label.geometry = rle::ToPolygon(visible_mask);
            report.Count("labels outlined from their visible pixels (polygon from mask)");
          }
          break;
      }
      if (covered) HideCovered(label, visible, p.extent, report);
      if (label.bbox) label.bbox = BoundingBox(label.geometry);
      if (label.area) label.area = Area(label.geometry);
      label.truncated = label.truncated || so.truncated;
      label.occluded = so.status == StackStatus::kOccluded;
      so.label_index = static_cast<int>(scene.objects.size());
      scene.objects.push_back(std::move(label));
    }
    scene.graph.objects.push_back(std::move(so));
  }
  scene.image = std::move(canvas_);
  return scene;
}

}  // namespace graspkit::augment
