// SPDX-License-Identifier: MIT
#include "infer/prediction_eval.h"

#include <cmath>
#include <map>
#include <unordered_map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/files.h"
#include "infer/csv_table.h"

namespace graspkit::infer {
namespace {

Result<double> JsonNumber(const nlohmann::json& j, const char* key, const std::string& path, const std::string& where) {
  if (!j.contains(key)) return Fail(fmt::format("missing \"{}\"", key), path, where);
  if (!j[key].is_number() || !std::isfinite(j[key].get<double>()))
    return Fail(fmt::format("\"{}\" is not a finite number", key), path, where + "." + key);
  return j[key].get<double>();
}

Result<std::vector<GraspPointSequence>> ReadJson(const std::filesystem::path& path) {
  GRASPKIT_TRY(std::string text, ReadFile(path));
  nlohmann::json root = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) return Fail("not valid JSON", path);
  if (!root.is_object() || !root.contains("samples") || !root["samples"].is_array())
    return Fail("expected an object with a \"samples\" list", path, "$");
  std::vector<GraspPointSequence> out;
  const nlohmann::json& samples = root["samples"];
  for (size_t i = 0; i < samples.size(); ++i) {
    const std::string where = fmt::format("$.samples[{}]", i);
    const nlohmann::json& s = samples[i];
    if (!s.is_object() || !s.contains("id") || !s["id"].is_string())
      return Fail("a sample needs a string \"id\"", path, where);
    if (!s.contains("steps") || !s["steps"].is_array()) return Fail("a sample needs a \"steps\" list", path, where);
    GraspPointSequence seq;
    seq.id = s["id"].get<std::string>();
    if (s.contains("class") && s["class"].is_string()) seq.class_name = s["class"].get<std::string>();
    for (size_t k = 0; k < s["steps"].size(); ++k) {
      const std::string step_where = fmt::format("{}.steps[{}]", where, k);
      const nlohmann::json& st = s["steps"][k];
      GRASPKIT_TRY(double x, JsonNumber(st, "x", path.string(), step_where));
      GRASPKIT_TRY(double y, JsonNumber(st, "y", path.string(), step_where));
      GraspPointStep step{x, y, std::nullopt};
      if (st.contains("angle_deg") && !st["angle_deg"].is_null()) {
        GRASPKIT_TRY(double a, JsonNumber(st, "angle_deg", path.string(), step_where));
        step.angle_deg = a;
      }
      seq.steps.push_back(step);
    }
    out.push_back(std::move(seq));
  }
  return out;
}

Result<std::vector<GraspPointSequence>> ReadCsvSequences(const std::filesystem::path& path) {
  GRASPKIT_TRY(CsvTable table, ReadCsv(path));
  GRASPKIT_TRY(int sample_col, table.RequireColumn("sample"));
  GRASPKIT_TRY(int step_col, table.RequireColumn("step"));
  GRASPKIT_TRY(int x_col, table.RequireColumn("x"));
  GRASPKIT_TRY(int y_col, table.RequireColumn("y"));
  const int angle_col = table.Column("angle_deg"), class_col = table.Column("class");
  std::vector<GraspPointSequence> out;
  std::unordered_map<std::string, size_t> index;
  std::vector<std::map<int, GraspPointStep>> steps;
  for (const CsvRow& row : table.rows) {
    const std::string where = fmt::format("line {}", row.line);
    GRASPKIT_TRY(double step, table.Number(row, step_col));
    if (step < 1 || step != std::floor(step))
      return Fail(fmt::format("step {} is not a whole number >= 1", row.fields[step_col]), path, where);
    GRASPKIT_TRY(double x, table.Number(row, x_col));
    GRASPKIT_TRY(double y, table.Number(row, y_col));
    GraspPointStep p{x, y, std::nullopt};
    if (angle_col >= 0 && !row.fields[angle_col].empty()) {
      GRASPKIT_TRY(double a, table.Number(row, angle_col));
      p.angle_deg = a;
    }
    auto [it, fresh] = index.emplace(row.fields[sample_col], out.size());
    if (fresh) {
      out.push_back(GraspPointSequence{row.fields[sample_col], class_col >= 0 ? row.fields[class_col] : "", {}});
      steps.emplace_back();
    }
    if (!steps[it->second].emplace(int(step), p).second)
      return Fail(fmt::format("sample '{}' has step {} twice", row.fields[sample_col], int(step)), path, where);
  }
  for (size_t i = 0; i < out.size(); ++i) {
    int expected = 1;
    for (const auto& [k, p] : steps[i]) {
      if (k != expected) return Fail(fmt::format("sample '{}' has no step {}", out[i].id, expected), path);
      out[i].steps.push_back(p);
      ++expected;
    }
  }
  return out;
}

struct Accumulator {
  PredictionErrors e;
  double sum_dx = 0, sum_dy = 0, sum_dist = 0, sum_angle = 0;
  void Add(const GraspPointStep& t, const GraspPointStep& p) {
    const double dx = std::fabs(p.x - t.x), dy = std::fabs(p.y - t.y);
    ++e.points;
    sum_dx += dx;
    sum_dy += dy;
    sum_dist += std::hypot(dx, dy);
    e.max_dx_px = std::max(e.max_dx_px, dx);
    e.max_dy_px = std::max(e.max_dy_px, dy);
    if (t.angle_deg && p.angle_deg) {
      const double a = AngleErrorDeg(*p.angle_deg, *t.angle_deg);
      ++e.angles;
      sum_angle += a;
      e.max_angle_deg = std::max(e.max_angle_deg, a);
    }
  }
  PredictionErrors Finish() const {
    PredictionErrors out = e;
    if (out.points > 0) {
      out.mean_dx_px = sum_dx / out.points;
      out.mean_dy_px = sum_dy / out.points;
      out.mean_distance_px = sum_dist / out.points;
    }
    if (out.angles > 0) out.mean_angle_deg = sum_angle / out.angles;
    return out;
  }
};

}  // namespace

double AngleErrorDeg(double a_deg, double b_deg) {
  double m = std::fmod(a_deg - b_deg + 90, 180);
  if (m < 0) m += 180;
  return std::fabs(m - 90);
}

Result<std::vector<GraspPointSequence>> ReadGraspPointSequences(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) {  // a graspkit sequences folder: every shard's labels
    GRASPKIT_TRY(const std::vector<std::filesystem::path> files, ListFiles(path, {".json"}));
    std::vector<GraspPointSequence> all;
    for (const std::filesystem::path& file : files) {
      if (file.filename().string().rfind("shard_", 0) != 0) continue;
      GRASPKIT_TRY(std::vector<GraspPointSequence> part, ReadJson(file));
      for (GraspPointSequence& s : part) all.push_back(std::move(s));
    }
    if (all.empty()) return Fail("no shard_*.json here: give a .json or .csv file, or a graspkit sequences folder", path);
    return all;
  }
  const std::string ext = LowerExtension(path);
  if (ext == ".json") return ReadJson(path);
  if (ext == ".csv") return ReadCsvSequences(path);
  return Fail("grasp-point sequences are read from .json or .csv files", path);
}

Result<PredictionEvaluation> EvaluatePredictions(const std::vector<GraspPointSequence>& truth,
                                                 const std::vector<GraspPointSequence>& predicted,
                                                 const std::string& predicted_path, const PredictionOptions& options,
                                                 Report& report) {
  std::unordered_map<std::string, const GraspPointSequence*> by_id;
  for (const GraspPointSequence& s : truth) by_id.emplace(s.id, &s);
  // Key: (class, step); class "" and step 0 collect everything.
  std::map<std::pair<std::string, int>, Accumulator> acc;
  std::unordered_map<std::string, bool> predicted_ids;
  int64_t unknown = 0;
  for (const GraspPointSequence& p : predicted) {
    auto it = by_id.find(p.id);
    if (it == by_id.end()) {
      if (options.lenient) {
        ++unknown;
        continue;
      }
      return Fail(fmt::format("prediction for sample '{}', which the truth does not have", p.id), predicted_path);
    }
    const GraspPointSequence& t = *it->second;
    if (t.steps.size() != p.steps.size())
      return Fail(fmt::format("sample '{}' has {} true steps but {} predicted", p.id, t.steps.size(), p.steps.size()),
                  predicted_path);
    predicted_ids[p.id] = true;
    for (size_t k = 0; k < t.steps.size(); ++k) {
      const int step = int(k) + 1;
      auto add = [&](const std::string& class_name) {
        acc[{class_name, 0}].Add(t.steps[k], p.steps[k]);
        acc[{class_name, step}].Add(t.steps[k], p.steps[k]);
      };
      add("");
      if (!t.class_name.empty()) add(t.class_name);
    }
  }
  PredictionEvaluation out;
  out.samples = int(predicted_ids.size());
  out.samples_without_prediction = int(truth.size()) - out.samples;
  for (const auto& [key, a] : acc) {
    PredictionErrors e = a.Finish();
    e.class_name = key.first;
    e.step = key.second;
    out.rows.push_back(e);
  }
  report.Count("predictions skipped: sample not in the truth", unknown);
  report.Count("truth samples without a prediction", out.samples_without_prediction);
  return out;
}

}  // namespace graspkit::infer
