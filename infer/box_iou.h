// SPDX-License-Identifier: MIT
// Box overlaps as the reference tools compute them.
#pragma once

#include <algorithm>

namespace graspkit::infer {

// An axis-aligned box as COCO writes it: corner and size.
struct Xywh {
  double x = 0, y = 0, w = 0, h = 0;
};

// pycocotools maskApi.c bbIou: no +1; for a crowd truth the union is the detection's area.
inline double CocoBoxIou(const Xywh& d, const Xywh& g, bool crowd) {
  double w = std::min(d.x + d.w, g.x + g.w) - std::max(d.x, g.x);
  if (w <= 0) return 0;
  double h = std::min(d.y + d.h, g.y + g.h) - std::max(d.y, g.y);
  if (h <= 0) return 0;
  double inter = w * h;
  double union_area = crowd ? d.w * d.h : d.w * d.h + g.w * g.h - inter;
  return inter / union_area;
}

}  // namespace graspkit::infer
