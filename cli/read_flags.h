// SPDX-License-Identifier: MIT
// How commands that read a dataset take the reader's flags: --from, --classes,
// --voc-offset, --lenient.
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

}  // namespace graspkit::cli
