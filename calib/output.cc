// SPDX-License-Identifier: MIT
#include "calib/output.h"

namespace graspkit::calib {

Status WriteTextOutputs(const std::vector<std::pair<std::filesystem::path, std::string>>& outputs,
                        Overwrite overwrite) {
  std::vector<AtomicOutput> staged;
  for (const auto& [path, text] : outputs) {
    if (path.empty()) continue;
    GRASPKIT_TRY(AtomicOutput output, AtomicOutput::Create(path, overwrite));
    staged.push_back(std::move(output));
  }
  size_t next = 0;
  for (const auto& [path, text] : outputs) {
    if (path.empty()) continue;
    GRASPKIT_RETURN_IF_ERROR(WriteFile(staged[next++].staging(), text));
  }
  for (AtomicOutput& output : staged) GRASPKIT_RETURN_IF_ERROR(output.Commit());
  return {};
}

}  // namespace graspkit::calib
