// SPDX-License-Identifier: MIT
#include "depth/grasp3d_eval.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <type_traits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/files.h"
#include "depth/json_geometry.h"

namespace graspkit::depth {

namespace fs = std::filesystem;
using J = nlohmann::ordered_json;

namespace {

struct Item {
  std::string class_name;
  double box[4] = {0, 0, 0, 0};
  bool found = true;
  Eigen::Vector3d point, approach, normal;
  int order = 0;
  double top = 0;        // truth: top height
  bool free = true;      // truth: nothing rests on it
  bool visible = true;   // truth: the camera sees the grasp point
  int id = 0;            // truth id
  std::vector<int> rests_on;  // truth ids
  double time_ms = 0;
};

struct Image {
  std::vector<Item> items;
};

Result<J> Load(const fs::path& path) {
  GRASPKIT_TRY(std::string text, ReadFile(path));
  J doc = J::parse(text, nullptr, false);
  if (doc.is_discarded()) return Fail("not valid JSON", path);
  return doc;
}

Status Box(const J& node, const std::string& path, const std::string& where, double* box) {
  if (!node.is_array() || node.size() != 4) return Fail("expected a box [x0, y0, x1, y1]", path, where);
  for (int k = 0; k < 4; ++k) {
    GRASPKIT_TRY(box[k], NumberFrom(node[k], path, where + "[" + std::to_string(k) + "]"));
  }
  return {};
}

std::string Key(const std::string& image) { return fs::path(image).stem().string(); }

// Walks a file's `list` (scenes or images) of {image, objects: [...]} entries: each object
// (an object with a "class") reaches `visit` with its JSON path; objects it returns no
// item for are left out. Images are keyed by file stem.
using ObjectVisitor = std::function<Result<std::optional<Item>>(const J& object, const std::string& where)>;
Result<std::map<std::string, Image>> ReadEntries(const fs::path& path, const char* list, const char* what,
                                                 const ObjectVisitor& visit) {
  GRASPKIT_TRY(J doc, Load(path));
  if (!doc.is_object() || !doc.contains(list) || !doc[list].is_array())
    return Fail(fmt::format("a {} has \"{}\": [...]", what, list), path, "$");
  std::map<std::string, Image> out;
  for (size_t s = 0; s < doc[list].size(); ++s) {
    const J& entry = doc[list][s];
    const std::string where = fmt::format("$.{}[{}]", list, s);
    if (!entry.is_object() || !entry.contains("image") || !entry["image"].is_string() || !entry.contains("objects") ||
        !entry["objects"].is_array())
      return Fail("an entry has \"image\" and \"objects\"", path, where);
    Image image;
    for (size_t k = 0; k < entry["objects"].size(); ++k) {
      const J& o = entry["objects"][k];
      const std::string w = fmt::format("{}.objects[{}]", where, k);
      if (!o.is_object() || !o.contains("class") || !o["class"].is_string()) return Fail("an object has a \"class\"", path, w);
      GRASPKIT_TRY(std::optional<Item> item, visit(o, w));
      if (item) image.items.push_back(std::move(*item));
    }
    out[Key(entry["image"].get<std::string>())] = std::move(image);
  }
  return out;
}

// An optional member of `o` of type T (bool, int or number): `fallback` when absent, an
// error naming the place when it has another type.
template <typename T>
Result<T> Member(const J& o, const char* key, T fallback, const std::string& path, const std::string& where) {
  if (!o.contains(key) || o[key].is_null()) return fallback;
  const J& v = o[key];
  const bool ok = std::is_same_v<T, bool> ? v.is_boolean() : std::is_integral_v<T> ? v.is_number_integer() : v.is_number();
  if (!ok) return Fail(std::string("expected ") + (std::is_same_v<T, bool> ? "true or false" : "a number"), path,
                       where + "." + key);
  return v.get<T>();
}

Result<std::map<std::string, Image>> ReadTruth(const fs::path& path) {
  const std::string p = path.string();
  return ReadEntries(path, "scenes", "grasp truth file (graspkit scenes writes it)",
                     [&](const J& o, const std::string& w) -> Result<std::optional<Item>> {
    GRASPKIT_TRY(bool labelled, Member(o, "labelled", true, p, w));
    if (!labelled) return std::optional<Item>();
    Item item;
    item.class_name = o["class"].get<std::string>();
    if (!o.contains("box")) return Fail("an object has a \"box\"", path, w);
    GRASPKIT_RETURN_IF_ERROR(Box(o["box"], p, w + ".box", item.box));
    GRASPKIT_TRY(item.point, VectorFrom(o.value("grasp_camera_m", J()), p, w + ".grasp_camera_m"));
    GRASPKIT_TRY(item.approach, VectorFrom(o.value("approach_camera", J()), p, w + ".approach_camera"));
    GRASPKIT_TRY(item.normal, VectorFrom(o.value("normal_camera", J()), p, w + ".normal_camera"));
    GRASPKIT_TRY(item.top, NumberFrom(o.value("top_height_m", J()), p, w + ".top_height_m"));
    GRASPKIT_TRY(item.id, Member(o, "id", 0, p, w));
    GRASPKIT_TRY(item.order, Member(o, "order", 0, p, w));
    GRASPKIT_TRY(item.visible, Member(o, "grasp_visible", true, p, w));
    item.free = !o.contains("supports") || (o["supports"].is_array() && o["supports"].empty());
    GRASPKIT_TRY(int rests_on, Member(o, "rests_on", 0, p, w));
    if (rests_on > 0) item.rests_on.push_back(rests_on);
    return std::optional<Item>(std::move(item));
  });
}

Result<std::map<std::string, Image>> ReadGrasps(const fs::path& path) {
  const std::string p = path.string();
  return ReadEntries(path, "images", "grasps file (graspkit grasp writes it)",
                     [&](const J& o, const std::string& w) -> Result<std::optional<Item>> {
    if (!o.contains("box")) return std::optional<Item>();  // no region: never matched
    Item item;
    item.class_name = o["class"].get<std::string>();
    GRASPKIT_TRY(item.found, Member(o, "found", false, p, w));
    GRASPKIT_TRY(item.time_ms, Member(o, "time_ms", 0.0, p, w));
    GRASPKIT_RETURN_IF_ERROR(Box(o["box"], p, w + ".box", item.box));
    if (item.found) {
      GRASPKIT_TRY(item.point, VectorFrom(o.value("point_camera_m", J()), p, w + ".point_camera_m"));
      GRASPKIT_TRY(item.approach, VectorFrom(o.value("approach", J()), p, w + ".approach"));
      GRASPKIT_TRY(item.normal, VectorFrom(o.value("normal", J()), p, w + ".normal"));
      GRASPKIT_TRY(item.order, Member(o, "order", 0, p, w));
    }
    return std::optional<Item>(std::move(item));
  });
}

double BoxIou(const double* a, const double* b) {
  const double w = std::min(a[2], b[2]) - std::max(a[0], b[0]), h = std::min(a[3], b[3]) - std::max(a[1], b[1]);
  if (w <= 0 || h <= 0) return 0;
  const double inter = w * h;
  return inter / ((a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter);
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

struct Stats {
  std::vector<double> error_mm, approach_deg, normal_deg;
  int64_t truth = 0, found = 0, success = 0;
  int64_t hidden = 0, hidden_found = 0;  // truth grasp points the camera cannot see
  std::vector<double> hidden_error_mm;
};

J Summary(const std::vector<double>& v) {
  if (v.empty()) return J{{"mean", nullptr}, {"median", nullptr}, {"max", nullptr}};
  std::vector<double> s = v;
  std::sort(s.begin(), s.end());
  double mean = 0;
  for (double x : s) mean += x;
  mean /= static_cast<double>(s.size());
  const double median = s.size() % 2 ? s[s.size() / 2] : (s[s.size() / 2 - 1] + s[s.size() / 2]) / 2;
  return J{{"mean", Rounded(mean, 1e-6)}, {"median", Rounded(median, 1e-6)}, {"max", Rounded(s.back(), 1e-6)}};
}

J StatsJson(const Stats& s) {
  return J{{"truth_objects", s.truth},
           {"found", s.found},
           {"found_share", s.truth ? Rounded(static_cast<double>(s.found) / s.truth, 1e-9) : 0.0},
           {"success", s.success},
           {"success_rate", s.truth ? Rounded(static_cast<double>(s.success) / s.truth, 1e-9) : 0.0},
           {"position_error_mm", Summary(s.error_mm)},
           {"approach_error_deg", Summary(s.approach_deg)},
           {"normal_error_deg", Summary(s.normal_deg)},
           {"hidden_grasps", {{"truth_objects", s.hidden}, {"found", s.hidden_found}, {"position_error_mm", Summary(s.hidden_error_mm)}}}};
}

std::string Cell(const J& v, const char* format = "{:.2f}") {
  return v.is_number() ? fmt::format(fmt::runtime(format), v.get<double>()) : std::string("-");
}

}  // namespace

Status EvaluateGrasp3d(const Grasp3dOptions& options, Report& report) {
  if (!(options.tolerance_m > 0)) return Fail("--tolerance-mm must be positive");
  GRASPKIT_TRY(auto truth, ReadTruth(options.truth));
  GRASPKIT_TRY(auto predicted, ReadGrasps(options.grasps));
  std::map<std::string, Stats> per_class;
  Stats all;
  int64_t pairs = 0, pairs_right = 0, support_pairs = 0, support_right = 0, scenes_ordered = 0, first_free = 0;
  double tau_sum = 0;
  int64_t tau_scenes = 0, unmatched_predictions = 0, missing_images = 0;
  std::vector<double> times;
  for (const auto& [name, image] : predicted)
    for (const Item& p : image.items)
      if (p.found) times.push_back(p.time_ms);
  for (const auto& [name, truth_image] : truth) {
    auto it = predicted.find(name);
    const std::vector<Item> none;
    const std::vector<Item>& preds = it == predicted.end() ? none : it->second.items;
    if (it == predicted.end()) ++missing_images;
    // Greedy matching by box IoU, same class.
    std::vector<std::tuple<double, size_t, size_t>> candidates;
    for (size_t t = 0; t < truth_image.items.size(); ++t)
      for (size_t p = 0; p < preds.size(); ++p) {
        if (preds[p].class_name != truth_image.items[t].class_name) continue;
        const double iou = BoxIou(truth_image.items[t].box, preds[p].box);
        if (iou >= options.match_iou) candidates.emplace_back(iou, t, p);
      }
    std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
      return std::get<0>(a) != std::get<0>(b) ? std::get<0>(a) > std::get<0>(b) : std::tie(std::get<1>(a), std::get<2>(a)) < std::tie(std::get<1>(b), std::get<2>(b));
    });
    std::vector<int> match(truth_image.items.size(), -1);
    std::vector<bool> used(preds.size(), false);
    for (const auto& [iou, t, p] : candidates) {
      if (match[t] >= 0 || used[p]) continue;
      match[t] = static_cast<int>(p), used[p] = true;
    }
    for (size_t p = 0; p < preds.size(); ++p) unmatched_predictions += !used[p];
    std::map<int, int> predicted_order;  // truth id -> predicted order
    for (size_t t = 0; t < truth_image.items.size(); ++t) {
      const Item& truth_item = truth_image.items[t];
      Stats& cls = per_class[truth_item.class_name];
      const bool found = match[t] >= 0 && preds[match[t]].found;
      if (!truth_item.visible || !truth_item.free) {
        // Out of view, under another object or carrying one: scored apart, it cannot be
        // grasped now (the robot takes what rests on it first).
        for (Stats* s : {&cls, &all}) {
          ++s->hidden;
          if (found) ++s->hidden_found, s->hidden_error_mm.push_back((preds[match[t]].point - truth_item.point).norm() * 1000);
        }
        if (found && preds[match[t]].order > 0) predicted_order[truth_item.id] = preds[match[t]].order;
        continue;
      }
      ++cls.truth, ++all.truth;
      if (!found) continue;
      const Item& pred = preds[match[t]];
      ++cls.found, ++all.found;
      const double error_mm = (pred.point - truth_item.point).norm() * 1000;
      const double approach = AngleDeg(pred.approach, truth_item.approach), normal = AngleDeg(pred.normal, truth_item.normal);
      for (Stats* s : {&cls, &all}) {
        s->error_mm.push_back(error_mm), s->approach_deg.push_back(approach), s->normal_deg.push_back(normal);
        s->success += error_mm <= options.tolerance_m * 1000;
      }
      if (pred.order > 0) predicted_order[truth_item.id] = pred.order;
    }
    // Pick order over the matched, ordered objects.
    std::vector<const Item*> ordered;
    for (const Item& t : truth_image.items)
      if (predicted_order.count(t.id)) ordered.push_back(&t);
    int64_t concordant = 0, discordant = 0;
    for (size_t a = 0; a < ordered.size(); ++a) {
      for (size_t b = a + 1; b < ordered.size(); ++b) {
        const Item& x = *ordered[a];
        const Item& y = *ordered[b];
        const bool pred_x_first = predicted_order[x.id] < predicted_order[y.id];
        if (x.top != y.top) {
          const bool true_x_first = x.top > y.top;
          (true_x_first == pred_x_first ? concordant : discordant) += 1;
          if (std::abs(x.top - y.top) > options.order_margin_m) ++pairs, pairs_right += true_x_first == pred_x_first;
        }
        const bool x_on_y = std::count(x.rests_on.begin(), x.rests_on.end(), y.id) > 0;
        const bool y_on_x = std::count(y.rests_on.begin(), y.rests_on.end(), x.id) > 0;
        if (x_on_y || y_on_x) ++support_pairs, support_right += x_on_y == pred_x_first;
      }
    }
    if (concordant + discordant > 0) tau_sum += static_cast<double>(concordant - discordant) / (concordant + discordant), ++tau_scenes;
    if (!ordered.empty()) {
      ++scenes_ordered;
      const Item* first = *std::min_element(ordered.begin(), ordered.end(), [&](const Item* a, const Item* b) {
        return predicted_order[a->id] < predicted_order[b->id];
      });
      first_free += first->free;
    }
  }
  double tmin = 0, tmax = 0, tmean = 0;
  if (!times.empty()) {
    tmin = *std::min_element(times.begin(), times.end()), tmax = *std::max_element(times.begin(), times.end());
    for (double t : times) tmean += t;
    tmean /= static_cast<double>(times.size());
  }
  J classes = J::object();
  for (const auto& [name, s] : per_class) classes[name] = StatsJson(s);
  J order = {{"pairs", pairs},
             {"pairwise_accuracy", pairs ? J(Rounded(static_cast<double>(pairs_right) / pairs, 1e-9)) : J(nullptr)},
             {"support_pairs", support_pairs},
             {"support_accuracy", support_pairs ? J(Rounded(static_cast<double>(support_right) / support_pairs, 1e-9)) : J(nullptr)},
             {"kendall_tau", tau_scenes ? J(Rounded(tau_sum / tau_scenes, 1e-9)) : J(nullptr)},
             {"first_pick_free_share", scenes_ordered ? J(Rounded(static_cast<double>(first_free) / scenes_ordered, 1e-9)) : J(nullptr)},
             {"order_margin_m", options.order_margin_m}};
  J& f = report.figures();
  f["metric"] = "grasp3d";
  f["tolerance_mm"] = options.tolerance_m * 1000;
  f["all"] = StatsJson(all);
  f["classes"] = classes;
  f["pick_order"] = order;
  f["time_ms"] = {{"min", Rounded(tmin, 1e-6)}, {"mean", Rounded(tmean, 1e-6)}, {"max", Rounded(tmax, 1e-6)}};
  f["unmatched_predictions"] = unmatched_predictions;
  f["images_without_predictions"] = missing_images;
  if (missing_images) report.Warn(fmt::format("{} truth images have no entry in the grasps file (their objects count as not found)", missing_images));

  std::string text = fmt::format("grasp3d: {} truth objects free to pick with a visible grasp point, tolerance {:.1f} mm "
                                 "({} more carry another object or have their grasp point hidden or out of view: {} found, "
                                 "error median {} mm)\n",
                                 all.truth, options.tolerance_m * 1000, all.hidden, all.hidden_found,
                                 Cell(Summary(all.hidden_error_mm)["median"]));
  text += fmt::format("{:<14} {:>6} {:>8} {:>9} {:>9} {:>9} {:>9} {:>10} {:>10}\n", "class", "truth", "found%", "mean mm",
                      "median", "max mm", "success%", "approach°", "normal°");
  auto row = [&](const std::string& name, const Stats& s) {
    const J j = StatsJson(s);
    text += fmt::format("{:<14} {:>6} {:>8.1f} {:>9} {:>9} {:>9} {:>9.1f} {:>10} {:>10}\n", name, s.truth,
                        100 * j["found_share"].get<double>(), Cell(j["position_error_mm"]["mean"]),
                        Cell(j["position_error_mm"]["median"]), Cell(j["position_error_mm"]["max"]),
                        100 * j["success_rate"].get<double>(), Cell(j["approach_error_deg"]["mean"]),
                        Cell(j["normal_error_deg"]["mean"]));
  };
  for (const auto& [name, s] : per_class) row(name, s);
  row("all", all);
  text += fmt::format("pick order: pairwise accuracy {} over {} pairs (tops > {:.0f} mm apart), support pairs {} of {}, "
                      "Kendall tau {}, first pick free in {} of scenes\n",
                      Cell(order["pairwise_accuracy"], "{:.4f}"), pairs, options.order_margin_m * 1000,
                      Cell(order["support_accuracy"], "{:.4f}"), support_pairs, Cell(order["kendall_tau"], "{:.4f}"),
                      Cell(order["first_pick_free_share"], "{:.4f}"));
  text += fmt::format("time per object: min {:.4f} ms, mean {:.4f} ms, max {:.4f} ms\n", tmin, tmean, tmax);
  report.text() = text;
  return {};
}

}  // namespace graspkit::depth
