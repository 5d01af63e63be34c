// SPDX-License-Identifier: MIT
#include "infer/eval_plots.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/image_codecs.h"

namespace graspkit::infer {
namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr double kLeft = 70, kRight = 610, kTop = 62, kBottom = 420;
constexpr Rgb kAxis{0, 0, 0}, kGrid{220, 220, 220}, kCurve{31, 119, 180};

Point ToCanvas(double recall, double precision) {
  return Point(kLeft + recall * (kRight - kLeft), kBottom - precision * (kBottom - kTop));
}

}  // namespace

PlotCanvas PrPlot(const PrCurve& curve, const std::string& title) {
  PlotCanvas c(kWidth, kHeight);
  for (int i = 0; i <= 5; ++i) {
    const double v = i / 5.0;
    c.Line(ToCanvas(v, 0), ToCanvas(v, 1), kGrid);
    c.Line(ToCanvas(0, v), ToCanvas(1, v), kGrid);
    c.Text(ToCanvas(v, 0) + Point(0, 20), fmt::format("{:.1f}", v), 13, "middle");
    c.Text(ToCanvas(0, v) + Point(-8, 5), fmt::format("{:.1f}", v), 13, "end");
  }
  c.Line(ToCanvas(0, 0), ToCanvas(1, 0), kAxis);
  c.Line(ToCanvas(0, 0), ToCanvas(0, 1), kAxis);
  c.Text(Point((kLeft + kRight) / 2, kBottom + 45), "recall", 15, "middle");
  c.Text(Point(10, kTop - 12), "precision", 15, "start");
  c.Text(Point(kWidth / 2.0, 26), title, 17, "middle");
  std::vector<Point> points;
  for (size_t i = 0; i < curve.recall.size(); ++i) points.push_back(ToCanvas(curve.recall[i], curve.precision[i]));
  if (!points.empty()) c.Polyline(points, kCurve, 2);
  // Legend, bottom left (where a precision-recall curve rarely is), as wide as its text.
  const double width = 56 + PlotCanvas::TextWidth(curve.legend, 14);
  c.Rect(Point(kLeft + 10, kBottom - 40), Point(kLeft + 10 + width, kBottom - 10), Rgb{255, 255, 255},
         Rgb{160, 160, 160});
  c.Line(Point(kLeft + 18, kBottom - 25), Point(kLeft + 44, kBottom - 25), kCurve, 2);
  c.Text(Point(kLeft + 50, kBottom - 20), curve.legend, 14);
  return c;
}

PlotCanvas ConfusionPlot(const std::vector<std::string>& labels, const std::vector<std::vector<int>>& matrix) {
  const int n = int(labels.size());
  const double cell = std::clamp(360.0 / std::max(n, 1), 12.0, 60.0);
  const double left = 150, top = 70;
  const std::string title = "confusion (rows: truth, columns: detection)";
  const double width = std::max(left + n * cell + 40, PlotCanvas::TextWidth(title, 16) + 20);
  PlotCanvas c(int(width), int(top + n * cell + 30));
  c.Text(Point(width / 2, 25), title, 16, "middle");
  for (int t = 0; t < n; ++t) {
    int row_total = 0;
    for (int v : matrix[t]) row_total += v;
    c.Text(Point(left - 6, top + (t + 0.65) * cell), labels[t], std::min(13.0, cell * 0.6), "end");
    c.Text(Point(left + (t + 0.5) * cell, top - 8), labels[t].substr(0, std::max(1, int(cell / 8))),
           std::min(13.0, cell * 0.6), "middle");
    for (int p = 0; p < n; ++p) {
      const double share = row_total == 0 ? 0 : double(matrix[t][p]) / row_total;
      const int shade = int(255 - 200 * share);
      const Point a(left + p * cell, top + t * cell);
      c.Rect(a, a + Point(cell, cell), Rgb{shade, shade, 255}, Rgb{200, 200, 200});
      if (matrix[t][p] != 0)
        c.Text(a + Point(cell / 2, cell * 0.62), std::to_string(matrix[t][p]), std::min(13.0, cell * 0.45), "middle",
               share > 0.6 ? Rgb{255, 255, 255} : Rgb{});
    }
  }
  return c;
}

std::string SafeStem(const std::string& name) {
  std::string out = name;
  for (char& ch : out)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_')) ch = '_';
  return out.empty() ? "_" : out;
}

Status WritePlots(const std::filesystem::path& dir, Overwrite overwrite,
                  const std::vector<std::pair<std::string, PlotCanvas>>& plots) {
  GRASPKIT_TRY(AtomicOutput out, AtomicOutput::Create(dir, overwrite));
  GRASPKIT_RETURN_IF_ERROR(out.MakeDirectory());
  for (const auto& [name, canvas] : plots) {
    GRASPKIT_RETURN_IF_ERROR(WriteFile(out.staging() / (name + ".svg"), canvas.ToSvg()));
    const std::filesystem::path png = out.staging() / (name + ".png");
    if (!WriteImage(png.string(), canvas.ToImage())) return Fail("cannot write the PNG", png);
  }
  return out.Commit();
}

}  // namespace graspkit::infer
