// SPDX-License-Identifier: MIT
// Small helpers the folder-layout code of the formats shares: folder tests, the head of a
// file for detectors to sniff, and --lenient record skipping. Private to formats/.
#pragma once

#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/report.h"

namespace graspkit::formats {

// Whether `path` is a folder (false, not an error, when it does not exist).
bool IsDir(const std::filesystem::path& path);

// The first `bytes` of a file, cut after its last complete line when the file is longer:
// what a detector sniffs without reading a large file.
std::string ReadHead(const std::filesystem::path& file, size_t bytes = 4096);

// Creates `dir` and its parents.
Status MakeFolder(const std::filesystem::path& dir);

// A record's outcome under --lenient: true when `status` is fine; false when it failed and
// `lenient` (the failure is noted in `report`); the error otherwise.
Result<bool> KeepOrSkip(const Status& status, bool lenient, Report& report);
template <typename T>
Result<bool> KeepOrSkip(const Result<T>& result, bool lenient, Report& report) {
  return KeepOrSkip(result ? Status{} : Status(tl::unexpected(result.error())), lenient, report);
}

}  // namespace graspkit::formats
