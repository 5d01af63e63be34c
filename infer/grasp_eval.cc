// SPDX-License-Identifier: MIT
#include "infer/grasp_eval.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "infer/overlap.h"

namespace graspkit::infer {
namespace {

// Cornell's cneg rectangles (formats/grasp_lists.h): grasps that fail, never a target.
constexpr const char* kNegativeGraspClass = "negative";

void CollectGrasps(const EvalObject& o, std::vector<Grasp>& out) {
  if (const Grasp* g = o.geometry ? std::get_if<Grasp>(o.geometry) : nullptr) out.push_back(*g);
  if (o.object) out.insert(out.end(), o.object->grasps.begin(), o.object->grasps.end());
}

}  // namespace

double GraspAngleGap(double a_rad, double b_rad) {
  const double pi = std::numbers::pi;
  double m = std::fmod(a_rad - b_rad + pi / 2, pi);
  if (m < 0) m += pi;
  return std::fabs(m - pi / 2);
}

GraspEvaluation EvaluateGrasps(const EvalSet& set, const GraspOptions& options, const std::vector<char>* held) {
  std::vector<std::vector<Grasp>> truths(set.images.size());
  for (const EvalObject& t : set.truths)
    if (set.classes.empty() || set.classes[t.category] != kNegativeGraspClass) CollectGrasps(t, truths[t.image]);
  // Top-1: the highest score, the first in file order on ties.
  std::vector<std::optional<Grasp>> top(set.images.size());
  std::vector<double> top_score(set.images.size(), -1);
  for (const EvalObject& d : set.detections) {
    std::vector<Grasp> grasps;
    CollectGrasps(d, grasps);
    if (!grasps.empty() && d.score > top_score[d.image]) {
      top_score[d.image] = d.score;
      top[d.image] = grasps.front();
    }
  }
  const double max_gap = options.max_angle_deg * std::numbers::pi / 180;
  int images_without_truth = 0;
  std::vector<GraspImageResult> per_image;
  for (size_t i = 0; i < set.images.size(); ++i) {
    if (held && !(*held)[i]) continue;
    if (truths[i].empty()) {
      ++images_without_truth;
      continue;
    }
    GraspImageResult r;
    r.image = set.images[i]->Stem();
    r.index = int(i);
    r.predicted = top[i].has_value();
    if (r.predicted) {
      for (const Grasp& g : truths[i]) {
        const double gap = GraspAngleGap(top[i]->angle_rad, g.angle_rad);
        if (gap > max_gap) continue;
        const double iou = PairIou(*top[i], g, IouType::kRbox);
        if (iou > r.best_iou) {
          r.best_iou = iou;
          r.angle_gap_deg = gap * 180 / std::numbers::pi;
        }
      }
      r.success = r.best_iou > options.min_iou;
    }
    per_image.push_back(std::move(r));
  }
  return GraspEvaluationOf(std::move(per_image), images_without_truth);
}

GraspEvaluation GraspEvaluationOf(std::vector<GraspImageResult> per_image, int images_without_truth) {
  std::stable_sort(per_image.begin(), per_image.end(),
                   [](const GraspImageResult& a, const GraspImageResult& b) { return a.index < b.index; });
  GraspEvaluation out;
  out.images_without_truth = images_without_truth;
  for (const GraspImageResult& r : per_image) {
    ++out.images;
    out.successes += r.success;
  }
  out.accuracy = out.images == 0 ? 0 : double(out.successes) / out.images;
  out.per_image = std::move(per_image);
  return out;
}

}  // namespace graspkit::infer
