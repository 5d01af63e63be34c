// SPDX-License-Identifier: MIT
#include "motion/predict_draw.h"

#include <cmath>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "core/image_codecs.h"

namespace graspkit::motion {
namespace {

constexpr int kTile = 256, kColumns = 4, kPerSheet = 16;

cv::Point At(const Point& p, double scale) {
  return {static_cast<int>(std::lround(p.x * scale)), static_cast<int>(std::lround(p.y * scale))};
}

cv::Mat Tile(const DrawnPrediction& s) {
  cv::Mat tile(kTile, kTile, CV_8UC3, cv::Scalar(24, 24, 24));
  if (s.frames.empty()) return tile;
  const double scale = static_cast<double>(kTile) / std::max(s.frames[0].cols, s.frames[0].rows);
  for (size_t t = 0; t < s.frames.size(); ++t) {  // older frames fainter
    cv::Mat bits = s.frames[t] == s.label, big;
    cv::resize(bits, big, cv::Size(), scale, scale, cv::INTER_NEAREST);
    const double level = 70 + 110.0 * (t + 1) / s.frames.size();
    tile.setTo(cv::Scalar(level, level, level), big(cv::Rect(0, 0, std::min(big.cols, kTile), std::min(big.rows, kTile))));
  }
  auto path = [&](const std::vector<PredictedStep>& steps, cv::Scalar colour) {
    for (size_t k = 0; k < steps.size(); ++k) {
      const cv::Point p = At(steps[k].p, scale);
      if (k) cv::line(tile, At(steps[k - 1].p, scale), p, colour, 1, cv::LINE_AA);
      cv::circle(tile, p, 3, colour, cv::FILLED, cv::LINE_AA);
      if (!std::isnan(steps[k].angle_rad)) {  // the direction the fingers close in
        const cv::Point d(static_cast<int>(std::lround(8 * std::cos(steps[k].angle_rad))),
                          static_cast<int>(std::lround(8 * std::sin(steps[k].angle_rad))));
        cv::line(tile, p - d, p + d, colour, 1, cv::LINE_AA);
      }
    }
  };
  path(s.truth, cv::Scalar(80, 220, 80));
  path(s.predicted, cv::Scalar(60, 60, 240));
  for (const Point& o : s.observed) cv::circle(tile, At(o, scale), 3, cv::Scalar(240, 160, 40), cv::FILLED, cv::LINE_AA);
  cv::putText(tile, s.id, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return tile;
}

}  // namespace

Result<int> DrawPredictions(const std::vector<DrawnPrediction>& samples, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Fail("cannot create the folder: " + ec.message(), dir.string());
  int sheets = 0;
  for (size_t first = 0; first < samples.size(); first += kPerSheet) {
    const int n = static_cast<int>(std::min<size_t>(kPerSheet, samples.size() - first));
    const int rows = (n + kColumns - 1) / kColumns;
    cv::Mat sheet(rows * kTile + 24, kColumns * kTile, CV_8UC3, cv::Scalar(0, 0, 0));
    for (int i = 0; i < n; ++i)
      Tile(samples[first + i]).copyTo(sheet(cv::Rect((i % kColumns) * kTile, (i / kColumns) * kTile, kTile, kTile)));
    cv::putText(sheet, "blue: observed   red: predicted   green: where it went", {6, rows * kTile + 17},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    const std::filesystem::path out = dir / fmt::format("sheet_{:04d}.png", ++sheets);
    if (!WriteImage(out.string(), sheet)) return Fail("cannot write the picture", out.string());
  }
  return sheets;
}

}  // namespace graspkit::motion
