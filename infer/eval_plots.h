// SPDX-License-Identifier: MIT
// --plots: per-class precision-recall curves and the F-score confusion matrix, each as
// an SVG and a PNG of the same drawing.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "infer/plot_canvas.h"

namespace graspkit::infer {

struct PrCurve {
  std::string class_name;
  std::vector<double> recall, precision;  // in curve order
  std::string legend;                     // e.g. "AP 0.7206"
};

// Recall on x, precision on y, both [0, 1], with a title and the legend.
PlotCanvas PrPlot(const PrCurve& curve, const std::string& title);
// Rows truth, columns detection; cells shaded by their share of the row.
PlotCanvas ConfusionPlot(const std::vector<std::string>& labels, const std::vector<std::vector<int>>& matrix);

// A file stem safe on every file system: [A-Za-z0-9_-], others as '_'.
std::string SafeStem(const std::string& name);

// Writes <name>.svg and <name>.png for each plot into the folder `dir`, atomically
// (refused when `dir` exists, unless `overwrite`).
Status WritePlots(const std::filesystem::path& dir, Overwrite overwrite,
                  const std::vector<std::pair<std::string, PlotCanvas>>& plots);

}  // namespace graspkit::infer
