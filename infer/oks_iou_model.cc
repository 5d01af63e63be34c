// SPDX-License-Identifier: MIT
// Object keypoint similarity exactly as pycocotools' computeOks.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "infer/iou_model.h"

namespace graspkit::infer {
namespace {

// The truth's keypoints, box and area, or the detection's keypoints and area.
struct Keypoints {
  const PointSet* points = nullptr;
  int labelled = 0;  // visibility > 0 (truths)
  Box box;           // truths: COCO bbox
  double area = 0;
};

const PointSet* KeypointsOf(const EvalObject& o) {
  if (o.geometry) {
    if (const auto* p = std::get_if<PointSet>(o.geometry)) return p;
  }
  if (o.object && o.object->keypoints) return &*o.object->keypoints;
  if (o.object) return std::get_if<PointSet>(&o.object->geometry);
  return nullptr;
}

class OksIouModel final : public IouModel {
 public:
  OksIouModel(const EvalSet& set, std::vector<double> sigmas) : sigmas_(std::move(sigmas)) {
    for (const EvalObject& t : set.truths) {
      Keypoints k;
      k.points = KeypointsOf(t);
      k.box = t.object->bbox ? *t.object->bbox : t.box;
      k.area = t.object->area ? *t.object->area : k.box.Area();
      if (k.points) {
        for (size_t i = 0; i < k.points->points.size(); ++i) {
          k.labelled += i < k.points->visibility.size() ? k.points->visibility[i] > 0 : 1;
        }
      }
      // pycocotools ignores a truth whose num_keypoints is 0.
      if (auto it = t.object->attributes.find("num_keypoints"); it != t.object->attributes.end() && it->second.is_number())
        ignored_.push_back(it->second.get<double>() == 0);
      else
        ignored_.push_back(k.labelled == 0);
      truths_.push_back(k);
    }
    for (const EvalObject& d : set.detections) {
      Keypoints k;
      k.points = KeypointsOf(d);
      if (set.detection_area_from_box) {
        k.area = d.box.Area();
      } else if (k.points && !k.points->points.empty()) {
        // loadRes for keypoint results: the area of the keypoints' extent.
        double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
        for (const Point& p : k.points->points) {
          x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
        }
        k.area = (x1 - x0) * (y1 - y0);
      }
      detections_.push_back(k);
    }
  }

  Status Check() const {
    for (const auto* side : {&truths_, &detections_}) {
      for (size_t i = 0; i < side->size(); ++i) {
        const Keypoints& k = (*side)[i];
        if (!k.points) continue;
        if (k.points->points.size() != sigmas_.size()) {
          return Fail(fmt::format("{} {} has {} keypoints but there are {} sigmas (--kpt-sigmas)",
                                  side == &truths_ ? "truth" : "detection", i + 1, k.points->points.size(),
                                  sigmas_.size()));
        }
      }
    }
    return {};
  }

  double TruthArea(int truth) const override { return truths_[truth].area; }
  double DetectionArea(int detection) const override { return detections_[detection].area; }
  bool TruthIgnored(int truth) const override { return ignored_[truth]; }

  void Compute(std::span<const int> detections, std::span<const int> truths, double* out) const override {
    const size_t k = sigmas_.size();
    for (int d : detections) {
      const Keypoints& dt = detections_[d];
      for (int g : truths) {
        const Keypoints& gt = truths_[g];
        double& o = *out++;
        if (!dt.points || !gt.points) {
          o = 0;
          continue;
        }
        const double bw = gt.box.Width(), bh = gt.box.Height();
        const double x0 = gt.box.x0 - bw, x1 = gt.box.x0 + bw * 2, y0 = gt.box.y0 - bh, y1 = gt.box.y0 + bh * 2;
        double sum = 0;
        int n = 0;
        for (size_t i = 0; i < k; ++i) {
          const bool labelled = i >= gt.points->visibility.size() || gt.points->visibility[i] > 0;
          if (gt.labelled > 0 && !labelled) continue;
          const Point& pd = dt.points->points[i];
          double dx, dy;
          if (gt.labelled > 0) {
            dx = pd.x - gt.points->points[i].x;
            dy = pd.y - gt.points->points[i].y;
          } else {
            dx = std::max(0.0, x0 - pd.x) + std::max(0.0, pd.x - x1);
            dy = std::max(0.0, y0 - pd.y) + std::max(0.0, pd.y - y1);
          }
          const double var = (sigmas_[i] * 2) * (sigmas_[i] * 2);
          const double e = (dx * dx + dy * dy) / var / (gt.area + std::numeric_limits<double>::epsilon()) / 2;
          sum += std::exp(-e);
          ++n;
        }
        o = n > 0 ? sum / n : 0;
      }
    }
  }

 private:
  std::vector<double> sigmas_;
  std::vector<Keypoints> truths_, detections_;
  std::vector<char> ignored_;
};

}  // namespace

const std::vector<double>& CocoPersonSigmas() {
  // pycocotools: np.array([.26, .25, ...]) / 10.0, divided the same way.
  static const std::vector<double> sigmas = [] {
    std::vector<double> s = {.26, .25, .25, .35, .35, .79, .79, .72, .72, .62, .62, 1.07, 1.07, .87, .87, .89, .89};
    for (double& v : s) v /= 10.0;
    return s;
  }();
  return sigmas;
}

Result<std::unique_ptr<IouModel>> MakeOksIouModel(const EvalSet& set, const std::vector<double>& sigmas) {
  auto model = std::make_unique<OksIouModel>(set, sigmas.empty() ? CocoPersonSigmas() : sigmas);
  GRASPKIT_RETURN_IF_ERROR(model->Check());
  return std::unique_ptr<IouModel>(std::move(model));
}

}  // namespace graspkit::infer
