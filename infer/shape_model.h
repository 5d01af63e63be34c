// SPDX-License-Identifier: MIT
// The part every IoU model shares (private to infer/): one precomputed shape per truth
// and per detection, each with its own `area`, and the truths' area-range areas and
// crowd flags.
#pragma once

#include <utility>
#include <vector>

#include <tbb/parallel_for.h>

#include "infer/iou_model.h"

namespace graspkit::infer {

// make(const EvalObject&) -> Shape for every object, in parallel.
template <typename Shape, typename Make>
std::vector<Shape> BuildShapes(const std::vector<EvalObject>& objects, Make make) {
  std::vector<Shape> shapes(objects.size());
  tbb::parallel_for(size_t(0), objects.size(), [&](size_t i) { shapes[i] = make(objects[i]); });
  return shapes;
}

template <typename Shape>
class ShapeIouModel : public IouModel {
 public:
  ShapeIouModel(const EvalSet& set, std::vector<Shape> truths, std::vector<Shape> detections)
      : truths_(std::move(truths)), detections_(std::move(detections)) {
    truth_area_.reserve(truths_.size());
    crowd_.reserve(truths_.size());
    for (size_t g = 0; g < truths_.size(); ++g) {
      const Object& o = *set.truths[g].object;
      truth_area_.push_back(o.area ? *o.area : truths_[g].area);
      crowd_.push_back(o.iscrowd);
    }
    if (set.detection_area_from_box) {
      box_area_.reserve(set.detections.size());
      for (const EvalObject& d : set.detections) box_area_.push_back(d.box.Width() * d.box.Height());
    }
  }
  double TruthArea(int truth) const override { return truth_area_[truth]; }
  double DetectionArea(int detection) const override {
    return box_area_.empty() ? detections_[detection].area : box_area_[detection];
  }

 protected:
  std::vector<Shape> truths_, detections_;
  std::vector<double> truth_area_;
  std::vector<double> box_area_;  // the detections' box areas, when the set says they count
  std::vector<char> crowd_;
};

}  // namespace graspkit::infer
