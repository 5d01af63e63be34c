// SPDX-License-Identifier: MIT
// What writers share: the file name each sample gets in an output, and the extension of
// its image.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/dataset.h"
#include "formats/registry.h"

namespace graspkit::formats {

// One output name (no extension) per sample: the image's stem after the last '/' or '\\'
// (so a Windows path or "../../x.jpg" gives "x", never a path), or 000001, 000002, ...
// when `six_digit` or when there is no stem. Fails when two samples would share a name,
// also when they differ only in case (one file on case-insensitive file systems), naming
// both, and on names with a NUL or control character (`out`: the output, for the message).
Result<std::vector<std::string>> OutputNames(const std::vector<std::string>& image_paths, bool six_digit,
                                             const std::filesystem::path& out);
Result<std::vector<std::string>> OutputNames(const Dataset& dataset, bool six_digit, const WriteTarget& target);

// Fails when the sample's split cannot be a folder name (layouts write images/<split>/):
// whatever a label file or a Python caller put there, nothing is written outside the output.
Status CheckSplitName(const Sample& sample, size_t index);

// The extension of a sample's image: from its path, else sniffed from its embedded
// bytes, else ".jpg".
std::string ImageExtension(const Sample& sample);

// Whether the sample has an image to place (a path or embedded bytes).
bool HasImage(const Sample& sample);

// The image of `sample` on disk (below `root`), or empty when it has no path.
std::filesystem::path ImageSource(const std::filesystem::path& root, const Sample& sample);

// Whether the sample's image is written from the bytes its labels embed (no file on disk).
// `source`: ImageSource (or where a merge found it).
bool ImageFromLabels(const std::filesystem::path& source);

// Counts placed images as writers report them: `from_labels` written from embedded bytes,
// `from_files` copied, linked or written (moved) as `mode` says.
void CountPlacedImages(ImageMode mode, int64_t from_files, int64_t from_labels, Report& report);

// Fails when the sample's image is needed but is neither on disk nor embedded.
Status CheckImageExists(const std::filesystem::path& source, const Sample& sample);

// Puts the sample's image at `dest`: its embedded bytes, else its file `source` copied,
// linked or moved (ImageMode; a move across file systems copies).
Status PlaceImage(const std::filesystem::path& source, const Sample& sample, const std::filesystem::path& dest,
                  ImageMode mode);

}  // namespace graspkit::formats
