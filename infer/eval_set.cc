// SPDX-License-Identifier: MIT
#include "infer/eval_set.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include <fmt/format.h>

#include "infer/overlap.h"

namespace graspkit::infer {
namespace {

bool Finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

std::string SizeProblem(const char* what, double w, double h) {
  if (w < 0 || h < 0) return fmt::format("{} has a negative size ({} x {})", what, w, h);
  return {};
}

struct GeometryChecker {
  std::string operator()(const Box& b) const {
    if (!Finite({b.x0, b.y0, b.x1, b.y1})) return "box has a non-finite coordinate";
    return SizeProblem("box", b.Width(), b.Height());
  }
  std::string operator()(const RotatedBox& b) const {
    if (!Finite({b.cx, b.cy, b.w, b.h, b.angle_rad})) return "rotated box has a non-finite field";
    return SizeProblem("rotated box", b.w, b.h);
  }
  std::string operator()(const Polygon& p) const {
    if (p.rings.empty()) return "polygon has no ring";
    for (size_t i = 0; i < p.rings.size(); ++i) {
      if (p.rings[i].size() < 3)
        return fmt::format("polygon ring {} has {} points (at least 3 needed)", i, p.rings[i].size());
      for (const Point& q : p.rings[i])
        if (!Finite({q.x, q.y})) return fmt::format("polygon ring {} has a non-finite point", i);
    }
    return {};
  }
  std::string operator()(const Mask& m) const {
    double total = std::accumulate(m.counts.begin(), m.counts.end(), 0.0);
    if (m.height < 0 || m.width < 0 || total != double(m.height) * m.width)
      return fmt::format("mask counts add up to {}, not {} x {}", total, m.height, m.width);
    return {};
  }
  std::string operator()(const Grasp& g) const {
    if (!Finite({g.cx, g.cy, g.opening, g.jaw, g.angle_rad})) return "grasp has a non-finite field";
    return SizeProblem("grasp", g.opening, g.jaw);
  }
  std::string operator()(const Circle& c) const {
    if (!Finite({c.centre.x, c.centre.y, c.radius})) return "circle has a non-finite field";
    return c.radius < 0 ? fmt::format("circle has a negative radius ({})", c.radius) : std::string();
  }
  std::string operator()(const Polyline&) const { return {}; }
  std::string operator()(const PointSet&) const { return {}; }
};

// Where a sample's images are found: by COCO id or by stem.
class ImageIndex {
 public:
  explicit ImageIndex(const Dataset& truth) {
    by_id_ = !truth.samples.empty() &&
             std::all_of(truth.samples.begin(), truth.samples.end(),
                         [](const Sample& s) { return s.source_id.has_value(); });
    order_.resize(truth.samples.size());
    std::iota(order_.begin(), order_.end(), 0);
    if (by_id_)
      std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
        return *truth.samples[a].source_id < *truth.samples[b].source_id;
      });
    for (int i = 0; i < int(order_.size()); ++i) {
      const Sample& s = truth.samples[order_[i]];
      if (by_id_) ids_.emplace(*s.source_id, i);
      auto [it, fresh] = stems_.emplace(s.Stem(), i);
      if (!fresh) it->second = kAmbiguous;
    }
  }
  const std::vector<int>& order() const { return order_; }

  // Index in evaluation order, kUnknown or kAmbiguous.
  int Find(const Sample& s) const {
    if (by_id_ && s.source_id) {
      auto it = ids_.find(*s.source_id);
      return it == ids_.end() ? kUnknown : it->second;
    }
    auto it = stems_.find(s.Stem());
    return it == stems_.end() ? kUnknown : it->second;
  }
  static std::string Key(const Sample& s) {
    return s.image_path.empty() && s.source_id ? std::to_string(*s.source_id) : s.Stem();
  }
  static constexpr int kUnknown = -1, kAmbiguous = -2;

 private:
  bool by_id_ = false;
  std::vector<int> order_;
  std::unordered_map<int64_t, int> ids_;
  std::unordered_map<std::string, int> stems_;
};

}  // namespace

namespace {

EvalObject Entry(const Object& o, int image, int category, int index, double score) {
  return EvalObject{&o, &o.geometry, o.bbox ? *o.bbox : EnclosingBox(o.geometry), image, category, index, score};
}

// Classes, images and truths: the part of an EvalSet that depends on the truth only.
// Fills `class_of_id` (truth category id -> class index).
EvalSet TruthSide(const Dataset& truth, const ImageIndex& images, std::unordered_map<int, int>& class_of_id) {
  EvalSet set;
  // Classes: the listed categories by id, then ids objects use without a listing.
  std::vector<int> ids;
  for (const Category& c : truth.categories) ids.push_back(c.id);
  for (const Sample& s : truth.samples)
    for (const Object& o : s.objects) ids.push_back(o.category_id);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (int id : ids) {
    class_of_id.emplace(id, int(set.classes.size()));
    set.classes.push_back(truth.CategoryName(id));
    set.class_ids.push_back(id);
  }
  set.truths.reserve(truth.ObjectCount());
  for (int i : images.order()) {
    const Sample& s = truth.samples[i];
    int image = int(set.images.size());
    set.images.push_back(&s);
    for (int k = 0; k < int(s.objects.size()); ++k)
      set.truths.push_back(Entry(s.objects[k], image, class_of_id.at(s.objects[k].category_id), k, 1.0));
  }
  return set;
}

std::string ScoreProblem(std::optional<double> score, bool any_finite) {
  if (!score) return "detection has no score";
  if (any_finite && !std::isfinite(*score)) return fmt::format("score {} is not a finite number", *score);
  if (!any_finite && !(*score >= 0 && *score <= 1)) return fmt::format("score {} is outside [0, 1]", *score);
  return {};
}

// A detection's first problem (score, then geometry), empty when it is sound; `score_bad`
// tells which kind it was.
std::string DetectionProblem(std::optional<double> score, const Geometry& geometry, bool any_finite_score,
                             bool& score_bad) {
  std::string problem = ScoreProblem(score, any_finite_score);
  score_bad = !problem.empty();
  return score_bad ? problem : GeometryProblem(geometry);
}

void SortByImage(std::vector<EvalObject>& detections) {
  auto by_image = [](const EvalObject& a, const EvalObject& b) { return a.image < b.image; };
  if (!std::is_sorted(detections.begin(), detections.end(), by_image))
    std::stable_sort(detections.begin(), detections.end(), by_image);
}

// What lenient reading skipped, counted into the report at the end.
struct Skipped {
  int64_t image = 0, category = 0, score = 0, geometry = 0;
  void CountInto(Report& report) const {
    report.Count("detections skipped: image not in the ground truth", image);
    report.Count("detections skipped: class not in the ground truth", category);
    report.Count("detections skipped: score missing, NaN or outside [0, 1]", score);
    report.Count("detections skipped: bad geometry", geometry);
  }
};

}  // namespace

std::string GeometryProblem(const Geometry& geometry) { return std::visit(GeometryChecker{}, geometry); }

std::vector<int> ImageOffsets(const std::vector<EvalObject>& objects, size_t images) {
  std::vector<int> offsets(images + 1, 0);
  for (const EvalObject& o : objects) ++offsets[o.image + 1];
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  return offsets;
}

Result<EvalSet> BuildEvalSet(const Dataset& truth, const Dataset& detections,
                             const EvalSetOptions& options, Report& report) {
  ImageIndex images(truth);
  std::unordered_map<int, int> class_of_truth_id;
  EvalSet set = TruthSide(truth, images, class_of_truth_id);

  // Detection classes: by name through the detections' own list, else by id.
  std::unordered_map<int, int> class_of_detection_id;
  auto detection_class = [&](int id) -> Result<int> {
    if (auto it = class_of_detection_id.find(id); it != class_of_detection_id.end()) return it->second;
    int found = -1;
    std::string name;
    if (const Category* c = detections.FindCategory(id)) {
      name = c->name;
      auto at = std::find(set.classes.begin(), set.classes.end(), name);
      if (at != set.classes.end()) found = int(at - set.classes.begin());
    } else {
      name = fmt::format("#{}", id);
      if (auto it = class_of_truth_id.find(id); it != class_of_truth_id.end()) found = it->second;
    }
    if (found < 0) return Fail(fmt::format("detection of class '{}', which the ground truth does not have", name));
    class_of_detection_id.emplace(id, found);
    return found;
  };

  set.detections.reserve(detections.ObjectCount());
  std::vector<int> next_index(set.images.size(), 0);
  Skipped skipped;
  for (const Sample& s : detections.samples) {
    int image = images.Find(s);
    std::string key = ImageIndex::Key(s);
    for (int k = 0; k < int(s.objects.size()); ++k) {
      const Object& o = s.objects[k];
      auto where = [&] { return fmt::format("image '{}', detection {}", key, k + 1); };
      if (image < 0) {
        if (options.lenient) {
          ++skipped.image;
          continue;
        }
        std::string why = image == ImageIndex::kAmbiguous ? "whose stem several ground-truth images share"
                                                          : "which the ground truth does not have";
        return Fail(fmt::format("detections for image '{}', {}", key, why), options.detections_path, where());
      }
      Result<int> category = options.class_agnostic ? Result<int>(0) : detection_class(o.category_id);
      if (!category) {
        if (options.lenient) {
          ++skipped.category;
          continue;
        }
        return Fail(category.error().message, options.detections_path, where());
      }
      bool score_bad = false;
      const std::optional<double> score = o.score ? o.score : options.unscored;
      if (std::string problem = DetectionProblem(score, o.geometry, options.any_finite_score, score_bad);
          !problem.empty()) {
        if (!options.lenient) return Fail(problem, options.detections_path, where());
        ++(score_bad ? skipped.score : skipped.geometry);
        continue;
      }
      if (set.detections.empty()) set.detection_area_from_box = o.bbox.has_value() || KindOf(o.geometry) == GeometryKind::kBox;
      set.detections.push_back(Entry(o, image, *category, next_index[image]++, *score));
      set.detections.back().input = static_cast<int>(set.detections.size()) - 1;
    }
  }
  if (options.detection_area == EvalSetOptions::DetectionArea::kShape) set.detection_area_from_box = false;
  SortByImage(set.detections);
  skipped.CountInto(report);
  return set;
}

Result<EvalSet> BuildEvalSet(const Dataset& truth, const formats::DetectionTable& detections,
                             const EvalSetOptions& options, Report& report) {
  ImageIndex images(truth);
  std::unordered_map<int, int> class_of_truth_id;
  EvalSet set = TruthSide(truth, images, class_of_truth_id);
  std::vector<int> image_of_sample(truth.samples.size());
  for (int i = 0; i < int(images.order().size()); ++i) image_of_sample[images.order()[i]] = i;
  const bool boxes_only = detections.shape.empty();
  Geometry scratch;
  set.detections.reserve(detections.size());
  std::vector<int> next_index(set.images.size(), 0);
  Skipped skipped;
  for (size_t d = 0; d < detections.size(); ++d) {
    const Geometry* shape = boxes_only ? nullptr : &detections.shape[d];
    const uint32_t sample = detections.sample[d];
    auto category = class_of_truth_id.find(detections.category_id[d]);
    if (sample >= image_of_sample.size() || category == class_of_truth_id.end())
      return Fail("the detection table does not match the truth", options.detections_path,
                  fmt::format("detection {}", d + 1));
    const Box& box = detections.box[d];
    const double score = detections.score[d];
    // The common case, a sound scored box, without building any message.
    const bool sound_box = score >= 0 && score <= 1 && Finite({box.x0, box.y0, box.x1, box.y1}) &&
                           box.x1 >= box.x0 && box.y1 >= box.y0;
    bool score_bad = false;
    std::string problem;
    if (!sound_box || !boxes_only) {
      scratch = box;
      problem = DetectionProblem(score, shape ? *shape : scratch, options.any_finite_score, score_bad);
      if (problem.empty() && !boxes_only) problem = GeometryProblem(box);
    }
    if (!problem.empty()) {
      if (!options.lenient)
        return Fail(problem, options.detections_path,
                    fmt::format("image '{}', detection {}", truth.samples[sample].Stem(), d + 1));
      ++(score_bad ? skipped.score : skipped.geometry);
      continue;
    }
    const int image = image_of_sample[sample];
    set.detections.push_back(EvalObject{nullptr, shape, box, image, category->second,
                                        next_index[image]++, detections.score[d], static_cast<int>(d)});
  }
  set.detection_area_from_box =
      detections.first_has_bbox && options.detection_area == EvalSetOptions::DetectionArea::kPycocotools;
  SortByImage(set.detections);
  skipped.CountInto(report);
  return set;
}

}  // namespace graspkit::infer
