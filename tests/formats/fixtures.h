// SPDX-License-Identifier: MIT
// Datasets and comparisons the formats tests share.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/dataset.h"

namespace graspkit::testing {

// Three samples (a.png 64x48 with every geometry kind, every flag and attributes; b.png
// with no objects; c.jpg 40x30 with a fractional box), splits train/val/test, and their
// images written under `dir`/images. Attribute values are strings so that XML formats
// can hold them exactly.
Dataset MakeEveryKindDataset(const std::filesystem::path& dir);

// Expects `actual` (read back) to hold what `expected` holds: samples matched in order
// by image stem, sizes, splits, objects by class name, geometry to `tolerance`, flags,
// ids, scores, and attributes other than formats' private hints ("labelme:...").
void ExpectSameDataset(const Dataset& expected, const Dataset& actual, double tolerance = 1e-9);

// Geometry equality to `tolerance` (masks exactly); a gtest failure message when not.
::testing::AssertionResult SameGeometry(const Geometry& a, const Geometry& b, double tolerance);

}  // namespace graspkit::testing
