// SPDX-License-Identifier: MIT
#include "annotate/split_plan.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "core/random.h"

namespace graspkit::annotate {
namespace {

// What is split: one sample, or every sample of one --group-by key.
struct Unit {
  std::string key;
  std::vector<size_t> samples;
  std::vector<int64_t> classes;  // instances per class index (last index = "no objects")
};

bool ValidName(const std::string& name) {
  if (name.empty()) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  });
}

std::string GroupKey(const std::string& file_name, const std::regex& pattern, bool& matched) {
  std::smatch m;
  matched = std::regex_search(file_name, m, pattern);
  if (!matched) return "\x01" + file_name;  // its own group, never equal to a real key
  return m.size() > 1 ? m[1].str() : m[0].str();
}

// Fisher-Yates with the project's platform-independent stream.
template <typename T>
void Shuffle(std::vector<T>& items, uint64_t seed) {
  RandomStream rng(seed, "split");
  for (size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[rng.UniformInt(0, i - 1)]);
}

// The split with the most room left that can take `size` samples; with none, the one
// with the most room (a group larger than any remaining room overfills it least).
int RoomiestSplit(const std::vector<int64_t>& room, int64_t size, const std::vector<bool>* allowed = nullptr) {
  int best = -1;
  for (int j = 0; j < static_cast<int>(room.size()); ++j) {
    if (room[j] < size || (allowed && !(*allowed)[j])) continue;
    if (best < 0 || room[j] > room[best]) best = j;
  }
  if (best >= 0) return best;
  return static_cast<int>(std::max_element(room.begin(), room.end()) - room.begin());
}

// Iterative stratification (Sechidis et al. 2011) under exact sample capacities: take
// the class with the fewest unassigned instances and give each unit holding it to the
// split whose share of that class is furthest below its target. Once every split has
// its whole-instance share, the last fractional instances go where room exceeds the
// demand still to come, so that the most common class is not left to absorb every
// other class's rounding when the rooms run out.
void AssignStratified(const std::vector<Unit>& units, const std::vector<double>& ratios,
                      std::vector<int64_t>& room, std::vector<int>& split_of_unit) {
  const size_t classes = units.empty() ? 0 : units[0].classes.size();
  const int splits = static_cast<int>(ratios.size());
  std::vector<int64_t> remaining(classes, 0);
  for (const Unit& u : units)
    for (size_t c = 0; c < classes; ++c) remaining[c] += u.classes[c];
  std::vector<std::vector<double>> deficit(classes, std::vector<double>(splits));
  for (size_t c = 0; c < classes; ++c)
    for (int j = 0; j < splits; ++j) deficit[c][j] = ratios[j] * static_cast<double>(remaining[c]);
  auto balance = [&](int j) {  // room left minus the demand still expected in split j
    double demand = 0;
    for (size_t c = 0; c < classes; ++c)
      if (remaining[c] > 0) demand += std::max(deficit[c][j], 0.0);
    return static_cast<double>(room[j]) - demand;
  };

  for (;;) {
    int rarest = -1;
    for (size_t c = 0; c < classes; ++c)
      if (remaining[c] > 0 && (rarest < 0 || remaining[c] < remaining[rarest])) rarest = static_cast<int>(c);
    if (rarest < 0) break;
    const std::vector<double>& want = deficit[rarest];
    for (size_t u = 0; u < units.size(); ++u) {
      if (split_of_unit[u] >= 0 || units[u].classes[rarest] == 0) continue;
      const int64_t size = static_cast<int64_t>(units[u].samples.size());
      const bool whole_share_left =
          std::any_of(want.begin(), want.end(), [](double d) { return d >= 1.0 - 1e-9; });
      int best = -1;
      double best_score = 0;
      for (int j = 0; j < splits; ++j) {
        if (room[j] < size || want[j] <= 1e-9) continue;
        const double score = whole_share_left ? want[j] : balance(j);
        if (best < 0 || score > best_score + 1e-9 ||
            (std::abs(score - best_score) <= 1e-9 && room[j] > room[best])) {
          best = j;
          best_score = score;
        }
      }
      if (best < 0) best = RoomiestSplit(room, size);
      split_of_unit[u] = best;
      room[best] -= size;
      for (size_t c = 0; c < classes; ++c) {
        deficit[c][best] -= static_cast<double>(units[u].classes[c]);
        remaining[c] -= units[u].classes[c];
      }
    }
  }
}

}  // namespace

Status SplitOptions::Validate() const {
  if (ratios.empty()) return Fail("split options: ratios is empty; give one fraction per split, e.g. 0.8,0.2");
  double sum = 0;
  for (size_t i = 0; i < ratios.size(); ++i) {
    if (!(ratios[i] > 0) || !std::isfinite(ratios[i]))
      return Fail(fmt::format("split options: ratios[{}] = {} must be a fraction > 0", i, ratios[i]));
    sum += ratios[i];
  }
  if (std::abs(sum - 1.0) > 1e-6)
    return Fail(fmt::format("split options: ratios add up to {}, must add up to 1", sum));
  if (!names.empty() && names.size() != ratios.size())
    return Fail(fmt::format("split options: {} names for {} ratios; give one name per ratio", names.size(),
                            ratios.size()));
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (!ValidName(name))
      return Fail("split options: name '" + name + "' must be non-empty letters, digits, '-' or '_'");
    if (!seen.insert(name).second) return Fail("split options: name '" + name + "' given twice");
  }
  if (!group_by.empty()) {
    try {
      std::regex check(group_by, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      return Fail("split options: group_by '" + group_by + "' is not a valid regex: " + e.what());
    }
  }
  return {};
}

std::vector<std::string> SplitOptions::EffectiveNames() const {
  if (!names.empty()) return names;
  if (ratios.size() == 2) return {"train", "test"};
  if (ratios.size() == 3) return {"train", "val", "test"};
  std::vector<std::string> out;
  for (size_t i = 0; i < ratios.size(); ++i) out.push_back("split" + std::to_string(i + 1));
  return out;
}

std::vector<int64_t> ExactCounts(const std::vector<double>& ratios, int64_t total) {
  std::vector<int64_t> counts(ratios.size());
  std::vector<std::pair<double, size_t>> remainders;
  int64_t given = 0;
  for (size_t i = 0; i < ratios.size(); ++i) {
    const double exact = ratios[i] * static_cast<double>(total);
    counts[i] = static_cast<int64_t>(std::floor(exact + 1e-9));
    given += counts[i];
    remainders.push_back({exact - static_cast<double>(counts[i]), i});
  }
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first + 1e-12; });
  for (size_t k = 0; given < total; ++k, ++given) ++counts[remainders[k % remainders.size()].second];
  return counts;
}

Result<SplitPlan> PlanSplit(const Dataset& dataset, const SplitOptions& options) {
  GRASPKIT_RETURN_IF_ERROR(options.Validate());
  SplitPlan plan;
  plan.names = options.EffectiveNames();
  const size_t splits = plan.names.size();

  // Class rows: the dataset's categories, then ids no category names, then "no objects".
  std::map<int, size_t> class_index;
  for (const Category& c : dataset.categories) {
    class_index.emplace(c.id, plan.class_names.size());
    plan.class_names.push_back(c.name);
  }
  for (const Sample& s : dataset.samples)
    for (const Object& o : s.objects)
      if (class_index.emplace(o.category_id, plan.class_names.size()).second)
        plan.class_names.push_back(dataset.CategoryName(o.category_id));
  const size_t classes = plan.class_names.size() + 1;

  std::regex pattern;
  if (!options.group_by.empty()) pattern = std::regex(options.group_by, std::regex::ECMAScript);
  std::map<std::string, Unit> by_key;
  for (size_t i = 0; i < dataset.samples.size(); ++i) {
    const Sample& s = dataset.samples[i];
    std::string key = s.image_path;
    if (!options.group_by.empty()) {
      bool matched = true;
      key = GroupKey(std::filesystem::path(s.image_path).filename().string(), pattern, matched);
      if (!matched) {
        ++plan.unmatched_names;
        key += "\x02" + s.image_path;
      }
    }
    Unit& unit = by_key[key];
    if (unit.samples.empty()) {
      unit.key = key;
      unit.classes.assign(classes, 0);
    }
    unit.samples.push_back(i);
    for (const Object& o : s.objects) ++unit.classes[class_index.at(o.category_id)];
    if (s.objects.empty()) ++unit.classes[classes - 1];
  }
  std::vector<Unit> units;  // key order: independent of the dataset's sample order
  for (auto& [key, unit] : by_key) units.push_back(std::move(unit));
  plan.groups = static_cast<int64_t>(units.size());
  Shuffle(units, options.seed);

  plan.target_samples = ExactCounts(options.ratios, static_cast<int64_t>(dataset.samples.size()));
  std::vector<int64_t> room = plan.target_samples;
  std::vector<int> split_of_unit(units.size(), -1);
  if (options.stratify) {
    AssignStratified(units, options.ratios, room, split_of_unit);
  } else {
    // Largest groups first (stable: equal sizes keep the shuffled order).
    std::vector<size_t> order(units.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return units[a].samples.size() > units[b].samples.size(); });
    for (size_t u : order) {
      const int64_t size = static_cast<int64_t>(units[u].samples.size());
      split_of_unit[u] = RoomiestSplit(room, size);
      room[split_of_unit[u]] -= size;
    }
  }

  plan.split_of_sample.assign(dataset.samples.size(), -1);
  plan.samples.assign(splits, 0);
  plan.instances.assign(plan.class_names.size(), std::vector<int64_t>(splits, 0));
  for (size_t u = 0; u < units.size(); ++u) {
    const int j = split_of_unit[u];
    plan.samples[j] += static_cast<int64_t>(units[u].samples.size());
    for (size_t c = 0; c + 1 < classes; ++c) plan.instances[c][j] += units[u].classes[c];
    for (size_t i : units[u].samples) plan.split_of_sample[i] = j;
  }
  return plan;
}

void DescribePlan(const SplitPlan& plan, Report& report) {
  nlohmann::ordered_json splits = nlohmann::ordered_json::array();
  std::string& text = report.text();
  text += fmt::format("{:<24}", "split");
  for (const std::string& name : plan.names) text += fmt::format(" {:>10}", name);
  text += fmt::format("\n{:<24}", "samples");
  for (size_t j = 0; j < plan.names.size(); ++j) text += fmt::format(" {:>10}", plan.samples[j]);
  text += fmt::format("\n{:<24}", "  target");
  for (size_t j = 0; j < plan.names.size(); ++j) text += fmt::format(" {:>10}", plan.target_samples[j]);
  text += "\n";
  for (size_t c = 0; c < plan.class_names.size(); ++c) {
    text += fmt::format("{:<24}", plan.class_names[c]);
    for (size_t j = 0; j < plan.names.size(); ++j) text += fmt::format(" {:>10}", plan.instances[c][j]);
    text += "\n";
  }
  for (size_t j = 0; j < plan.names.size(); ++j) {
    nlohmann::ordered_json split;
    split["name"] = plan.names[j];
    split["samples"] = plan.samples[j];
    split["target_samples"] = plan.target_samples[j];
    nlohmann::ordered_json per_class = nlohmann::ordered_json::object();
    for (size_t c = 0; c < plan.class_names.size(); ++c) per_class[plan.class_names[c]] = plan.instances[c][j];
    split["instances"] = per_class;
    splits.push_back(split);
  }
  report.figures()["splits"] = splits;
  report.figures()["groups"] = plan.groups;
  if (plan.unmatched_names > 0) {
    report.Count("image names not matched by --group-by (each kept as its own group)", plan.unmatched_names);
  }
}

}  // namespace graspkit::annotate
