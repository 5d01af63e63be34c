// SPDX-License-Identifier: MIT
#include "core/geometry.h"

namespace graspkit {

const char* KindName(GeometryKind kind) {
  switch (kind) {
    case GeometryKind::kBox: return "box";
    case GeometryKind::kRotatedBox: return "rotated_box";
    case GeometryKind::kPolygon: return "polygon";
    case GeometryKind::kMask: return "mask";
    case GeometryKind::kPolyline: return "polyline";
    case GeometryKind::kPointSet: return "points";
    case GeometryKind::kCircle: return "circle";
    case GeometryKind::kGrasp: return "grasp";
  }
  return "unknown";
}

}  // namespace graspkit
