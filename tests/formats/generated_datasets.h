// SPDX-License-Identifier: MIT
// Generated datasets for the formats' round-trip tests: every geometry kind and flag.
#pragma once

#include <ostream>

#include "core/dataset.h"

namespace graspkit::testing {

// Three samples (one without objects), sparse category ids 3/7/12, and objects of every
// geometry kind (boxes, a two-ring polygon, crowd and plain masks, a rotated box, a circle,
// a polyline, a point set, a grasp) with every flag, ids, keypoints, object grasps, a score
// and attributes set somewhere. Coordinates are not round decimals, so that a writer that
// loses precision is caught.
Dataset FormatsTestDataset();

// Expects `actual` to equal `expected` field by field (root, categories, samples, objects,
// attributes), naming the sample and object that differ.
void ExpectSameDataset(const Dataset& actual, const Dataset& expected);

}  // namespace graspkit::testing

namespace graspkit {
// gtest printers (found by ADL), so that a failed comparison shows the values.
void PrintTo(const Geometry& geometry, std::ostream* os);
void PrintTo(const Object& object, std::ostream* os);
}  // namespace graspkit
