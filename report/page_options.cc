// SPDX-License-Identifier: MIT
#include "report/page_options.h"

#include <fmt/format.h>

namespace graspkit::report {

Status PageOptions::Validate() const {
  if (out.empty()) return Fail("report: out (the .html file) is required");
  if (max_images < 0) return Fail(fmt::format("report: max_images = {} must be >= 0", max_images));
  if (thumb_px < 64 || thumb_px > 4096) return Fail(fmt::format("report: thumb_px = {} must be in [64, 4096]", thumb_px));
  if (jpeg_quality < 20 || jpeg_quality > 100)
    return Fail(fmt::format("report: jpeg_quality = {} must be in [20, 100]", jpeg_quality));
  if (threads < 0) return Fail(fmt::format("report: threads = {} must be >= 0", threads));
  return {};
}

}  // namespace graspkit::report
