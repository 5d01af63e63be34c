// SPDX-License-Identifier: MIT
// The bbox IoU model of the COCO matcher.
#include "infer/box_iou.h"
#include "infer/shape_model.h"

namespace graspkit::infer {
namespace {

struct BoxShape {
  Xywh box;
  double area = 0;  // w * h, as loadRes sets it
};

BoxShape BoxShapeOf(const EvalObject& o) {
  const Box& b = o.box;
  return BoxShape{Xywh{b.x0, b.y0, b.Width(), b.Height()}, b.Width() * b.Height()};
}

class BoxIouModel final : public ShapeIouModel<BoxShape> {
 public:
  using ShapeIouModel::ShapeIouModel;
  void Compute(std::span<const int> detections, std::span<const int> truths, double* out) const override {
    for (int d : detections)
      for (int g : truths) *out++ = CocoBoxIou(detections_[d].box, truths_[g].box, crowd_[g]);
  }
};

}  // namespace

std::unique_ptr<IouModel> MakeBoxIouModel(const EvalSet& set) {
  return std::make_unique<BoxIouModel>(set, BuildShapes<BoxShape>(set.truths, BoxShapeOf),
                                       BuildShapes<BoxShape>(set.detections, BoxShapeOf));
}

}  // namespace graspkit::infer
