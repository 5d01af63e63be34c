// SPDX-License-Identifier: MIT
#include "motion/predict_run.h"

#include <chrono>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <tbb/concurrent_queue.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "augment/mask_grasp.h"
#include "augment/npy.h"
#include "motion/prediction_file.h"
#include "motion/predict_draw.h"
#include "motion/predict_model.h"

namespace graspkit::motion {
namespace {

namespace fs = std::filesystem;

// Samples per forward pass: 4 kept the activations in cache and ran fastest here (2, 8,
// 16 and 32 were 5-20 % slower in graspkit predict; bench/motion/RESULTS.md).
constexpr size_t kBatch = 4;
constexpr size_t kDrawn = 16;  // --draw: the first shard's first samples, one sheet

// One object of one sequence sample, as the shard's labels describe it.
struct Entry {
  std::string id, class_name, sample;
  int64_t row = 0;  // in the shard's mask array
  int object = 0;   // its pixel value
  std::vector<Observation> labelled;  // the true grasps at the input frames
  std::vector<double> future_t_s;
  std::vector<PredictedStep> future;  // the true future steps, when they were parsed (--draw)
};

Result<double> Number(const nlohmann::json& j, const char* key, const std::string& path, const std::string& where) {
  auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return Fail(fmt::format("'{}' must be a number", key), path, where);
  return it->get<double>();
}

Result<std::vector<Entry>> ReadEntries(const nlohmann::json& labels, const std::string& path) {
  std::vector<Entry> entries;
  auto samples = labels.find("samples");
  if (samples == labels.end() || !samples->is_array()) return Fail("'samples' must be a list", path, "$");
  for (size_t k = 0; k < samples->size(); ++k) {
    const nlohmann::json& s = (*samples)[k];
    const std::string where = fmt::format("$.samples[{}]", k);
    if (!s.is_object()) return Fail("a sample must be an object", path, where);
    Entry e;
    if (!s.contains("id") || !s["id"].is_string()) return Fail("'id' must be text", path, where);
    e.id = s["id"];
    if (s.contains("class") && s["class"].is_string()) e.class_name = s["class"];
    e.sample = s.contains("sample") && s["sample"].is_string() ? s["sample"].get<std::string>() : e.id;
    GRASPKIT_TRY(const double row, Number(s, "index", path, where));
    GRASPKIT_TRY(const double object, Number(s, "object", path, where));
    e.row = static_cast<int64_t>(row);
    e.object = static_cast<int>(object);
    for (const char* list : {"frames", "steps"}) {
      if (!s.contains(list) || !s[list].is_array() || s[list].empty())
        return Fail(fmt::format("'{}' must be a non-empty list", list), path, where);
      for (size_t i = 0; i < s[list].size(); ++i) {
        const std::string at = fmt::format("{}.{}[{}]", where, list, i);
        GRASPKIT_TRY(const double t, Number(s[list][i], "t_s", path, at));
        if (std::string(list) == "steps") {
          e.future_t_s.push_back(t);
          const auto& step = s[list][i];
          if (step.contains("x") && step.contains("y") && step["x"].is_number() && step["y"].is_number())
            e.future.push_back({{step["x"].get<double>(), step["y"].get<double>()},
                                step.contains("angle_deg") && step["angle_deg"].is_number()
                                    ? step["angle_deg"].get<double>() * M_PI / 180
                                    : NAN});
          continue;
        }
        GRASPKIT_TRY(const double x, Number(s[list][i], "x", path, at));
        GRASPKIT_TRY(const double y, Number(s[list][i], "y", path, at));
        GRASPKIT_TRY(const double a, Number(s[list][i], "angle_deg", path, at));
        e.labelled.push_back({t, {x, y}, a * M_PI / 180});
      }
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

// What the masks of one sample show of each of its objects: per input frame, one pass
// over the frame gives every object's centroid and grasp angle (augment::GraspsFromLabels);
// the model gets the frames themselves (headers on the mapped shard) and each object's id.
struct Seen {
  std::vector<cv::Mat> masks;
  std::vector<Observation> observed;
};

void Look(const augment::NpyArray& array, const std::vector<Entry>& entries, const std::vector<size_t>& of_row,
          bool keep_masks, std::vector<Seen>& seen) {
  const int t = static_cast<int>(array.shape[1]), h = static_cast<int>(array.shape[2]), w = static_cast<int>(array.shape[3]);
  int count = 0;
  for (size_t k : of_row) count = std::max(count, entries[k].object);
  count = std::min(count, 255);
  const int64_t row = entries[of_row[0]].row;
  for (int i = 0; i < t; ++i) {
    const cv::Mat frame(h, w, CV_8U, const_cast<uint8_t*>(array.data()) + (static_cast<size_t>(row) * t + i) * h * w);
    const auto grasps = augment::GraspsFromLabels(frame, count);
    for (size_t k : of_row) {
      const Entry& e = entries[k];
      if (e.object >= 1 && e.object <= count && grasps[e.object])
        seen[k].observed.push_back({e.labelled[i].t_s, {grasps[e.object]->grasp.cx, grasps[e.object]->grasp.cy},
                                    grasps[e.object]->grasp.angle_rad});
      if (keep_masks) seen[k].masks.push_back(frame);  // the shard's own pixels: the model takes label e.object
    }
  }
}


// One network per worker, loaded before the timed work and lent out per batch (OpenCV
// networks are not thread-safe; loading one inside the work cost 7 % of a 2,000-sample run).
class ModelPool {
 public:
  void Add(PredictModel model) {
    models_.push_back(std::make_unique<PredictModel>(std::move(model)));
    free_.push(models_.back().get());
  }
  PredictModel* Take() {
    PredictModel* model = nullptr;
    free_.pop(model);  // as many models as workers: one is always free for a worker
    return model;
  }
  void Give(PredictModel* model) { free_.push(model); }

 private:
  std::vector<std::unique_ptr<PredictModel>> models_;
  tbb::concurrent_bounded_queue<PredictModel*> free_;
};

// What every shard's work needs, shared read-only (the models are lent out).
struct ShardContext {
  const PredictRunOptions& options;
  bool draw;
  fs::path first_shard;
  PredictLayout layout;
  bool model;
  size_t batch;
  int frames;
  cv::Size size;
  ModelPool& models;
};

struct ShardResult {
  Status status;
  std::vector<std::vector<cv::Mat>> frames;  // --draw, the first shard: the first samples' frames (copies)
  std::vector<std::vector<Point>> observed;  // and what was observed of them
  std::vector<Entry> entries;
  std::vector<PredictItem> items;  // physics: what was observed, one per entry seen
  std::vector<size_t> item_entry;
  std::vector<std::vector<PredictedStep>> out;  // per entry; empty = not predicted
  std::string text;  // the shard's predictions: JSON objects separated by ",\n"
  int64_t predicted = 0, unseen = 0, hidden_frames = 0;
};

// Reads a shard and observes its objects (the model also predicts them).
Status ObserveShard(const fs::path& label_path, const ShardContext& c, ShardResult& result) {
  const PredictRunOptions& options = c.options;
  const bool model = c.model;
  const size_t batch = c.batch;
  GRASPKIT_TRY(const std::string text, ReadFile(label_path));
  // Only what prediction needs is kept: the future steps' times, not their positions (the
  // truth) or encodings, nor the input frames' encodings. A shard's DOM shrinks by half.
  int sample_depth_key = 0;  // 1 in a sample's "steps", 2 in its "frames"
  const auto keep = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    if (event != nlohmann::json::parse_event_t::key) return true;
    const std::string& key = parsed.get_ref<const std::string&>();
    if (depth == 3) sample_depth_key = key == "steps" ? 1 : key == "frames" ? 2 : 0;
    if (depth == 3) return key != "source" && key != "sin2" && key != "cos2";
    if (depth != 5) return true;
    if (key == "sin2" || key == "cos2") return false;
    return sample_depth_key != 1 || key == "t_s" || c.draw;  // --draw shows where objects went
  };
  nlohmann::json shard = nlohmann::json::parse(text, keep, false);
  if (shard.is_discarded() || !shard.is_object()) return Fail("not a JSON object", label_path.string());
  GRASPKIT_TRY(result.entries, ReadEntries(shard, label_path.string()));
  const std::vector<Entry>& entries = result.entries;
  augment::NpyArray array;
  const bool keep_for_drawing = c.draw && label_path == c.first_shard;
  const bool need_masks = model || options.observe == Observe::kMasks;
  if (need_masks) {
    const std::string masks = shard.value("masks", label_path.stem().string() + ".npy");
    GRASPKIT_TRY(array, augment::ReadNpy(label_path.parent_path() / masks));
    if (array.shape.size() != 4) return Fail("the masks must be [samples, frames, height, width]", masks);
    for (const Entry& e : entries)
      if (e.row < 0 || e.row >= array.shape[0] || static_cast<int64_t>(e.labelled.size()) != array.shape[1])
        return Fail(fmt::format("sample '{}' names row {} with {} frames; the masks hold {} rows of {} frames", e.id, e.row,
                                e.labelled.size(), array.shape[0], array.shape[1]),
                    label_path.string());
  }
  // Entries of one sample (one row of masks) are adjacent: each group is looked at once.
  std::vector<std::vector<size_t>> rows;
  for (size_t k = 0; k < entries.size(); ++k) {
    if (rows.empty() || entries[rows.back()[0]].row != entries[k].row) rows.emplace_back();
    rows.back().push_back(k);
  }
  if (keep_for_drawing && array.shape.size() == 4) {
    const int t = static_cast<int>(array.shape[1]), h = static_cast<int>(array.shape[2]), w = static_cast<int>(array.shape[3]);
    for (size_t k = 0; k < std::min<size_t>(entries.size(), kDrawn); ++k) {
      std::vector<cv::Mat> frames;
      for (int i = 0; i < t; ++i)
        frames.push_back(cv::Mat(h, w, CV_8U, const_cast<uint8_t*>(array.data()) + (entries[k].row * t + i) * h * w).clone());
      result.frames.push_back(std::move(frames));
    }
  }
  std::vector<Seen> seen(entries.size());
  std::vector<std::vector<PredictedStep>>& out = result.out;
  out.assign(entries.size(), {});
  auto observe_rows = [&](size_t g) {
    if (need_masks) Look(array, entries, rows[g], model, seen);
    for (size_t k : rows[g])
      if (options.observe == Observe::kLabels) seen[k].observed = entries[k].labelled;
  };
  if (!model) {
    tbb::parallel_for(size_t{0}, rows.size(), observe_rows);
  } else {
    if (array.shape[1] != c.frames || array.shape[2] != c.size.height || array.shape[3] != c.size.width)
      return Fail(fmt::format("the model takes {} masks of {}x{}; these sequences have {} of {}x{}", c.frames, c.size.width,
                              c.size.height, array.shape[1], array.shape[3], array.shape[2]),
                  options.model.string());
    // Each task observes a few samples and predicts the objects seen in every input frame,
    // so observing overlaps the other worker's forward passes.
    const size_t chunks = (rows.size() + batch - 1) / batch;
    tbb::parallel_for(size_t{0}, chunks, [&](size_t j) {
      std::vector<size_t> ready;
      for (size_t g = j * batch; g < std::min(rows.size(), (j + 1) * batch); ++g) {
        observe_rows(g);
        for (size_t k : rows[g])
          if (seen[k].observed.size() == entries[k].labelled.size()) ready.push_back(k);
      }
      for (size_t first = 0; first < ready.size(); first += batch) {
        std::vector<ModelInput> inputs;
        for (size_t q = first; q < std::min(ready.size(), first + batch); ++q) {
          ModelInput in;
          in.masks = seen[ready[q]].masks;
          in.label = entries[ready[q]].object;
          for (const Observation& o : seen[ready[q]].observed) in.centres.push_back(o.p);
          inputs.push_back(std::move(in));
        }
        PredictModel* net = c.models.Take();
        auto steps = net->Predict(inputs);
        c.models.Give(net);
        for (size_t q = 0; q < steps.size(); ++q) out[ready[first + q]] = std::move(steps[q]);
      }
    });
  }
  if (keep_for_drawing)
    for (size_t k = 0; k < result.frames.size(); ++k) {
      result.observed.emplace_back();
      for (const Observation& o : seen[k].observed) result.observed.back().push_back(o.p);
    }
  for (size_t k = 0; k < entries.size(); ++k) {
    result.hidden_frames += static_cast<int64_t>(entries[k].labelled.size() - seen[k].observed.size());
    if (seen[k].observed.empty() || model) continue;
    result.items.push_back({entries[k].id, entries[k].class_name, entries[k].sample, seen[k].observed, entries[k].future_t_s});
    result.item_entry.push_back(k);
  }
  return {};
}

// Predicts a shard's observed objects by physics (the model has already) and writes them.
Status FinishShard(const ShardContext& c, const PredictOptions& physics, ShardResult& result) {
  const std::vector<Entry>& entries = result.entries;
  std::vector<std::vector<PredictedStep>>& out = result.out;
  if (!c.model) {
    const auto steps = PredictPhysics(result.items, physics);
    for (size_t i = 0; i < result.items.size(); ++i) out[result.item_entry[i]] = steps[i];
  }
  for (size_t k = 0; k < entries.size(); ++k) {
    if (out[k].empty()) {
      ++result.unseen;
      continue;
    }
    if (out[k].size() != entries[k].future_t_s.size())
      return Fail(fmt::format("the model predicts {} steps; the sequences label {}", out[k].size(), entries[k].future_t_s.size()),
                  c.options.model.string());
    AppendPredictionSample(result.text, entries[k].id, entries[k].class_name, out[k]);
    ++result.predicted;
  }
  return {};
}

}  // namespace

Status RunPredict(const PredictRunOptions& options, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.physics.Validate());
  const bool model = options.method == "model";
  PredictOptions physics = options.physics;
  if (!model) {
    GRASPKIT_TRY(physics.method, ParsePredictMethod(options.method));
  } else if (options.model.empty()) {
    return Fail("--method model needs --model NET.onnx");
  }
  GRASPKIT_TRY(const PredictLayout layout, ParsePredictLayout(options.layout));
  GRASPKIT_TRY(const std::vector<fs::path> shards, ListFiles(options.sequences, {".json"}));
  std::vector<fs::path> labels;
  for (const fs::path& p : shards)
    if (p.filename().string().rfind("shard_", 0) == 0) labels.push_back(p);
  if (labels.empty())
    return Fail("no shard_*.json here: give the output folder of graspkit sequences", options.sequences.string());
  int probe_frames = 0;
  size_t batch = 1;
  cv::Size probe_size;
  ModelPool models;
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  if (model) {  // loaded up front: a bad file fails before any work, and loading is not timed
    GRASPKIT_TRY(PredictModel probe, PredictModel::Load(options.model, layout, kBatch));
    probe_frames = probe.frames();
    probe_size = probe.size();
    batch = static_cast<size_t>(probe.batch());
    // One single-threaded network per worker: these small graphs gain little from OpenCV's
    // threads within a forward pass (1.6x on 2 cores) and nearly 2x from running two.
    cv::setNumThreads(1);
    models.Add(std::move(probe));
    for (int k = 1; k < arena.max_concurrency(); ++k) {
      GRASPKIT_TRY(PredictModel more, PredictModel::Load(options.model, layout, kBatch));
      models.Add(std::move(more));
    }
  }
  // Refuse an existing output before the work, not after it.
  if (std::filesystem::exists(options.out) && options.overwrite == Overwrite::kNo)
    return Fail("the output exists (use --overwrite to replace it)", options.out.string());
  const ShardContext context{options, !options.draw.empty(), labels.front(), layout, model, batch, probe_frames, probe_size,
                             models};
  std::vector<ShardResult> results(labels.size());
  const auto start = std::chrono::steady_clock::now();  // from the first shard read to the last prediction
  arena.execute([&] {  // shards in parallel (each also parallel inside): JSON parsing is a third of the time
    tbb::parallel_for(size_t{0}, labels.size(), [&](size_t i) { results[i].status = ObserveShard(labels[i], context, results[i]); });
  });
  for (const ShardResult& r : results) GRASPKIT_RETURN_IF_ERROR(r.status);
  PredictOptions finish = physics;
  if (!model && physics.method == PredictMethod::kCircle && physics.centre_from_all && !physics.turntable_centre) {
    std::vector<const PredictItem*> all;  // one turntable under every shard
    for (const ShardResult& r : results)
      for (const PredictItem& item : r.items) all.push_back(&item);
    finish.turntable_centre = FitTurntableCentre(all);
    if (finish.turntable_centre) {
      report.figures()["turntable_centre_px"] = {finish.turntable_centre->x, finish.turntable_centre->y};
      report.text() += fmt::format("turntable centre fitted to all {} objects: ({:.2f}, {:.2f}) px\n", all.size(),
                                   finish.turntable_centre->x, finish.turntable_centre->y);
    }
  }
  arena.execute([&] {
    tbb::parallel_for(size_t{0}, labels.size(), [&](size_t i) { results[i].status = FinishShard(context, finish, results[i]); });
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int64_t predicted = 0, unseen = 0, hidden_frames = 0;
  std::vector<std::string> texts;
  for (ShardResult& r : results) {
    GRASPKIT_RETURN_IF_ERROR(r.status);
    texts.push_back(std::move(r.text));
    predicted += r.predicted;
    unseen += r.unseen;
    hidden_frames += r.hidden_frames;
  }
  const std::string header = fmt::format("\"method\": {}, {}\"observe\": \"{}\"", nlohmann::json(options.method).dump(),
                                         model ? "\"model\": " + nlohmann::json(options.model.string()).dump() + ", " : "",
                                         options.observe == Observe::kMasks ? "masks" : "labels");
  GRASPKIT_RETURN_IF_ERROR(WritePredictionFile(options.out, header, texts, options.overwrite));
  if (!options.draw.empty() && !results.empty()) {
    const ShardResult& first = results.front();
    std::vector<DrawnPrediction> drawn;
    for (size_t k = 0; k < first.frames.size(); ++k) {
      if (first.out[k].empty()) continue;
      DrawnPrediction d;
      d.id = first.entries[k].id;
      d.frames = first.frames[k];
      d.label = first.entries[k].object;
      d.observed = first.observed[k];
      d.predicted = first.out[k];
      d.truth = first.entries[k].future;
      drawn.push_back(std::move(d));
    }
    GRASPKIT_TRY(const int sheets, DrawPredictions(drawn, options.draw));
    report.text() += fmt::format("drew {} samples on {} sheet(s): {}\n", drawn.size(), sheets, options.draw.string());
  }
  if (hidden_frames) report.Count("input frames where an object had no visible pixels (not observed)", hidden_frames);
  if (unseen) report.Count("objects not predicted (" + std::string(model ? "a frame without pixels" : "never seen") + ")", unseen);
  report.figures()["method"] = options.method;
  report.figures()["predicted"] = predicted;
  report.figures()["seconds"] = seconds;  // reading the shards, observing, predicting; not writing
  report.figures()["per_second"] = seconds > 0 ? predicted / seconds : 0;
  report.text() += fmt::format("predicted {} objects' future grasps ({}{}) in {:.2f} s, {:.0f} a second: {}\n", predicted,
                               options.method, model ? " " + options.layout : "", seconds,
                               seconds > 0 ? predicted / seconds : 0, options.out.string());
  return {};
}

}  // namespace graspkit::motion
