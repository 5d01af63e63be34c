// SPDX-License-Identifier: MIT
#include "augment/registry.h"

namespace graspkit::augment {

namespace {

const TransformTable& All() {
  static const TransformTable table = [] {
    TransformTable all = GeometricTransforms();
    for (auto& entry : PhotometricTransforms()) all.push_back(std::move(entry));
    for (auto& entry : CompositionTransforms()) all.push_back(std::move(entry));
    return all;
  }();
  return table;
}

}  // namespace

std::unique_ptr<Transform> MakeTransform(const std::string& type) {
  for (const auto& [name, make] : All())
    if (name == type) return make();
  return nullptr;
}

std::vector<std::string> TransformTypes() {
  std::vector<std::string> names;
  for (const auto& entry : All()) names.push_back(entry.first);
  return names;
}

}  // namespace graspkit::augment
