// SPDX-License-Identifier: MIT
// How commands that read a dataset take the reader's flags (--from, --classes,
// --voc-offset, --lenient), and those that write webdataset shards the shard limits.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "formats/format.h"

namespace graspkit::cli {

// "voc, rolabelimg, labelme, ..." for --help texts, and the names themselves.
extern const char* const kFormatList;
std::vector<std::string> FormatNames();

struct ReadFlags {
  std::string from;
  std::string classes;
  std::string voc_offset = "one";
  bool lenient = false;
};

void AddReadFlags(CLI::App& command, ReadFlags& flags);
// Ends the command on a bad value (an unknown format, a missing class list).
formats::ReadOptions ToReadOptions(const ReadFlags& flags);

// How commands that write a dataset take the webdataset shard limits: --tar-size,
// --tar-samples (formats/webdataset.h).
struct TarFlags {
  std::string size = "1GB";
  uint64_t samples = 0;
};

void AddTarFlags(CLI::App& command, TarFlags& flags);
// Sets options.tar_bytes and tar_samples; ends the command on a bad size.
void ApplyTarFlags(const TarFlags& flags, formats::WriteOptions& options);

}  // namespace graspkit::cli
