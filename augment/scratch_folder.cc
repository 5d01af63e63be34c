// SPDX-License-Identifier: MIT
#include "augment/scratch_folder.h"

namespace graspkit::augment {

namespace fs = std::filesystem;

ScratchFolder::~ScratchFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace graspkit::augment
