// SPDX-License-Identifier: MIT
// What writers share: the file name each sample gets in an output, and the extension of
// its image.
#pragma once

#include <string>
#include <vector>

#include "core/dataset.h"
#include "formats/registry.h"

namespace graspkit::formats {

// One output name (no extension) per sample: the image stem, or 000001, 000002, ... when
// `six_digit` or when the sample has no image path. Fails when two samples would share
// a name, naming both.
Result<std::vector<std::string>> OutputNames(const Dataset& dataset, bool six_digit, const WriteTarget& target);

// The extension of a sample's image: from its path, else sniffed from its embedded
// bytes, else ".jpg".
std::string ImageExtension(const Sample& sample);

// Whether the sample has an image to place (a path or embedded bytes).
bool HasImage(const Sample& sample);

}  // namespace graspkit::formats
