// SPDX-License-Identifier: MIT
// `graspkit report augment` and `graspkit report composite`: the page of what augment or
// composite made, from the output and the DST.graspkit.json beside it (the effective
// configuration and the run's counts). Augment: each input beside its augmented copies,
// labels drawn; composite: the scenes, labels drawn.
#pragma once

#include <filesystem>

#include "core/error.h"
#include "core/report.h"
#include "report/page_options.h"

namespace graspkit::report {

struct SynthPageInputs {
  std::filesystem::path output;  // DST, as augment or composite wrote it (DST.graspkit.json beside it)
  // augment: its input dataset; empty = the "source" DST.graspkit.json names (relative to
  // where augment ran). Unused for composite.
  std::filesystem::path source;
};

Status WriteSynthPage(const SynthPageInputs& in, const PageOptions& page, Report& report);

}  // namespace graspkit::report
