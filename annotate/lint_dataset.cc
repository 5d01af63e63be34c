// SPDX-License-Identifier: MIT
#include "annotate/lint_dataset.h"

#include <algorithm>
#include <map>
#include <set>
#include <string_view>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "annotate/detection_match.h"
#include "core/geometry_ops.h"

namespace graspkit::annotate {
namespace {

bool Overlap(const Box& a, const Box& b) {
  return std::min(a.x1, b.x1) > std::max(a.x0, b.x0) && std::min(a.y1, b.y1) > std::max(a.y0, b.y0);
}

void CheckClasses(const LintSource& source, const DatasetCheckOptions& options, std::vector<Finding>& out) {
  const Dataset& d = source.dataset;
  const std::string dataset_file = source.path.generic_string();
  std::map<std::string, int64_t> instances;
  for (const Category& c : d.categories) instances[c.name] = 0;
  for (const std::string& name : options.class_names) instances[name] += 0;
  const std::set<std::string> listed(options.class_names.begin(), options.class_names.end());
  std::map<int, int64_t> by_id;  // counted by id, named once per class below
  for (size_t i = 0; i < d.samples.size(); ++i) {
    for (size_t k = 0; k < d.samples[i].objects.size(); ++k) {
      ++by_id[d.samples[i].objects[k].category_id];
      if (listed.empty()) continue;
      const std::string name = d.CategoryName(d.samples[i].objects[k].category_id);
      if (listed.count(name)) continue;
      const std::string nearest = NearestName(name, options.class_names);
      out.push_back(Finding{Severity::kError, "unknown-class", source.label_file[i], source.object_where[i][k],
                            "class '" + name + "' is not in the class list" +
                                (nearest.empty() ? std::string(" (no listed name is close)") : " (did you mean '" + nearest + "'?)"),
                            false});
    }
  }
  for (const auto& [id, n] : by_id) instances[d.CategoryName(id)] += n;
  if (options.min_instances <= 0) return;
  for (const auto& [name, n] : instances) {
    if (n >= options.min_instances) continue;
    if (!listed.empty() && !listed.count(name)) continue;  // already reported as unknown
    out.push_back(Finding{Severity::kWarning, "rare-class", dataset_file, "class '" + name + "'",
                          fmt::format("class '{}' has {} instance{} (fewer than {})", name, n, n == 1 ? "" : "s",
                                      options.min_instances),
                          false});
  }
}

void CheckSplits(const LintSource& source, std::vector<Finding>& out) {
  std::map<std::string_view, std::vector<size_t>> by_image;  // views: the samples outlive it
  for (size_t i = 0; i < source.dataset.samples.size(); ++i)
    by_image[source.dataset.samples[i].image_path].push_back(i);
  for (const auto& [image, samples] : by_image) {
    for (size_t n = 1; n < samples.size(); ++n) {
      const Sample& first = source.dataset.samples[samples[0]];
      const Sample& again = source.dataset.samples[samples[n]];
      if (first.split == again.split || image.empty()) continue;
      out.push_back(Finding{Severity::kError, "sample-in-two-splits", source.label_file[samples[n]],
                            source.image_where[samples[n]],
                            fmt::format("image '{}' is in split '{}' here and in '{}' ({})", image, again.split, first.split,
                                        source.label_file[samples[0]]),
                            false});
    }
  }
}

// LabelMe makes one instance per (label, group_id): one group_id over different labels
// stays several objects, which is rarely what the labeller meant.
void CheckGroups(const LintSource& source, size_t i, std::vector<Finding>& out) {
  const Sample& s = source.dataset.samples[i];
  std::map<int, size_t> first_of_group;
  for (size_t k = 0; k < s.objects.size(); ++k) {
    const Object& o = s.objects[k];
    if (!o.group_id) continue;
    auto [it, fresh] = first_of_group.emplace(*o.group_id, k);
    if (fresh || s.objects[it->second].category_id == o.category_id) continue;
    out.push_back(Finding{
        Severity::kWarning, "group-mixes-labels", source.label_file[i], source.object_where[i][k],
        fmt::format("group_id {} joins label '{}' here and '{}' at {}: LabelMe makes one instance per (label, group_id), "
                    "so they stay separate objects",
                    *o.group_id, source.dataset.CategoryName(o.category_id),
                    source.dataset.CategoryName(s.objects[it->second].category_id), source.object_where[i][it->second]),
        false});
  }
}

}  // namespace

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string NearestName(const std::string& name, const std::vector<std::string>& known) {
  const int limit = std::max<int>(2, static_cast<int>(name.size()) / 3);
  std::string best;
  int best_distance = limit + 1;
  for (const std::string& k : known) {
    const int d = EditDistance(name, k);
    if (d < best_distance) {
      best = k;
      best_distance = d;
    }
  }
  return best;
}

std::vector<size_t> DuplicateObjects(const std::vector<Object>& objects, double iou, int width, int height,
                                     std::vector<size_t>* earlier) {
  std::vector<size_t> out;
  std::vector<Box> boxes;
  for (const Object& o : objects) boxes.push_back(BoundingBox(o.geometry));
  for (size_t k = 1; k < objects.size(); ++k) {
    for (size_t j = 0; j < k; ++j) {
      if (objects[j].category_id != objects[k].category_id) continue;
      if (std::find(out.begin(), out.end(), j) != out.end()) continue;
      if (!Overlap(boxes[j], boxes[k])) continue;  // IoU 0 without rasterising
      if (GeometryIou(objects[j].geometry, objects[k].geometry, width, height) < iou) continue;
      out.push_back(k);
      if (earlier) earlier->push_back(j);
      break;
    }
  }
  return out;
}

void CheckDataset(const LintSource& source, const DatasetCheckOptions& options,
                  const std::vector<std::pair<int, int>>& image_sizes, std::vector<Finding>& out) {
  CheckClasses(source, options, out);
  CheckSplits(source, out);
  // Each sample on its own, in parallel; findings kept in sample order.
  std::vector<std::vector<Finding>> per_sample(source.dataset.samples.size());
  tbb::parallel_for(size_t{0}, per_sample.size(), [&](size_t i) {
    std::vector<Finding>& found = per_sample[i];
    const Sample& s = source.dataset.samples[i];
    if (s.objects.empty())
      found.push_back(Finding{Severity::kWarning, "no-objects", source.label_file[i], "",
                              "no objects (a background image)", false});
    std::vector<size_t> earlier;
    const std::vector<size_t> duplicates =
        DuplicateObjects(s.objects, options.duplicate_iou, image_sizes[i].first, image_sizes[i].second, &earlier);
    for (size_t n = 0; n < duplicates.size(); ++n) {
      const size_t k = duplicates[n], j = earlier[n];
      found.push_back(Finding{Severity::kWarning, "duplicate-object", source.label_file[i], source.object_where[i][k],
                              fmt::format("duplicates the '{}' at {} (IoU {:.3f} >= {})",
                                          source.dataset.CategoryName(s.objects[k].category_id), source.object_where[i][j],
                                          GeometryIou(s.objects[j].geometry, s.objects[k].geometry, image_sizes[i].first,
                                                      image_sizes[i].second),
                                          options.duplicate_iou),
                              true});
    }
    if (source.format == formats::Format::kLabelMe) CheckGroups(source, i, found);
  });
  for (const std::vector<Finding>& found : per_sample) out.insert(out.end(), found.begin(), found.end());
}

}  // namespace graspkit::annotate
