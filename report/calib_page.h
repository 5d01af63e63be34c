// SPDX-License-Identifier: MIT
// `graspkit report calib`: the page of a calibration, from the --json that
// `graspkit calib hand-eye` or `graspkit calib intrinsics` printed (the whole output, or
// its "result"). Hand-eye: the transform and its uncertainty, per-pose reprojection error
// and PnP consistency as bars with outliers marked, every corner's residual vector over
// the image, the motion check and the closed-form starts. Intrinsics: the camera, its
// uncertainty, per-image reprojection error with outliers marked.
#pragma once

#include <filesystem>

#include "core/error.h"
#include "core/report.h"
#include "report/page_options.h"

namespace graspkit::report {

// Reads `result_json`; fails naming the file when it is neither kind.
Status WriteCalibPage(const std::filesystem::path& result_json, const PageOptions& page, Report& report);

}  // namespace graspkit::report
