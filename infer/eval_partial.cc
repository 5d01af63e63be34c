// SPDX-License-Identifier: MIT
#include "infer/eval_partial.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <tbb/global_control.h>

#include "core/files.h"
#include "core/json_text.h"
#include "core/random.h"
#include "formats/io.h"
#include "infer/coco_eval.h"
#include "infer/eval_report.h"
#include "infer/fscore.h"
#include "infer/grasp_eval.h"
#include "infer/prediction_eval.h"
#include "infer/voc_eval.h"

namespace graspkit::infer {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kVersionKey = "graspkit_eval_partial";

template <typename T>
Json Optional(const std::optional<T>& value) {
  return value ? Json(*value) : Json();
}

// What tells two inputs apart cheaply enough to read on every shard: a file's size and
// content hash; a folder only as a folder (its files are read, not fingerprinted).
Result<Json> Fingerprint(const fs::path& path) {
  std::error_code ec;
  if (path.empty()) return Json();
  if (!fs::is_regular_file(path, ec)) return Json{{"kind", fs::is_directory(path, ec) ? "folder" : "other"}};
  GRASPKIT_TRY(const std::string bytes, ReadFile(path));
  return Json{{"bytes", bytes.size()}, {"hash", fmt::format("{:016x}", HashKey(bytes))}};
}

// Every option that changes a figure, so that RunHash tells runs apart.
Json OptionsJson(const EvalOptions& o) {
  Json c;
  c["metric"] = MetricName(o.metric);
  c["truth"] = o.truth.string();
  c["detections"] = o.detections.string();
  c["truth_format"] = o.truth_format ? Json(formats::FormatName(*o.truth_format)) : Json();
  c["detections_format"] = o.detections_format ? Json(formats::FormatName(*o.detections_format)) : Json();
  c["class_names"] = o.class_names;
  c["voc_offset"] = formats::VocOffsetName(o.voc_offset);
  c["iou_type"] = IouTypeName(o.iou_type);
  c["iou"] = Optional(o.iou);
  c["iou_test"] = o.iou_test ? Json(*o.iou_test == IouTest::kGreater ? "gt" : "ge") : Json();
  c["ties"] = o.ties == TieOrder::kNumpy ? "numpy" : "stable";
  c["area_ranges"] = Json::array();
  for (const AreaRange& r : o.area_ranges) c["area_ranges"].push_back({r.name, r.min_px2, r.max_px2});
  c["kpt_sigmas"] = o.kpt_sigmas;
  c["per_image_iou"] = Optional(o.per_image_iou);
  c["confidence"] = o.confidence;
  c["beta"] = o.beta;
  c["max_angle_deg"] = o.max_angle_deg;
  c["cm_per_px"] = o.cm_per_px;
  c["detection_area"] = o.detection_area == EvalSetOptions::DetectionArea::kShape ? "shape" : "pycocotools";
  c["lenient"] = o.lenient;
  return c;
}

// A part that does not hold what its header says (truncated by hand, edited): thrown while
// reading its state, caught where the part is named.
struct Damaged {
  std::string what;
};

int IntIn(const Json& j, int64_t lo, int64_t hi, const char* what) {
  if (!j.is_number_integer() || j.get<int64_t>() < lo || j.get<int64_t>() > hi)
    throw Damaged{fmt::format("{} {} is not a whole number in [{}, {}]", what, JsonText(j), lo, hi)};
  return int(j.get<int64_t>());
}

double Number(const Json& j, const char* what) {
  if (!j.is_number()) throw Damaged{fmt::format("{} {} is not a number", what, JsonText(j))};
  return j.get<double>();
}

std::optional<double> OptionalNumber(const Json& j, const char* what) {
  if (j.is_null()) return std::nullopt;
  return Number(j, what);
}

const Json& Field(const Json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) throw Damaged{fmt::format("no \"{}\"", key)};
  return j.at(key);
}

const Json& Array(const Json& j, const char* key, size_t size = size_t(-1)) {
  const Json& a = Field(j, key);
  if (!a.is_array() || (size != size_t(-1) && a.size() != size))
    throw Damaged{fmt::format("\"{}\" is not an array{}", key, size == size_t(-1) ? "" : fmt::format(" of {}", size))};
  return a;
}

const Json& Row(const Json& j, size_t size) {
  if (!j.is_array() || j.size() != size) throw Damaged{fmt::format("record {} is not an array of {}", JsonText(j), size)};
  return j;
}

template <typename T>
Result<T> Parsed(const Result<T>& result, const char* key) {
  if (!result) throw Damaged{fmt::format("config.{}: {}", key, result.error().message)};
  return result;
}

// The EvalOptions a part's config records (the inverse of OptionsJson).
EvalOptions OptionsFromJson(const Json& c) {
  EvalOptions o;
  auto text = [&](const char* key) {
    const Json& v = Field(c, key);
    if (!v.is_string()) throw Damaged{fmt::format("config.{} is not a string", key)};
    return v.get<std::string>();
  };
  auto flag = [&](const char* key) {
    const Json& v = Field(c, key);
    if (!v.is_boolean()) throw Damaged{fmt::format("config.{} is not true or false", key)};
    return v.get<bool>();
  };
  o.metric = *Parsed(ParseMetric(text("metric")), "metric");
  o.truth = text("truth");
  o.detections = text("detections");
  if (!Field(c, "truth_format").is_null()) o.truth_format = *Parsed(formats::ParseFormat(text("truth_format")), "truth_format");
  if (!Field(c, "detections_format").is_null())
    o.detections_format = *Parsed(formats::ParseFormat(text("detections_format")), "detections_format");
  for (const Json& name : Array(c, "class_names")) {
    if (!name.is_string()) throw Damaged{"config.class_names holds a non-string"};
    o.class_names.push_back(name.get<std::string>());
  }
  o.voc_offset = *Parsed(formats::ParseVocOffset(text("voc_offset")), "voc_offset");
  o.iou_type = *Parsed(ParseIouType(text("iou_type")), "iou_type");
  o.iou = OptionalNumber(Field(c, "iou"), "config.iou");
  if (!Field(c, "iou_test").is_null()) o.iou_test = text("iou_test") == "ge" ? IouTest::kGreaterEqual : IouTest::kGreater;
  o.ties = text("ties") == "numpy" ? TieOrder::kNumpy : TieOrder::kStable;
  for (const Json& r : Array(c, "area_ranges")) {
    Row(r, 3);
    if (!r[0].is_string()) throw Damaged{"config.area_ranges: a name is not a string"};
    o.area_ranges.push_back({r[0].get<std::string>(), Number(r[1], "area range min"), Number(r[2], "area range max")});
  }
  for (const Json& s : Array(c, "kpt_sigmas")) o.kpt_sigmas.push_back(Number(s, "config.kpt_sigmas"));
  o.per_image_iou = OptionalNumber(Field(c, "per_image_iou"), "config.per_image_iou");
  o.confidence = Number(Field(c, "confidence"), "config.confidence");
  o.beta = Number(Field(c, "beta"), "config.beta");
  o.max_angle_deg = Number(Field(c, "max_angle_deg"), "config.max_angle_deg");
  o.cm_per_px = Number(Field(c, "cm_per_px"), "config.cm_per_px");
  o.detection_area = text("detection_area") == "shape" ? EvalSetOptions::DetectionArea::kShape
                                                       : EvalSetOptions::DetectionArea::kPycocotools;
  o.lenient = flag("lenient");
  return o;
}

Json ReportJson(const Report& report) {
  Json j;
  j["text"] = report.text();
  j["figures"] = report.figures();
  j["counts"] = Json::object();
  for (const auto& [what, n] : report.counts()) j["counts"][what] = n;
  j["warnings"] = report.warnings();
  return j;
}

void AddReport(const Json& j, Report& report) {
  const Json& text = Field(j, "text");
  if (!text.is_string()) throw Damaged{"read.text is not a string"};
  report.text() += text.get<std::string>();
  for (const auto& [key, value] : Field(j, "figures").items()) report.figures()[key] = value;
  for (const auto& [what, n] : Field(j, "counts").items()) report.Count(what, IntIn(n, INT64_MIN, INT64_MAX, "count"));
  for (const Json& w : Array(j, "warnings")) {
    if (!w.is_string()) throw Damaged{"read.warnings holds a non-string"};
    report.Warn(w.get<std::string>());
  }
}

// The key an image is sharded by: its path as the truth names it (its stem without one).
std::string ImageKey(const Sample& sample) { return sample.image_path.empty() ? sample.Stem() : sample.image_path; }

// `set` cut to `images` (ascending), renumbered 0.. in that order; objects keep their order.
EvalSet Restrict(const EvalSet& set, const std::vector<size_t>& images) {
  EvalSet sub;
  sub.classes = set.classes;
  sub.class_ids = set.class_ids;
  sub.detection_area_from_box = set.detection_area_from_box;
  std::vector<int> renumbered(set.images.size(), -1);
  for (size_t k = 0; k < images.size(); ++k) {
    renumbered[images[k]] = int(k);
    sub.images.push_back(set.images[images[k]]);
  }
  for (const auto* objects : {&set.truths, &set.detections}) {
    std::vector<EvalObject>& out = objects == &set.truths ? sub.truths : sub.detections;
    for (const EvalObject& o : *objects) {
      if (renumbered[o.image] < 0) continue;
      out.push_back(o);
      out.back().image = renumbered[o.image];
    }
  }
  return sub;
}

// --- state of each metric: written by a shard, read back by the merge ---

Json CocoMatchesJson(const CocoMatches& m, const std::vector<size_t>& image_of) {
  Json j;
  j["truths_not_ignored"] = m.truths_not_ignored;
  Json& truths = j["image_truths"] = Json::array();
  for (size_t i = 0; i < m.image_truths.size(); ++i)
    if (m.image_truths[i] != 0) truths.push_back({image_of[i], m.image_truths[i]});
  Json& detections = j["detections"] = Json::array();
  for (const CocoKeptDetection& d : m.detections)
    detections.push_back({image_of[d.image], d.category, d.rank, d.score, d.flags[0], d.flags[1], d.flags[2], d.flags[3]});
  return j;
}

// Adds a part's records to `m` (sized for the whole run).
void AddCocoMatches(const Json& j, int classes, int images, CocoMatches& m) {
  const Json& truths = Array(j, "truths_not_ignored", size_t(classes));
  for (int k = 0; k < classes; ++k) {
    Row(truths[k], 4);
    for (int a = 0; a < 4; ++a) m.truths_not_ignored[k][a] += IntIn(truths[k][a], 0, INT32_MAX, "truth count");
  }
  for (const Json& r : Array(j, "image_truths")) {
    Row(r, 2);
    m.image_truths[IntIn(r[0], 0, images - 1, "image")] = IntIn(r[1], 0, INT32_MAX, "truth count");
  }
  for (const Json& r : Array(j, "detections")) {
    Row(r, 8);
    CocoKeptDetection d;
    d.image = IntIn(r[0], 0, images - 1, "image");
    d.category = IntIn(r[1], 0, classes - 1, "class");
    d.rank = IntIn(r[2], 0, INT32_MAX, "rank");
    d.score = Number(r[3], "score");
    for (int a = 0; a < 4; ++a) d.flags[a] = uint32_t(IntIn(r[4 + a], 0, UINT32_MAX, "flags"));
    m.detections.push_back(d);
  }
}

Json VocMatchesJson(const VocMatches& m) {
  Json j;
  j["npos"] = m.npos;
  Json& detections = j["detections"] = Json::array();
  for (const VocMatchedDetection& d : m.detections)
    detections.push_back({d.index, d.input, d.category, d.score, int(d.outcome)});
  return j;
}

void AddVocMatches(const Json& j, int classes, VocMatches& m) {
  const Json& npos = Array(j, "npos", size_t(classes));
  for (int k = 0; k < classes; ++k) m.npos[k] += IntIn(npos[k], 0, INT32_MAX, "npos");
  for (const Json& r : Array(j, "detections")) {
    Row(r, 5);
    m.detections.push_back(VocMatchedDetection{IntIn(r[0], 0, INT32_MAX, "detection"), IntIn(r[1], 0, INT32_MAX, "input"),
                                               IntIn(r[2], 0, classes - 1, "class"), Number(r[3], "score"),
                                               VocOutcome(IntIn(r[4], 0, 2, "outcome"))});
  }
}

Json FScoreMatchesJson(const FScoreMatches& m) {
  Json j;
  j["npos"] = m.npos;
  Json& detections = j["detections"] = Json::array();
  for (const FScoreMatchedDetection& d : m.detections) detections.push_back({d.index, d.category, d.score, int(d.outcome)});
  j["confusion"] = m.confusion;
  return j;
}

void AddFScoreMatches(const Json& j, int classes, FScoreMatches& m) {
  const Json& npos = Array(j, "npos", size_t(classes));
  for (int k = 0; k < classes; ++k) m.npos[k] += IntIn(npos[k], 0, INT32_MAX, "npos");
  for (const Json& r : Array(j, "detections")) {
    Row(r, 4);
    m.detections.push_back(FScoreMatchedDetection{IntIn(r[0], 0, INT32_MAX, "detection"),
                                                  IntIn(r[1], 0, classes - 1, "class"), Number(r[2], "score"),
                                                  FScoreOutcome(IntIn(r[3], 0, 2, "outcome"))});
  }
  const Json& confusion = Array(j, "confusion", size_t(classes + 1));
  for (int t = 0; t <= classes; ++t) {
    Row(confusion[t], size_t(classes + 1));
    for (int p = 0; p <= classes; ++p) m.confusion[t][p] += IntIn(confusion[t][p], 0, INT32_MAX, "confusion count");
  }
}

Json GraspJson(const GraspEvaluation& e) {
  Json j;
  j["images_without_truth"] = e.images_without_truth;
  Json& rows = j["per_image"] = Json::array();
  for (const GraspImageResult& r : e.per_image)
    rows.push_back({r.index, r.image, r.predicted, r.success, r.best_iou, r.angle_gap_deg});
  return j;
}

void AddGrasps(const Json& j, int images, std::vector<GraspImageResult>& rows, int& images_without_truth) {
  images_without_truth += IntIn(Field(j, "images_without_truth"), 0, INT32_MAX, "images_without_truth");
  for (const Json& r : Array(j, "per_image")) {
    Row(r, 6);
    if (!r[1].is_string() || !r[2].is_boolean() || !r[3].is_boolean()) throw Damaged{"a per_image record is malformed"};
    GraspImageResult g;
    g.index = IntIn(r[0], 0, images - 1, "image");
    g.image = r[1].get<std::string>();
    g.predicted = r[2].get<bool>();
    g.success = r[3].get<bool>();
    g.best_iou = Number(r[4], "best_iou");
    g.angle_gap_deg = Number(r[5], "angle_gap_deg");
    rows.push_back(std::move(g));
  }
}

Json SequenceJson(size_t position, const GraspPointSequence& s) {
  Json steps = Json::array();
  for (const GraspPointStep& step : s.steps) steps.push_back({step.x, step.y, Optional(step.angle_deg)});
  return Json{position, s.id, s.class_name, std::move(steps)};
}

void AddSequences(const Json& rows, std::vector<std::pair<size_t, GraspPointSequence>>& out) {
  for (const Json& r : rows) {
    Row(r, 4);
    if (!r[1].is_string() || !r[2].is_string() || !r[3].is_array()) throw Damaged{"a sequence record is malformed"};
    GraspPointSequence s;
    s.id = r[1].get<std::string>();
    s.class_name = r[2].get<std::string>();
    for (const Json& step : r[3]) {
      Row(step, 3);
      s.steps.push_back({Number(step[0], "x"), Number(step[1], "y"), OptionalNumber(step[2], "angle_deg")});
    }
    out.emplace_back(size_t(IntIn(r[0], 0, INT32_MAX, "position")), std::move(s));
  }
}

// --- the shard's evaluation ---

struct PartContent {
  Json config, state;
  std::vector<std::pair<size_t, std::string>> items;  // [position in the run, key]
  Report read;
};

Status PredictionPart(const EvalOptions& options, const Shard& shard, PartContent& part) {
  GRASPKIT_TRY(const std::vector<GraspPointSequence> truth, ReadGraspPointSequences(options.truth));
  GRASPKIT_TRY(const std::vector<GraspPointSequence> predicted, ReadGraspPointSequences(options.detections));
  std::vector<std::string> keys;
  for (const GraspPointSequence& s : truth) keys.push_back(s.id);
  const std::vector<size_t> held = shard.Select(keys);
  std::map<std::string, size_t> truth_at;
  for (size_t i = 0; i < truth.size(); ++i) truth_at.emplace(truth[i].id, i);
  std::vector<char> holds(truth.size(), 0);
  for (size_t i : held) holds[i] = 1;
  // The held samples and their predictions; predictions of no truth sample go with shard
  // 0 (every shard checks them, so that each fails as one run would).
  std::vector<GraspPointSequence> truth_held, predicted_checked;
  part.state["truth"] = Json::array();
  part.state["predicted"] = Json::array();
  for (size_t i : held) {
    truth_held.push_back(truth[i]);
    part.items.emplace_back(i, truth[i].id);
    part.state["truth"].push_back(SequenceJson(i, truth[i]));
  }
  for (size_t p = 0; p < predicted.size(); ++p) {
    auto it = truth_at.find(predicted[p].id);
    const bool known = it != truth_at.end();
    if (known && !holds[it->second]) continue;
    predicted_checked.push_back(predicted[p]);
    if (known || shard.index == 0) part.state["predicted"].push_back(SequenceJson(p, predicted[p]));
  }
  Report checked;
  GRASPKIT_TRY(PredictionEvaluation ignored,
               EvaluatePredictions(truth_held, predicted_checked, options.detections.string(),
                                   PredictionOptions{options.cm_per_px, options.lenient}, checked));
  (void)ignored;
  part.config["classes"] = Json::array();
  part.config["images"] = truth.size();
  return {};
}

Status DetectionPart(const EvalOptions& options, const Shard& shard, PartContent& part) {
  EvalInputs inputs;
  GRASPKIT_TRY(const EvalSet set, ReadEvalSet(options, inputs, part.read));
  std::vector<std::string> keys;
  for (const Sample* sample : set.images) keys.push_back(ImageKey(*sample));
  const std::vector<size_t> held = shard.Select(keys);
  for (size_t i : held) part.items.emplace_back(i, keys[i]);
  std::vector<char> holds(set.images.size(), 0);
  for (size_t i : held) holds[i] = 1;
  part.config["classes"] = set.classes;
  part.config["images"] = set.images.size();
  switch (options.metric) {
    case Metric::kCoco: {
      // Matched on the held images alone: the IoU model (masks rasterised) is built for them only.
      const EvalSet sub = Restrict(set, held);
      GRASPKIT_TRY(std::unique_ptr<IouModel> model, MakeIouModel(sub, options.iou_type, options.kpt_sigmas));
      Json& groups = part.state["matches"] = Json::array();
      groups.push_back(CocoMatchesJson(MatchCoco(sub, *model, CocoParamsOf(options)), held));
      for (size_t group = 0; group * 3 < options.area_ranges.size(); ++group)
        groups.push_back(CocoMatchesJson(MatchCoco(sub, *model, CocoAreaRangeParams(options, group)), held));
      if (options.per_image_iou) {
        Json& names = part.state["images"] = Json::array();
        for (size_t i : held) names.push_back({i, set.images[i]->image_path, Optional(set.images[i]->source_id)});
      }
      break;
    }
    case Metric::kVoc07:
    case Metric::kVoc:
    case Metric::kDota: part.state = VocMatchesJson(MatchVoc(set, VocOptionsOf(options), &holds)); break;
    case Metric::kFScore: part.state = FScoreMatchesJson(MatchFScore(set, FScoreOptionsOf(options), &holds)); break;
    case Metric::kGrasp: part.state = GraspJson(EvaluateGrasps(set, GraspOptionsOf(options), &holds)); break;
    default: return Fail(fmt::format("--partial: metric {} is not sharded", MetricName(options.metric)));
  }
  return {};
}

// --- the merge ---

struct Part {
  fs::path path;
  Json doc;
  Shard shard;
  std::string run;
};

Result<Part> ReadPart(const fs::path& path) {
  if (!IsEvaluationPart(path)) return Fail("not an evaluation part (eval --partial writes them)", path);
  GRASPKIT_TRY(const std::string bytes, ReadFile(path));
  Part part;
  part.path = path;
  part.doc = Json::parse(bytes, nullptr, /*allow_exceptions=*/false);
  if (part.doc.is_discarded()) return Fail("not valid JSON (a part cut short?)", path);
  const Json& version = part.doc.contains(kVersionKey) ? part.doc[kVersionKey] : Json();
  if (version != kEvalPartialVersion)
    return Fail(fmt::format("evaluation part version {}: this build reads version {}", JsonText(version),
                            kEvalPartialVersion),
                path);
  try {
    const Json& shard = Field(part.doc, "shard");
    part.shard.count = IntIn(Field(shard, "count"), 1, 100000, "shard count");
    part.shard.index = IntIn(Field(shard, "index"), 0, part.shard.count - 1, "shard index");
    const Json& run = Field(shard, "run");
    if (!run.is_string()) throw Damaged{"shard.run is not a string"};
    part.run = run.get<std::string>();
    if (part.run != RunHash(Field(part.doc, "config")))
      throw Damaged{"its run hash is not the hash of its config (edited?)"};
    Array(shard, "items");
    Field(part.doc, "read");
    Field(part.doc, "state");
  } catch (const Damaged& d) {
    return Fail("damaged evaluation part: " + d.what, path);
  }
  return part;
}

// The config keys whose values differ, for the message refusing mixed runs.
std::string DifferingKeys(const Json& a, const Json& b) {
  std::vector<std::string> keys;
  for (const auto& [key, value] : a.items())
    if (!b.contains(key) || b[key] != value) keys.push_back(key);
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) keys.push_back(key);
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

std::string IndexList(const std::vector<int>& indices) {
  std::string out;
  const size_t shown = std::min<size_t>(indices.size(), 20);
  for (size_t i = 0; i < shown; ++i) out += (i ? ", " : "") + std::to_string(indices[i]);
  if (indices.size() > shown) out += fmt::format(" and {} more", indices.size() - shown);
  return out;
}

// Refuses sets of parts that are not every shard of one run exactly once.
Status CheckParts(const std::vector<Part>& parts) {
  const Part& first = parts.front();
  for (const Part& p : parts) {
    if (p.run != first.run)
      return Fail(fmt::format("merge: {} and {} are parts of different runs (run {} and {}; {} differ)",
                              first.path.string(), p.path.string(), first.run, p.run,
                              DifferingKeys(first.doc["config"], p.doc["config"])));
  }
  for (const Part& p : parts) {
    if (p.shard.count != first.shard.count)
      return Fail(fmt::format("merge: {} is shard {} but {} is shard {}: the parts disagree on the shard count",
                              first.path.string(), first.shard.ToString(), p.path.string(), p.shard.ToString()));
  }
  std::vector<const Part*> by_index(first.shard.count, nullptr);
  for (const Part& p : parts) {
    if (by_index[p.shard.index])
      return Fail(fmt::format("merge: {} and {} are both shard {}", by_index[p.shard.index]->path.string(),
                              p.path.string(), p.shard.ToString()));
    by_index[p.shard.index] = &p;
  }
  std::vector<int> missing;
  for (int k = 0; k < first.shard.count; ++k)
    if (!by_index[k]) missing.push_back(k);
  if (!missing.empty())
    return Fail(fmt::format("merge: {} of {} shards missing: {} {} (given {} part{} of run {})", missing.size(),
                            first.shard.count, missing.size() == 1 ? "shard" : "shards", IndexList(missing),
                            parts.size(), parts.size() == 1 ? "" : "s", first.run));
  // Same run and options: what reading counted must agree, or an input changed between shards.
  for (const Part& p : parts) {
    if (p.doc["read"] != first.doc["read"])
      return Fail(fmt::format("merge: {} and {} read their inputs differently (counts or warnings differ): were the "
                              "inputs changed between the shards?",
                              first.path.string(), p.path.string()));
  }
  return {};
}

Report MergedReport(const std::vector<Part>& parts) {
  const Json& config = parts.front().doc["config"];
  const EvalOptions options = OptionsFromJson(config);
  const int images = IntIn(Field(config, "images"), 0, INT32_MAX, "config.images");
  std::vector<std::string> classes;
  for (const Json& c : Array(config, "classes")) {
    if (!c.is_string()) throw Damaged{"config.classes holds a non-string"};
    classes.push_back(c.get<std::string>());
  }
  const int K = int(classes.size());
  // Every image of the run held by exactly one part.
  std::vector<const Part*> holder(images, nullptr);
  for (const Part& p : parts) {
    for (const Json& item : p.doc["shard"]["items"]) {
      Row(item, 2);
      const int i = IntIn(item[0], 0, images - 1, "image");
      if (holder[i])
        throw Damaged{fmt::format("{} and {} both hold image {} ({})", holder[i]->path.string(), p.path.string(), i,
                                  JsonText(item[1]))};
      holder[i] = &p;
    }
  }
  for (int i = 0; i < images; ++i)
    if (!holder[i]) throw Damaged{fmt::format("no part holds image {} of {}", i, images)};

  Report report;
  AddReport(parts.front().doc["read"], report);
  switch (options.metric) {
    case Metric::kCoco: {
      std::vector<CocoMatches> groups(1 + (options.area_ranges.size() + 2) / 3);
      for (CocoMatches& m : groups) {
        m.truths_not_ignored.assign(K, std::array<int, 4>{});
        m.image_truths.assign(images, 0);
      }
      std::vector<CocoImageName> names(options.per_image_iou ? images : 0);
      for (const Part& p : parts) {
        const Json& state = p.doc["state"];
        const Json& matches = Array(state, "matches", groups.size());
        for (size_t g = 0; g < groups.size(); ++g) AddCocoMatches(matches[g], K, images, groups[g]);
        if (!options.per_image_iou) continue;
        for (const Json& r : Array(state, "images")) {
          Row(r, 3);
          if (!r[1].is_string()) throw Damaged{"an image path is not a string"};
          CocoImageName& name = names[IntIn(r[0], 0, images - 1, "image")];
          name.path = r[1].get<std::string>();
          if (!r[2].is_null()) name.id = r[2].get<int64_t>();
        }
      }
      // The parts hold disjoint images, each in EvalSet order: by image is the run's order.
      std::vector<CocoEvaluation> evaluations;
      for (size_t g = 0; g < groups.size(); ++g) {
        std::stable_sort(groups[g].detections.begin(), groups[g].detections.end(),
                         [](const CocoKeptDetection& a, const CocoKeptDetection& b) { return a.image < b.image; });
        evaluations.push_back(AccumulateCoco(
            groups[g], classes, g == 0 ? CocoParamsOf(options) : CocoAreaRangeParams(options, g - 1)));
      }
      const CocoEvaluation main = evaluations.front();
      evaluations.erase(evaluations.begin());
      ReportCocoRun(options, main, evaluations, names, report);
      break;
    }
    case Metric::kVoc07:
    case Metric::kVoc:
    case Metric::kDota: {
      VocMatches m;
      m.npos.assign(K, 0);
      for (const Part& p : parts) AddVocMatches(p.doc["state"], K, m);
      std::sort(m.detections.begin(), m.detections.end(),
                [](const VocMatchedDetection& a, const VocMatchedDetection& b) { return a.index < b.index; });
      ReportVoc(AccumulateVoc(m, classes, VocOptionsOf(options)), MetricName(options.metric), report);
      break;
    }
    case Metric::kFScore: {
      FScoreMatches m;
      m.npos.assign(K, 0);
      m.confusion.assign(K + 1, std::vector<int>(K + 1, 0));
      for (const Part& p : parts) AddFScoreMatches(p.doc["state"], K, m);
      std::sort(m.detections.begin(), m.detections.end(),
                [](const FScoreMatchedDetection& a, const FScoreMatchedDetection& b) { return a.index < b.index; });
      ReportFScore(AccumulateFScore(m, classes, FScoreOptionsOf(options)), classes, report);
      break;
    }
    case Metric::kGrasp: {
      std::vector<GraspImageResult> rows;
      int without_truth = 0;
      for (const Part& p : parts) AddGrasps(p.doc["state"], images, rows, without_truth);
      ReportGrasps(GraspEvaluationOf(std::move(rows), without_truth), report);
      break;
    }
    case Metric::kPrediction: {
      std::vector<std::pair<size_t, GraspPointSequence>> truth, predicted;
      for (const Part& p : parts) {
        AddSequences(Array(p.doc["state"], "truth"), truth);
        AddSequences(Array(p.doc["state"], "predicted"), predicted);
      }
      auto by_position = [](const auto& a, const auto& b) { return a.first < b.first; };
      std::sort(truth.begin(), truth.end(), by_position);
      std::sort(predicted.begin(), predicted.end(), by_position);
      std::vector<GraspPointSequence> t, q;
      for (auto& [position, s] : truth) t.push_back(std::move(s));
      for (auto& [position, s] : predicted) q.push_back(std::move(s));
      Result<PredictionEvaluation> e = EvaluatePredictions(t, q, options.detections.string(),
                                                           PredictionOptions{options.cm_per_px, options.lenient}, report);
      if (!e) throw Damaged{e.error().ToString()};
      ReportPredictions(*e, options.cm_per_px, report);
      break;
    }
    default: throw Damaged{fmt::format("metric {} is not sharded", MetricName(options.metric))};
  }
  return report;
}

}  // namespace

Status EvaluatePart(const EvalOptions& options, const Shard& shard, const fs::path& part_path, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  GRASPKIT_RETURN_IF_ERROR(shard.Validate());
  if (options.metric == Metric::kLatency)
    return Fail("--partial: metric latency is not sharded (it reads one timing log: evaluate it whole)");
  if (!options.plots.empty())
    return Fail("--partial: a part draws no plots; give --plots to one eval over the whole run");
  std::optional<tbb::global_control> thread_limit;
  if (options.threads > 0) thread_limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(options.threads));
  GRASPKIT_TRY(AtomicOutput out, AtomicOutput::Create(part_path, options.overwrite));

  PartContent part;
  part.config = OptionsJson(options);
  GRASPKIT_TRY(Json truth_print, Fingerprint(options.truth));
  GRASPKIT_TRY(Json detections_print, Fingerprint(options.detections));
  part.config["inputs"] = {{"truth", std::move(truth_print)}, {"detections", std::move(detections_print)}};
  if (options.metric == Metric::kPrediction) {
    GRASPKIT_RETURN_IF_ERROR(PredictionPart(options, shard, part));
  } else {
    GRASPKIT_RETURN_IF_ERROR(DetectionPart(options, shard, part));
  }
  Json doc;
  doc[kVersionKey] = kEvalPartialVersion;
  doc["config"] = part.config;
  doc["shard"] = ShardRecord(shard, part.config, part.items);
  doc["read"] = ReportJson(part.read);
  doc["state"] = std::move(part.state);
  GRASPKIT_RETURN_IF_ERROR(WriteFile(out.staging(), JsonText(doc) + "\n"));
  GRASPKIT_RETURN_IF_ERROR(out.Commit());

  report.Merge(part.read);
  const std::string run = doc["shard"]["run"].get<std::string>();
  report.text() += fmt::format("shard {} of run {}: {} of {} images evaluated, part written to {}\n", shard.ToString(),
                               run, part.items.size(), part.config["images"].get<size_t>(), part_path.string());
  report.figures()["metric"] = MetricName(options.metric);
  report.figures()["part"] = part_path.string();
  report.figures()["shard"] = shard.ToString();
  report.figures()["run"] = run;
  report.figures()["images"] = part.items.size();
  report.figures()["images_in_run"] = part.config["images"];
  return {};
}

bool IsEvaluationPart(const fs::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char head[256] = {};
  const size_t n = std::fread(head, 1, sizeof(head), f);
  std::fclose(f);
  // A part starts with its version key; blanks are skipped, so that one re-indented (jq)
  // is still known.
  std::string text;
  for (size_t i = 0; i < n; ++i)
    if (!std::isspace(static_cast<unsigned char>(head[i]))) text.push_back(head[i]);
  const std::string expected = std::string("{\"") + kVersionKey + "\":";
  return text.compare(0, expected.size(), expected) == 0;
}

Result<Report> MergeEvaluationParts(const std::vector<fs::path>& paths, int threads) {
  if (paths.empty()) return Fail("merge: no parts given");
  std::optional<tbb::global_control> thread_limit;
  if (threads > 0) thread_limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(threads));
  std::vector<Part> parts;
  for (const fs::path& path : paths) {
    GRASPKIT_TRY(Part part, ReadPart(path));
    parts.push_back(std::move(part));
  }
  GRASPKIT_RETURN_IF_ERROR(CheckParts(parts));
  try {
    return MergedReport(parts);
  } catch (const Damaged& d) {
    return Fail("merge: damaged or inconsistent parts: " + d.what);
  } catch (const nlohmann::json::exception& e) {
    return Fail(std::string("merge: damaged parts: ") + e.what());
  }
}

}  // namespace graspkit::infer
