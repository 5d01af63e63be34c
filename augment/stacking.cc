// SPDX-License-Identifier: MIT
#include "augment/stacking.h"

namespace graspkit::augment {

const char* StackStatusName(StackStatus status) {
  switch (status) {
    case StackStatus::kKept: return "kept";
    case StackStatus::kOccluded: return "occluded";
    case StackStatus::kDropped: return "dropped";
  }
  return "unknown";
}

std::vector<int> StackingGraph::PickOrder() const {
  const int n = static_cast<int>(objects.size());
  std::vector<int> above(n, 0);  // objects still lying on each
  for (const StackEdge& e : edges) ++above[e.bottom];
  std::vector<bool> taken(n, false);
  std::vector<int> order;
  while (static_cast<int>(order.size()) < n) {
    int next = -1;
    for (int i = n - 1; i >= 0; --i) {
      if (taken[i] || above[i] > 0) continue;
      if (next < 0 || objects[i].visible_fraction > objects[next].visible_fraction) next = i;
    }
    // Edges always point down the paste order, so a free object always exists.
    taken[next] = true;
    order.push_back(next);
    for (const StackEdge& e : edges)
      if (e.top == next) --above[e.bottom];
  }
  return order;
}

nlohmann::ordered_json StackingGraph::ToJson() const {
  nlohmann::ordered_json j;
  j["objects"] = nlohmann::ordered_json::array();
  for (const StackedObject& o : objects) {
    nlohmann::ordered_json item;
    item["id"] = o.id;
    item["class"] = o.class_name;
    item["source"] = o.source;
    item["area_px"] = o.area_px;
    item["visible_px"] = o.visible_px;
    item["visible_fraction"] = o.visible_fraction;
    item["truncated"] = o.truncated;
    item["status"] = StackStatusName(o.status);
    item["label_index"] = o.label_index >= 0 ? nlohmann::ordered_json(o.label_index) : nlohmann::ordered_json(nullptr);
    j["objects"].push_back(std::move(item));
  }
  j["on_top_of"] = nlohmann::ordered_json::array();
  for (const StackEdge& e : edges) j["on_top_of"].push_back({{"top", e.top}, {"bottom", e.bottom}, {"pixels", e.pixels}});
  j["pick_order"] = PickOrder();
  return j;
}

}  // namespace graspkit::augment
