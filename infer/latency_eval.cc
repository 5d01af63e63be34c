// SPDX-License-Identifier: MIT
#include "infer/latency_eval.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <fmt/format.h>

#include "infer/csv_table.h"

namespace graspkit::infer {
namespace {

LatencyStats Summarise(std::string stage, std::string class_name, std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  LatencyStats s{std::move(stage), std::move(class_name), int(ms.size())};
  s.min_ms = ms.front();
  s.max_ms = ms.back();
  s.mean_ms = std::accumulate(ms.begin(), ms.end(), 0.0) / ms.size();
  s.median_ms = Percentile(ms, 50);
  s.p95_ms = Percentile(ms, 95);
  return s;
}

}  // namespace

double Percentile(const std::vector<double>& sorted, double p) {
  const double pos = p / 100 * (sorted.size() - 1);
  const size_t lo = size_t(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo);
}

Result<LatencyEvaluation> EvaluateLatency(const std::filesystem::path& log) {
  GRASPKIT_TRY(CsvTable table, ReadCsv(log));
  GRASPKIT_TRY(int image_col, table.RequireColumn("image"));
  GRASPKIT_TRY(int stage_col, table.RequireColumn("stage"));
  GRASPKIT_TRY(int ms_col, table.RequireColumn("milliseconds"));
  const int class_col = table.Column("class");
  if (table.rows.empty()) return Fail("no timing rows", log);
  std::vector<TimingRow> rows;
  rows.reserve(table.rows.size());
  for (const CsvRow& row : table.rows) {
    GRASPKIT_TRY(double ms, table.Number(row, ms_col));
    if (ms < 0) return Fail(fmt::format("negative time {} ms", ms), log, fmt::format("line {}", row.line));
    rows.push_back({row.fields[image_col], row.fields[stage_col], ms, class_col >= 0 ? row.fields[class_col] : ""});
  }
  return SummariseLatency(rows);
}

LatencyEvaluation SummariseLatency(const std::vector<TimingRow>& rows) {
  // (image, stage) -> ms, summed; image -> class (its first row's).
  std::vector<std::string> stages;
  std::map<std::pair<std::string, std::string>, double> per_image_stage;
  std::map<std::string, std::string> class_of;
  std::vector<std::string> images;
  for (const TimingRow& row : rows) {
    if (std::find(stages.begin(), stages.end(), row.stage) == stages.end()) stages.push_back(row.stage);
    auto [it, fresh] = class_of.emplace(row.image, row.class_name);
    if (fresh) images.push_back(row.image);
    per_image_stage[{row.image, row.stage}] += row.milliseconds;
  }
  if (stages.size() > 1)
    for (const std::string& image : images)
      for (const std::string& stage : stages)
        if (auto it = per_image_stage.find({image, stage}); it != per_image_stage.end())
          per_image_stage[{image, "total"}] += it->second;
  if (stages.size() > 1) stages.push_back("total");

  std::vector<std::string> classes;
  for (const std::string& image : images)
    if (!class_of[image].empty() && std::find(classes.begin(), classes.end(), class_of[image]) == classes.end())
      classes.push_back(class_of[image]);

  LatencyEvaluation out;
  auto add = [&](const std::string& stage, const std::string& class_name) {
    std::vector<double> ms;
    for (const std::string& image : images) {
      if (!class_name.empty() && class_of[image] != class_name) continue;
      if (auto it = per_image_stage.find({image, stage}); it != per_image_stage.end()) ms.push_back(it->second);
    }
    if (!ms.empty()) out.rows.push_back(Summarise(stage, class_name, std::move(ms)));
  };
  for (const std::string& stage : stages) add(stage, "");
  for (const std::string& c : classes)
    for (const std::string& stage : stages) add(stage, c);
  return out;
}

}  // namespace graspkit::infer
