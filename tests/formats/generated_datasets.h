// SPDX-License-Identifier: MIT
// Generated datasets for the formats' round-trip tests: every geometry kind and flag.
#pragma once

#include <filesystem>
#include <ostream>

#include "core/dataset.h"

namespace graspkit::testing {

// Three samples (one without objects), sparse category ids 3/7/12, and objects of every
// geometry kind (boxes, a two-ring polygon, crowd and plain masks, a rotated box, a circle,
// a polyline, a point set, a grasp) with every flag, ids, keypoints, object grasps, a score
// and attributes set somewhere. Coordinates are not round decimals, so that a writer that
// loses precision is caught.
Dataset FormatsTestDataset();

// Writes a black image of each sample's size (3 channels) at root/image_path, so that
// formats that need images (sizes, copying) can be round-tripped; sets dataset.root.
void WriteTestImages(Dataset& dataset, const std::filesystem::path& root);

// The samples sorted by image path (readers of folder layouts list files in name order).
Dataset SortedByImagePath(Dataset dataset);

// Expects `actual` to equal `expected` exactly, field by field (root, categories, samples, objects,
// attributes), naming the sample and object that differ.
// With `tolerance` > 0, geometry coordinates may differ by that much (formats that store
// normalised values cannot give the same doubles back).
void ExpectIdenticalDatasets(const Dataset& actual, const Dataset& expected, double tolerance = 0);

}  // namespace graspkit::testing

namespace graspkit {
// gtest printers (found by ADL), so that a failed comparison shows the values.
void PrintTo(const Geometry& geometry, std::ostream* os);
void PrintTo(const Object& object, std::ostream* os);
}  // namespace graspkit
