// SPDX-License-Identifier: MIT
// The charts of a report page, drawn on infer's PlotCanvas (the same canvas as eval
// --plots), so that they are inline SVG.
#pragma once

#include <string>
#include <vector>

#include "infer/plot_canvas.h"

namespace graspkit::report {

struct Bar {
  std::string label;
  double value = 0;
  bool marked = false;  // drawn in the warning colour (an outlier, a rare class)
};

// Horizontal bars, one row per bar (labels at the left), values written at their ends;
// `unit` after each value ("px"); `line` > 0 draws a dashed-looking limit at that value.
infer::PlotCanvas BarChart(const std::string& title, const std::vector<Bar>& bars, const std::string& unit = "",
                           double line = 0, const std::string& line_label = "");

struct Series {
  std::string name;
  infer::Rgb colour;
  std::vector<double> values;
};

// Counts of each series' values in `bins` equal bins over [lo, hi] (values outside are
// clamped into the end bins), drawn side by side in each bin, with a legend.
enum class HistogramScale { kCounts, kShares };  // kShares: each series' bins sum to 1
infer::PlotCanvas Histogram(const std::string& title, const std::vector<Series>& series, int bins, double lo,
                            double hi, const std::string& x_label, HistogramScale scale = HistogramScale::kCounts);

}  // namespace graspkit::report
