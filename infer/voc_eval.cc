// SPDX-License-Identifier: MIT
#include "infer/voc_eval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <tbb/parallel_for.h>

#include "core/geometry_ops.h"
#include "infer/dota_poly_iou.h"
#include "infer/numpy_argsort.h"
#include "infer/overlap.h"

namespace graspkit::infer {
namespace {

struct Shape {
  Box box;                   // enclosing box
  std::vector<Point> ring;   // kDotaPolygon only
};

Shape ShapeOf(const EvalObject& o, Overlap overlap) {
  Shape s;
  Geometry scratch;
  const Geometry& g = GeometryOf(o, scratch);
  if (overlap == Overlap::kDotaPolygon) {
    s.ring = OutlineOf(g);
    s.box = BoundingBox(s.ring);
  } else {
    s.box = EnclosingBox(g);
  }
  return s;
}

double BoxOverlap(const Box& d, const Box& g) {
  const double iw = std::max(std::min(d.x1, g.x1) - std::max(d.x0, g.x0), 0.0);
  const double ih = std::max(std::min(d.y1, g.y1) - std::max(d.y0, g.y0), 0.0);
  const double inter = iw * ih;
  return inter / (d.Width() * d.Height() + g.Width() * g.Height() - inter);
}

// The truths of one class, grouped by image (sorted by image, then file order).
struct ClassTruths {
  std::vector<int> ids;
  std::vector<int> images;  // image of each id, for equal_range
};

// The score order of a class's detections: stable over `ids` (in EvalSet order), or as
// np.argsort(-score) leaves it over them in input order.
template <typename Score, typename Input>
void OrderByScore(std::vector<int>& ids, TieOrder ties, const Score& score, const Input& input) {
  if (ties == TieOrder::kNumpy) {
    std::sort(ids.begin(), ids.end(), [&](int a, int b) { return input(a) < input(b); });
    std::vector<double> negated(ids.size());
    for (size_t k = 0; k < ids.size(); ++k) negated[k] = -score(ids[k]);
    std::vector<int> sorted;
    sorted.reserve(ids.size());
    for (int k : NumpyArgsort(negated)) sorted.push_back(ids[static_cast<size_t>(k)]);
    ids = std::move(sorted);
  } else {
    std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) { return score(a) > score(b); });
  }
}

// Matches one class's detections of the held images in score order; npos of its held truths.
void MatchClass(const EvalSet& set, const std::vector<Shape>& truth_shapes, const std::vector<Shape>& detection_shapes,
                const ClassTruths& truths, std::vector<int> detections, const VocOptions& options,
                const std::vector<char>* held, int& npos, std::vector<VocOutcome>& outcomes) {
  npos = 0;
  for (int g : truths.ids) npos += (!held || (*held)[set.truths[g].image]) && !set.truths[g].object->difficult;
  OrderByScore(
      detections, options.ties, [&](int d) { return set.detections[d].score; },
      [&](int d) { return set.detections[d].input; });
  std::vector<char> taken(truths.ids.size(), 0);
  for (int d : detections) {
    const int image = set.detections[d].image;
    if (held && !(*held)[image]) continue;
    auto [lo, hi] = std::equal_range(truths.images.begin(), truths.images.end(), image);
    double ovmax = -std::numeric_limits<double>::infinity();
    int jmax = -1;
    for (auto it = lo; it != hi; ++it) {
      const int slot = int(it - truths.images.begin());
      const Shape& g = truth_shapes[truths.ids[slot]];
      const Shape& s = detection_shapes[d];
      double ov = 0;
      if (options.overlap == Overlap::kBox) {
        ov = BoxOverlap(s.box, g.box);
      } else {
        if (!(DotaBoxPrefilterIou(g.box, s.box) > 0)) continue;
        ov = DotaPolygonIou(g.ring, s.ring);  // polyiou.iou_poly(truth, detection)
      }
      // np.max propagates NaN; np.argmax returns the first maximum.
      if (std::isnan(ov) && !std::isnan(ovmax)) {
        ovmax = ov;
        jmax = slot;
      } else if (ov > ovmax) {
        ovmax = ov;
        jmax = slot;
      }
    }
    const bool over = options.test == IouTest::kGreater ? ovmax > options.iou_threshold
                                                        : ovmax >= options.iou_threshold;
    VocOutcome& o = outcomes[d];
    if (over) {
      if (set.truths[truths.ids[jmax]].object->difficult) {
        o = VocOutcome::kIgnored;  // neither TP nor FP
      } else if (!taken[jmax]) {
        o = VocOutcome::kTruePositive;
        taken[jmax] = 1;
      } else {
        o = VocOutcome::kFalsePositive;
      }
    } else {
      o = VocOutcome::kFalsePositive;
    }
  }
}

// The PR curve of one class: its detections (indices into `all`, in EvalSet order).
VocClassResult AccumulateClass(const std::vector<VocMatchedDetection>& all, std::vector<int> detections, int npos,
                               const VocOptions& options) {
  VocClassResult out;
  out.npos = npos;
  OrderByScore(
      detections, options.ties, [&](int d) { return all[d].score; }, [&](int d) { return all[d].input; });
  double tp = 0, fp = 0;
  for (int d : detections) {
    if (all[d].outcome == VocOutcome::kTruePositive) tp += 1;
    if (all[d].outcome == VocOutcome::kFalsePositive) fp += 1;
    // Ignored detections keep their place in the curve with unchanged counts, as in
    // voc_eval's cumulative sums.
    out.recall.push_back(tp / double(out.npos));
    out.precision.push_back(tp / std::max(tp + fp, std::numeric_limits<double>::epsilon()));
  }
  out.detections = int(detections.size());
  out.true_positives = int(tp);
  out.false_positives = int(fp);
  out.ap = options.mode == ApMode::kElevenPoint ? ElevenPointAp(out.recall, out.precision)
                                                : AllPointAp(out.recall, out.precision);
  return out;
}

}  // namespace

double ElevenPointAp(const std::vector<double>& recall, const std::vector<double>& precision) {
  double ap = 0;
  for (int i = 0; i < 11; ++i) {
    const double t = i * 0.1;  // np.arange(0., 1.1, 0.1): 0.30000000000000004 and all
    double p = 0;
    bool any = false;
    for (size_t j = 0; j < recall.size(); ++j)
      if (recall[j] >= t) {
        p = any ? std::max(p, precision[j]) : precision[j];
        any = true;
      }
    ap = ap + p / 11.;
  }
  return ap;
}

double AllPointAp(const std::vector<double>& recall, const std::vector<double>& precision) {
  std::vector<double> mrec{0.0}, mpre{0.0};
  mrec.insert(mrec.end(), recall.begin(), recall.end());
  mpre.insert(mpre.end(), precision.begin(), precision.end());
  mrec.push_back(1.0);
  mpre.push_back(0.0);
  for (size_t i = mpre.size() - 1; i > 0; --i) mpre[i - 1] = std::max(mpre[i - 1], mpre[i]);
  double ap = 0;
  for (size_t i = 0; i + 1 < mrec.size(); ++i)
    if (mrec[i + 1] != mrec[i]) ap += (mrec[i + 1] - mrec[i]) * mpre[i + 1];
  return ap;
}

VocEvaluation EvaluateVoc(const EvalSet& set, const VocOptions& options) {
  return AccumulateVoc(MatchVoc(set, options), set.classes, options);
}

VocMatches MatchVoc(const EvalSet& set, const VocOptions& options, const std::vector<char>* held) {
  const int K = int(set.classes.size());
  std::vector<Shape> truth_shapes(set.truths.size()), detection_shapes(set.detections.size());
  tbb::parallel_for(size_t(0), set.truths.size(), [&](size_t i) {
    if (!held || (*held)[set.truths[i].image]) truth_shapes[i] = ShapeOf(set.truths[i], options.overlap);
  });
  tbb::parallel_for(size_t(0), set.detections.size(), [&](size_t i) {
    if (!held || (*held)[set.detections[i].image]) detection_shapes[i] = ShapeOf(set.detections[i], options.overlap);
  });

  std::vector<ClassTruths> truths(K);
  for (int g = 0; g < int(set.truths.size()); ++g) {  // set.truths is in (image, file) order
    truths[set.truths[g].category].ids.push_back(g);
    truths[set.truths[g].category].images.push_back(set.truths[g].image);
  }
  std::vector<std::vector<int>> detections(K);
  for (int d = 0; d < int(set.detections.size()); ++d) detections[set.detections[d].category].push_back(d);

  VocMatches out;
  out.npos.resize(K);
  std::vector<VocOutcome> outcomes(set.detections.size(), VocOutcome::kFalsePositive);
  tbb::parallel_for(0, K, [&](int k) {
    MatchClass(set, truth_shapes, detection_shapes, truths[k], std::move(detections[k]), options, held, out.npos[k],
               outcomes);
  });
  for (int d = 0; d < int(set.detections.size()); ++d) {
    const EvalObject& o = set.detections[d];
    if (held && !(*held)[o.image]) continue;
    out.detections.push_back(VocMatchedDetection{d, o.input, o.category, o.score, outcomes[d]});
  }
  return out;
}

VocEvaluation AccumulateVoc(const VocMatches& matches, const std::vector<std::string>& classes,
                            const VocOptions& options) {
  const int K = int(classes.size());
  std::vector<std::vector<int>> detections(K);
  for (int d = 0; d < int(matches.detections.size()); ++d) detections[matches.detections[d].category].push_back(d);
  VocEvaluation out;
  out.classes.resize(K);
  tbb::parallel_for(0, K, [&](int k) {
    out.classes[k] = AccumulateClass(matches.detections, std::move(detections[k]), matches.npos[k], options);
    out.classes[k].name = classes[k];
  });
  double sum = 0;
  int n = 0;
  for (const VocClassResult& c : out.classes)
    if (!std::isnan(c.ap)) {
      sum += c.ap;
      ++n;
    }
  out.map = n == 0 ? 0 : sum / n;
  return out;
}

}  // namespace graspkit::infer
