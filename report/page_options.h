// SPDX-License-Identifier: MIT
// What every kind of `graspkit report` page shares: where it goes and how many pictures
// it draws.
#pragma once

#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/files.h"

namespace graspkit::report {

struct PageOptions {
  std::filesystem::path out;   // the .html file, written atomically
  std::string title;           // empty: one per kind ("Evaluation: coco")
  std::string command;         // the command line, shown under the title
  int max_images = 24;         // pictures drawn, >= 0 (a 10,000-image dataset stays a few MB)
  int thumb_px = 480;          // longer side of each drawn picture, px, in [64, 4096]
  int jpeg_quality = 80;       // of the embedded pictures, in [20, 100]
  int threads = 0;             // >= 0; 0 = one per core (the page does not depend on it)
  bool progress = true;        // a progress bar while pictures are drawn
  Overwrite overwrite = Overwrite::kNo;

  Status Validate() const;
};

}  // namespace graspkit::report
