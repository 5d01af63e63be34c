// SPDX-License-Identifier: MIT
// Transforms by configuration name.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "augment/transform.h"

namespace graspkit::augment {

// A transform of `type` with its default parameters; nullptr for an unknown type.
std::unique_ptr<Transform> MakeTransform(const std::string& type);
// Every type name, geometric first, then photometric, then composition.
std::vector<std::string> TransformTypes();

// Each family's entries, defined beside its classes.
using TransformFactory = std::function<std::unique_ptr<Transform>()>;
using TransformTable = std::vector<std::pair<std::string, TransformFactory>>;
template <typename T, typename... Args>
TransformFactory FactoryOf(Args... args) {
  return [=] { return std::unique_ptr<Transform>(new T(args...)); };
}
TransformTable GeometricTransforms();
TransformTable PhotometricTransforms();
TransformTable CompositionTransforms();

}  // namespace graspkit::augment
