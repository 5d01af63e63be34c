// SPDX-License-Identifier: MIT
// Which pasted object lies on which, and how much of each stays visible: the ground
// truth for a grasp order that takes the top object first. One graph per composite
// image, written as JSON beside its labels (docs/synthesis.md "Stacking graph").
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace graspkit::augment {

enum class StackStatus { kKept, kOccluded, kDropped };
const char* StackStatusName(StackStatus status);  // "kept", "occluded", "dropped"

struct StackedObject {
  int id = 0;            // paste order, 0 first (lowest)
  std::string class_name;
  std::string source;    // the cutout's key
  double area_px = 0;    // pixels the object covers as pasted, including any off the image
  double visible_px = 0; // its pixels on the image that no later object covers
  double visible_fraction = 0;  // visible_px / area_px
  bool truncated = false;       // cut by the image border
  StackStatus status = StackStatus::kKept;
  int label_index = -1;  // index among the image's written objects; -1 when dropped
};

// Object `top` was pasted directly over `pixels` pixels of object `bottom` (pixels that
// `bottom` showed at that moment), so `top` lies on `bottom`. Always top > bottom.
struct StackEdge {
  int top = 0;
  int bottom = 0;
  double pixels = 0;
};

struct StackingGraph {
  std::vector<StackedObject> objects;
  std::vector<StackEdge> edges;

  // Ids in an order that never takes an object while another lies on it; among the free
  // ones, the most visible first, then the last pasted.
  std::vector<int> PickOrder() const;
  nlohmann::ordered_json ToJson() const;
};

}  // namespace graspkit::augment
