// SPDX-License-Identifier: MIT
// A composite scene built by pasting cutouts one after another: each paste lies on top of
// everything before it. Labels follow the pixels: every pasted object's label is the set
// of pixels it was pasted on (augment/warp.h maps its polygon exactly, or its mask by
// nearest neighbour), later reduced to what later pastes leave visible.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "augment/composite_blend.h"
#include "augment/composite_config.h"
#include "augment/cutout.h"
#include "augment/projective.h"
#include "augment/stacking.h"
#include "core/dataset.h"
#include "core/report.h"

namespace graspkit::augment {

// Where a cutout would land: its labels and pixels on the canvas, before any covering.
struct Placement {
  const Cutout* cutout = nullptr;
  Homography canvas_from_cutout = Identity();
  Object label;          // the cutout's labels mapped onto the canvas and clipped to it
  Mask pixels;           // the canvas pixels it covers
  cv::Rect extent;       // of `pixels`
  double canvas_px = 0;  // pixels on the canvas
  double area_px = 0;    // pixels including those off the canvas
  bool empty() const { return canvas_px <= 0; }
};

struct SceneLabels {
  double min_visible_fraction = 0.2;
  OccludedPolicy occluded = OccludedPolicy::kDrop;
  LabelGeometry geometry = LabelGeometry::kKeep;
};

struct Scene {
  cv::Mat image;
  std::vector<Object> objects;  // written labels, in paste order (dropped ones left out)
  StackingGraph graph;
};

class SceneStack {
 public:
  // `background` is copied; BGR 8-bit.
  SceneStack(const cv::Mat& background, EdgeOptions edge);

  cv::Size size() const { return canvas_.size(); }

  // Where `cutout` lands when mapped by `canvas_from_cutout` (cutout frame to canvas).
  Placement Place(const Cutout& cutout, const Homography& canvas_from_cutout, Report& report) const;
  // The largest overlap of `candidate` with an object already pasted: shared pixels over
  // the smaller of the two objects' canvas pixels; 0 when none.
  double MaxOverlap(const Placement& candidate) const;

  // Pastes `placement` on top, taking its colours from `colours` (the cutout's image or a
  // jittered copy of it).
  void Paste(Placement placement, const cv::Mat& colours);

  const std::vector<Placement>& pasted() const { return pasted_; }

  // The image and each object's labels reduced to its visible part: an object nothing
  // covers keeps its mapped labels; a covered one becomes its visible pixels (a mask,
  // or their outline with LabelGeometry::kPolygon). Fully covered objects are dropped;
  // those below min_visible_fraction are dropped or marked occluded. Counted in `report`.
  // The stack gives its image away: call it once, last.
  Scene Finish(const SceneLabels& rules, Report& report);

 private:
  cv::Mat canvas_;
  cv::Mat owner_;  // CV_8U: 0 = background, k + 1 = pasted object k shows here
  EdgeOptions edge_;
  std::vector<Placement> pasted_;
  std::vector<StackEdge> edges_;
};

}  // namespace graspkit::augment
