// SPDX-License-Identifier: MIT
// The bbox IoU model of the COCO matcher.
#include <vector>

#include "infer/box_iou.h"
#include "infer/iou_model.h"

namespace graspkit::infer {
namespace {

Xywh XywhOf(const Box& b) { return Xywh{b.x0, b.y0, b.Width(), b.Height()}; }

class BoxIouModel final : public IouModel {
 public:
  explicit BoxIouModel(const EvalSet& set) {
    truths_.reserve(set.truths.size());
    for (const EvalObject& t : set.truths) {
      Xywh b = XywhOf(t.box);
      truths_.push_back(b);
      truth_area_.push_back(t.object->area ? *t.object->area : b.w * b.h);
      crowd_.push_back(t.object->iscrowd);
    }
    detections_.reserve(set.detections.size());
    for (const EvalObject& d : set.detections) detections_.push_back(XywhOf(d.box));
  }
  double TruthArea(int truth) const override { return truth_area_[truth]; }
  double DetectionArea(int detection) const override {
    const Xywh& b = detections_[detection];
    return b.w * b.h;
  }
  void Compute(std::span<const int> detections, std::span<const int> truths, double* out) const override {
    for (int d : detections)
      for (int g : truths) *out++ = CocoBoxIou(detections_[d], truths_[g], crowd_[g]);
  }

 private:
  std::vector<Xywh> truths_, detections_;
  std::vector<double> truth_area_;
  std::vector<char> crowd_;
};

}  // namespace

std::unique_ptr<IouModel> MakeBoxIouModel(const EvalSet& set) { return std::make_unique<BoxIouModel>(set); }

}  // namespace graspkit::infer
