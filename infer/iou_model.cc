// SPDX-License-Identifier: MIT
#include "infer/iou_model.h"

namespace graspkit::infer {

const char* IouTypeName(IouType type) {
  switch (type) {
    case IouType::kBbox: return "bbox";
    case IouType::kSegm: return "segm";
    case IouType::kRbox: return "rbox";
    case IouType::kPolygon: return "polygon";
    case IouType::kKeypoints: return "keypoints";
  }
  return "unknown";
}

}  // namespace graspkit::infer
