// SPDX-License-Identifier: MIT
#include "report/charts.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace graspkit::report {
namespace {

using infer::PlotCanvas;
using infer::Rgb;

constexpr Rgb kBar{31, 119, 180}, kMarked{214, 39, 40}, kAxis{0, 0, 0}, kGrid{225, 225, 225}, kInk{40, 40, 40};

std::string Number(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e9) return fmt::format("{:.0f}", v);
  return std::abs(v) >= 100 ? fmt::format("{:.1f}", v) : fmt::format("{:.3g}", v);
}

// A step for about five grid lines over [0, top].
double NiceStep(double top) {
  if (top <= 0) return 1;
  const double raw = top / 5, power = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (raw <= m * power) return m * power;
  return 10 * power;
}

}  // namespace

PlotCanvas BarChart(const std::string& title, const std::vector<Bar>& bars, const std::string& unit, double line,
                    const std::string& line_label) {
  double label_width = 40;
  for (const Bar& b : bars) label_width = std::max(label_width, PlotCanvas::TextWidth(b.label, 13));
  label_width = std::min(label_width, 220.0);
  const double row = 22, top = 48, left = label_width + 16, right = 600;
  const int height = int(top + std::max<size_t>(bars.size(), 1) * row + 36);
  PlotCanvas c(int(right + 90), height);
  c.Text(Point((right + 90) / 2.0, 26), title, 16, "middle");
  double max_value = line;
  for (const Bar& b : bars) max_value = std::max(max_value, b.value);
  const double step = NiceStep(max_value), scale_top = std::max(step, std::ceil(max_value / step) * step);
  const auto x = [&](double v) { return left + (right - left) * v / scale_top; };
  const double bottom = top + bars.size() * row;
  for (double v = 0; v <= scale_top + 1e-9; v += step) {
    c.Line(Point(x(v), top - 4), Point(x(v), bottom), kGrid);
    c.Text(Point(x(v), bottom + 18), Number(v), 12, "middle");
  }
  for (size_t i = 0; i < bars.size(); ++i) {
    const Bar& b = bars[i];
    const double y = top + i * row;
    std::string label = b.label;
    while (label.size() > 3 && PlotCanvas::TextWidth(label, 13) > label_width) label = label.substr(0, label.size() - 4) + "...";
    c.Text(Point(left - 8, y + 15), label, 13, "end", b.marked ? kMarked : kInk);
    const Rgb colour = b.marked ? kMarked : kBar;
    c.Rect(Point(x(0), y + 3), Point(std::max(x(0) + 1, x(b.value)), y + row - 3), colour, colour);
    c.Text(Point(x(b.value) + 6, y + 15), Number(b.value) + unit, 12, "start", kInk);
  }
  c.Line(Point(x(0), top - 4), Point(x(0), bottom), kAxis);
  if (line > 0) {
    for (double y = top - 4; y < bottom; y += 8) c.Line(Point(x(line), y), Point(x(line), std::min(y + 4, bottom)), kMarked, 1.5);
    c.Text(Point(x(line), top - 8), line_label, 12, "middle", kMarked);
  }
  return c;
}

PlotCanvas Histogram(const std::string& title, const std::vector<Series>& series, int bins, double lo, double hi,
                     const std::string& x_label, HistogramScale scale) {
  bins = std::max(bins, 1);
  if (!(hi > lo)) hi = lo + 1;
  std::vector<std::vector<double>> counts(series.size(), std::vector<double>(bins, 0));
  for (size_t s = 0; s < series.size(); ++s) {
    for (double v : series[s].values) {
      if (!std::isfinite(v)) continue;
      counts[s][std::clamp(int(std::floor((v - lo) / (hi - lo) * bins)), 0, bins - 1)] += 1;
    }
    if (scale == HistogramScale::kShares && !series[s].values.empty())
      for (double& n : counts[s]) n /= double(series[s].values.size());
  }
  double max_count = scale == HistogramScale::kShares ? 0.01 : 1;
  for (const auto& row : counts) max_count = std::max(max_count, *std::max_element(row.begin(), row.end()));
  constexpr int kWidth = 640, kHeight = 360;
  constexpr double left = 60, right = 610, top = 60, bottom = 300;
  PlotCanvas c(kWidth, kHeight);
  c.Text(Point(kWidth / 2.0, 26), title, 16, "middle");
  const double step = NiceStep(max_count), scale_top = std::max(step, std::ceil(max_count / step - 1e-9) * step);
  const auto y = [&](double n) { return bottom - (bottom - top) * n / scale_top; };
  for (double n = 0; n <= scale_top + 1e-9; n += step) {
    c.Line(Point(left, y(n)), Point(right, y(n)), kGrid);
    c.Text(Point(left - 6, y(n) + 4), Number(n), 12, "end");
  }
  c.Text(Point(10, top - 12), scale == HistogramScale::kShares ? "share of its kind" : "count", 13);
  for (int i = 0; i <= 4; ++i) {
    const double v = lo + (hi - lo) * i / 4;
    c.Text(Point(left + (right - left) * i / 4, bottom + 18), Number(v), 12, "middle");
  }
  c.Text(Point((left + right) / 2, bottom + 42), x_label, 14, "middle");
  // Each bin's bars side by side, one per series.
  const double width = (right - left) / bins, sub = (width - 2) / std::max<size_t>(series.size(), 1);
  for (size_t s = 0; s < series.size(); ++s) {
    const Rgb colour = series[s].colour;
    for (int b = 0; b < bins; ++b) {
      if (counts[s][b] == 0) continue;
      const double x0 = left + b * width + 1 + s * sub;
      c.Rect(Point(x0, y(counts[s][b])), Point(x0 + sub, bottom), colour, colour);
    }
  }
  c.Line(Point(left, bottom), Point(right, bottom), kAxis);
  c.Line(Point(left, top), Point(left, bottom), kAxis);
  double lx = right - 10;
  for (auto s = series.rbegin(); s != series.rend(); ++s) {
    const std::string text = fmt::format("{} ({})", s->name, s->values.size());
    lx -= PlotCanvas::TextWidth(text, 13) + 30;
    c.Rect(Point(lx, top - 22), Point(lx + 14, top - 10), s->colour, s->colour);
    c.Text(Point(lx + 20, top - 11), text, 13);
  }
  return c;
}

}  // namespace graspkit::report
