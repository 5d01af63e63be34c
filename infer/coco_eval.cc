// SPDX-License-Identifier: MIT
#include "infer/coco_eval.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace graspkit::infer {
namespace {

constexpr int kT = kCocoIouThresholds, kR = kCocoRecallPoints, kA = 4, kM = 3;
// all, small, medium, large in square pixels; both ends inclusive (COCOeval's
// `area < lo or area > hi` ignores).
constexpr std::array<const char*, kA> kAreaNames = {"all", "small", "medium", "large"};
constexpr double kEps = std::numeric_limits<double>::epsilon();  // np.spacing(1)

bool OutOfRange(double area, const CocoAreaRanges& ranges, int a) {
  return area < ranges[a][0] || area > ranges[a][1];
}

// Per detection, what evaluateImg decided for each area range: bit t of the low half is
// "matched at threshold t", bit t of the high half "ignored at threshold t". rank is the
// place among its (image, class) detections by score, -1 beyond maxDets[-1].
struct Outcome {
  int rank = -1;
  std::array<uint32_t, kA> flags{};
};

// evaluateImg for one (image, class) at every area range and threshold.
class ImageMatcher {
 public:
  ImageMatcher(const EvalSet& set, const IouModel& model, const std::array<double, kT>& thresholds,
               const CocoParams& params)
      : set_(set), model_(model), thresholds_(thresholds), ranges_(params.ranges), max_dets_(params.max_dets.back()) {}

  // With `matches` (set.detections.size() x kA x kT, -1 filled): the truth each detection
  // matched, per area range and threshold.
  void Match(std::vector<int>& detections, const std::vector<int>& truths, std::vector<Outcome>& outcomes,
             std::vector<int>* matches) {
    // Score order, stable (COCOeval's mergesort), cut to maxDets[-1] before any IoU.
    std::stable_sort(detections.begin(), detections.end(), [&](int a, int b) {
      return set_.detections[a].score > set_.detections[b].score;
    });
    if (detections.size() > size_t(max_dets_)) detections.resize(max_dets_);
    const int D = int(detections.size()), G = int(truths.size());
    for (int r = 0; r < D; ++r) outcomes[detections[r]].rank = r;
    ious_.resize(size_t(D) * G);
    if (D > 0 && G > 0) model_.Compute(detections, truths, ious_.data());

    for (int a = 0; a < kA; ++a) {
      // Truths sorted with the not-ignored first, stable.
      order_.clear();
      ignored_.assign(G, 0);
      for (int g = 0; g < G; ++g) {
        const int t = truths[g];
        ignored_[g] = set_.truths[t].object->iscrowd || model_.TruthIgnored(t) || OutOfRange(model_.TruthArea(t), ranges_, a);
      }
      for (int pass = 0; pass < 2; ++pass)
        for (int g = 0; g < G; ++g)
          if (ignored_[g] == pass) order_.push_back(g);

      std::vector<uint32_t> flags(D, 0);
      for (int ti = 0; ti < kT && G > 0; ++ti) {
        taken_.assign(G, 0);
        for (int d = 0; d < D; ++d) {
          double best = std::min(thresholds_[ti], 1 - 1e-10);
          int m = -1;  // position in order_
          for (int gi = 0; gi < G; ++gi) {
            const int g = order_[gi];
            if (taken_[gi] && !set_.truths[truths[g]].object->iscrowd) continue;
            // A match to a regular truth is never traded for an ignored one.
            if (m > -1 && !ignored_[order_[m]] && ignored_[g]) break;
            const double iou = ious_[size_t(d) * G + g];
            if (iou < best) continue;
            best = iou;
            m = gi;
          }
          if (m == -1) continue;
          taken_[m] = 1;
          flags[d] |= 1u << ti;
          if (matches) (*matches)[(size_t(detections[d]) * kA + a) * kT + ti] = truths[order_[m]];
          if (ignored_[order_[m]]) flags[d] |= 1u << (16 + ti);
        }
      }
      // Unmatched detections outside the area range are ignored.
      for (int d = 0; d < D; ++d) {
        if (OutOfRange(model_.DetectionArea(detections[d]), ranges_, a)) {
          const uint32_t unmatched = ~flags[d] & ((1u << kT) - 1);
          flags[d] |= unmatched << 16;
        }
        outcomes[detections[d]].flags[a] = flags[d];
      }
    }
  }

 private:
  const EvalSet& set_;
  const IouModel& model_;
  const std::array<double, kT>& thresholds_;
  const CocoAreaRanges& ranges_;
  const int max_dets_;
  std::vector<double> ious_;
  std::vector<int> order_;
  std::vector<char> ignored_, taken_;
};

// The (image, class) groups of one image, each in file order.
void GroupByClass(const std::vector<EvalObject>& objects, int begin, int end, std::vector<int>& ids) {
  ids.resize(end - begin);
  std::iota(ids.begin(), ids.end(), begin);
  std::stable_sort(ids.begin(), ids.end(),
                   [&](int a, int b) { return objects[a].category < objects[b].category; });
}

void EvaluateImages(const EvalSet& set, const IouModel& model, const std::array<double, kT>& thresholds,
                    const CocoParams& params, std::vector<Outcome>& outcomes, std::vector<int>* matches) {
  const std::vector<int> truth_at = ImageOffsets(set.truths, set.images.size());
  const std::vector<int> detection_at = ImageOffsets(set.detections, set.images.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, set.images.size(), 16), [&](const tbb::blocked_range<size_t>& range) {
    ImageMatcher matcher(set, model, thresholds, params);
    std::vector<int> truths, detections, group_truths, group_detections;
    for (size_t i = range.begin(); i != range.end(); ++i) {
      GroupByClass(set.truths, truth_at[i], truth_at[i + 1], truths);
      GroupByClass(set.detections, detection_at[i], detection_at[i + 1], detections);
      size_t ti = 0, di = 0;
      while (ti < truths.size() || di < detections.size()) {
        int c = std::min(ti < truths.size() ? set.truths[truths[ti]].category : INT32_MAX,
                         di < detections.size() ? set.detections[detections[di]].category : INT32_MAX);
        group_truths.clear();
        group_detections.clear();
        while (ti < truths.size() && set.truths[truths[ti]].category == c) group_truths.push_back(truths[ti++]);
        while (di < detections.size() && set.detections[detections[di]].category == c)
          group_detections.push_back(detections[di++]);
        matcher.Match(group_detections, group_truths, outcomes, matches);
      }
    }
  });
}

// accumulate() for one class: precision[t][r][a][m] and recall[t][a][m].
struct ClassCurves {
  std::vector<double> precision;  // ((t * kR + r) * kA + a) * kM + m, -1 where no truths
  std::vector<double> scores;     // the same cells: the score where each recall point is reached
  std::vector<double> recall;     // (t * kA + a) * kM + m
  ClassCurves()
      : precision(size_t(kT) * kR * kA * kM, -1), scores(precision.size(), -1), recall(size_t(kT) * kA * kM, -1) {}
};

// For each recall point, the fewest true positives whose recall tp / npig reaches it
// (the same division COCOeval makes), or npig + 1 when none does.
std::array<int, kR> TruePositivesNeeded(int npig, const std::array<double, kR>& recall_points) {
  std::array<int, kR> needed;
  int v = 0;
  for (int r = 0; r < kR; ++r) {
    while (v <= npig && double(v) / npig < recall_points[r]) ++v;
    needed[r] = v;
  }
  return needed;
}

void AccumulateClass(const std::vector<CocoKeptDetection>& all, const std::vector<int>& detections,
                     const std::array<int, kA>& truths_not_ignored, const std::array<double, kR>& recall_points,
                     const std::array<int, kM>& max_dets, ClassCurves& curves) {
  // COCOeval concatenates the images' score-sorted lists in image order and mergesorts
  // by score: ties keep (image, rank) order.
  struct Key {
    double score;
    int image, rank;
    std::array<uint32_t, kA> flags;
  };
  std::vector<Key> keys;
  keys.reserve(detections.size());
  for (int d : detections) keys.push_back(Key{all[d].score, all[d].image, all[d].rank, all[d].flags});
  std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
    if (x.score != y.score) return x.score > y.score;
    if (x.image != y.image) return x.image < y.image;
    return x.rank < y.rank;
  });
  std::vector<uint32_t> flags;
  flags.reserve(keys.size());
  std::vector<double> kept_scores, score_at;  // score_at[v]: the v-th true positive's score
  std::vector<int> fp_at;  // [v]: false positives seen when the v-th true positive arrives
  std::vector<double> precision_at;
  // maxDets from the largest down: a limit no image-class reaches gives the same curves
  // as the next larger one, which are copied.
  std::array<size_t, kM> kept_at{};
  for (int m = kM; m-- > 0;) {
    for (const Key& k : keys) kept_at[m] += k.rank < max_dets[m];
    if (m + 1 < kM && kept_at[m] == kept_at[m + 1]) {
      for (int t = 0; t < kT; ++t)
        for (int a = 0; a < kA; ++a) {
          curves.recall[(t * kA + a) * kM + m] = curves.recall[(t * kA + a) * kM + m + 1];
          for (int r = 0; r < kR; ++r) {
            const size_t at = ((size_t(t) * kR + r) * kA + a) * kM + m;
            curves.precision[at] = curves.precision[at + 1];
            curves.scores[at] = curves.scores[at + 1];
          }
        }
      continue;
    }
    for (int a = 0; a < kA; ++a) {
      const int npig = truths_not_ignored[a];
      if (npig == 0) continue;
      flags.clear(), kept_scores.clear();
      for (const Key& k : keys)
        if (k.rank < max_dets[m]) flags.push_back(k.flags[a]), kept_scores.push_back(k.score);
      const std::array<int, kR> needed = TruePositivesNeeded(npig, recall_points);
      fp_at.resize(flags.size() + 1), score_at.resize(flags.size() + 1);
      for (int t = 0; t < kT; ++t) {
        // Precision tp / (fp + tp + eps) only rises at a true positive, so the envelope at
        // the first index reaching a recall is the best precision at that or a later true
        // positive. Ignored detections repeat the previous point and change nothing. The
        // loop is branch-free: slot 0 takes the writes of non-TP detections.
        int tp = 0, fp = 0;
        for (size_t i = 0; i < flags.size(); ++i) {
          const uint32_t f = flags[i];
          const int counted = ((f >> (16 + t)) & 1) ^ 1;
          const int matched = (f >> t) & 1;
          const int is_tp = matched & counted;
          tp += is_tp;
          fp += (matched ^ 1) & counted;
          fp_at[is_tp ? tp : 0] = fp;
          score_at[is_tp ? tp : 0] = kept_scores[i];
        }
        curves.recall[(t * kA + a) * kM + m] = double(tp) / npig;
        precision_at.assign(tp + 2, 0.0);
        for (int v = 1; v <= tp; ++v) precision_at[v] = double(v) / (double(fp_at[v]) + double(v) + kEps);
        for (int v = tp; v-- > 1;) precision_at[v] = std::max(precision_at[v], precision_at[v + 1]);
        // Recall 0 is reached at the first detection, where the envelope is the best
        // precision of any true positive (0 without one); a recall beyond the last true
        // positive is never reached (COCOeval's caught IndexError leaves 0).
        // scores: COCOeval's dtScoresSorted at searchsorted(recall, point): the v-th true
        // positive's detection, or the first detection for a recall of 0 (reached there,
        // true positive or not); 0 past the end, as for precision.
        for (int r = 0; r < kR; ++r) {
          const size_t at = ((size_t(t) * kR + r) * kA + a) * kM + m;
          const int v = std::max(needed[r], 1);
          curves.precision[at] = v > tp ? 0 : precision_at[v];
          curves.scores[at] = needed[r] == 0 ? (flags.empty() ? 0 : kept_scores[0]) : needed[r] > tp ? 0 : score_at[needed[r]];
        }
      }
    }
  }
}

// Mean of the entries > -1, or -1 when there are none (COCOeval's _summarize).
class MeanAboveMinusOne {
 public:
  void Add(double v) {
    if (v > -1) {
      sum_ += v;
      ++n_;
    }
  }
  double Value() const { return n_ == 0 ? -1 : double(sum_ / n_); }

 private:
  long double sum_ = 0;
  int64_t n_ = 0;
};

}  // namespace

std::array<double, kCocoIouThresholds> CocoIouThresholds() {
  // np.linspace(.5, 0.95, 10): start + i * ((stop - start) / 9), the last set to stop.
  std::array<double, kT> t;
  const double step = (0.95 - 0.5) / (kT - 1);
  for (int i = 0; i < kT; ++i) t[i] = i * step + 0.5;
  t[kT - 1] = 0.95;
  return t;
}

std::array<double, kCocoRecallPoints> CocoRecallPoints() {
  std::array<double, kR> r;
  const double step = 1.0 / (kR - 1);
  for (int i = 0; i < kR; ++i) r[i] = i * step;
  r[kR - 1] = 1.0;
  return r;
}

namespace {

// The records of every detection evaluate() kept, and the truth counts, from its outcomes.
CocoMatches MatchesOf(const EvalSet& set, const IouModel& model, const CocoParams& params,
                      const std::vector<Outcome>& outcomes) {
  CocoMatches out;
  const int K = int(set.classes.size());
  out.truths_not_ignored.assign(K, std::array<int, kA>{});
  out.image_truths.assign(set.images.size(), 0);
  for (int g = 0; g < int(set.truths.size()); ++g) {
    const EvalObject& t = set.truths[g];
    if (t.object->iscrowd || model.TruthIgnored(g)) continue;
    ++out.image_truths[t.image];
    for (int a = 0; a < kA; ++a)
      if (!OutOfRange(model.TruthArea(g), params.ranges, a)) ++out.truths_not_ignored[t.category][a];
  }
  for (int d = 0; d < int(set.detections.size()); ++d) {
    if (outcomes[d].rank < 0) continue;
    const EvalObject& o = set.detections[d];
    out.detections.push_back(CocoKeptDetection{o.image, o.category, outcomes[d].rank, o.score, outcomes[d].flags});
  }
  return out;
}

}  // namespace

CocoMatches MatchCoco(const EvalSet& set, const IouModel& model, const CocoParams& params) {
  std::vector<Outcome> outcomes(set.detections.size());
  EvaluateImages(set, model, params.iou_thresholds, params, outcomes, nullptr);
  return MatchesOf(set, model, params, outcomes);
}

CocoEvaluation EvaluateCoco(const EvalSet& set, const IouModel& model, const CocoParams& params) {
  std::vector<Outcome> outcomes(set.detections.size());
  std::vector<int> matches;
  if (params.keep_matches) matches.assign(set.detections.size() * kA * kT, -1);
  EvaluateImages(set, model, params.iou_thresholds, params, outcomes,
                 params.keep_matches ? &matches : nullptr);
  CocoEvaluation out = AccumulateCoco(MatchesOf(set, model, params, outcomes), set.classes, params);
  if (params.keep_matches) {
    out.matches = std::move(matches);
    out.ranks.resize(outcomes.size()), out.flags.resize(outcomes.size() * kA);
    for (size_t d = 0; d < outcomes.size(); ++d) {
      out.ranks[d] = outcomes[d].rank;
      for (int a = 0; a < kA; ++a) out.flags[d * kA + a] = outcomes[d].flags[a];
    }
  }
  return out;
}

CocoEvaluation AccumulateCoco(const CocoMatches& matches, const std::vector<std::string>& classes,
                              const CocoParams& params) {
  const auto& recall_points = params.recall_points;
  const int K = int(classes.size());
  const auto& truths_not_ignored = matches.truths_not_ignored;
  CocoEvaluation out;
  std::vector<std::vector<int>> kept(K);
  for (int d = 0; d < int(matches.detections.size()); ++d) kept[matches.detections[d].category].push_back(d);

  std::vector<ClassCurves> curves(K);
  tbb::parallel_for(0, K, [&](int k) {
    AccumulateClass(matches.detections, kept[k], truths_not_ignored[k], recall_points, params.max_dets, curves[k]);
  });

  // Means over the entries > -1 (COCOeval's _summarize), overall and per class. IoU 0.50
  // and 0.75 are thresholds 0 and 5 (COCOeval selects them with ==).
  auto precision = [&](int k, int t, int r, int a, int m) {
    return curves[k].precision[((size_t(t) * kR + r) * kA + a) * kM + m];
  };
  auto add_precision = [&](MeanAboveMinusOne& mean, int k, int t_only, int a) {
    for (int t = 0; t < kT; ++t)
      if (t_only < 0 || t == t_only)
        for (int r = 0; r < kR; ++r) mean.Add(precision(k, t, r, a, 2));
  };
  auto add_recall = [&](MeanAboveMinusOne& mean, int k, int a, int m) {
    for (int t = 0; t < kT; ++t) mean.Add(curves[k].recall[(t * kA + a) * kM + m]);
  };
  std::array<MeanAboveMinusOne, 12> stats;
  MeanAboveMinusOne ar50, ar75;  // all areas, the last maxDets (the keypoint summary's)
  for (int k = 0; k < K; ++k) {
    ar50.Add(curves[k].recall[(0 * kA + 0) * kM + 2]);
    ar75.Add(curves[k].recall[(5 * kA + 0) * kM + 2]);
    add_precision(stats[0], k, -1, 0);
    add_precision(stats[1], k, 0, 0);
    add_precision(stats[2], k, 5, 0);
    for (int a = 1; a < kA; ++a) add_precision(stats[2 + a], k, -1, a);
    for (int m = 0; m < kM; ++m) add_recall(stats[6 + m], k, 0, m);
    for (int a = 1; a < kA; ++a) add_recall(stats[8 + a], k, a, 2);

    std::array<MeanAboveMinusOne, 4> own;
    add_precision(own[0], k, -1, 0);
    add_precision(own[1], k, 0, 0);
    add_precision(own[2], k, 5, 0);
    add_recall(own[3], k, 0, 2);
    CocoClassFigures c;
    c.name = classes[k];
    c.ap = own[0].Value();
    c.ap50 = own[1].Value();
    c.ap75 = own[2].Value();
    c.ar100 = own[3].Value();
    c.truths = truths_not_ignored[k][0];
    c.detections = int(kept[k].size());
    for (int r = 0; r < kR; ++r) c.precision50[r] = precision(k, 0, r, 0, 2);
    out.classes.push_back(std::move(c));
  }
  for (int i = 0; i < 12; ++i) out.stats[i] = stats[i].Value();
  if (params.keep_curves) {
    // COCOeval's eval arrays, class k between r and a (numpy C order of [T, R, K, A, M]).
    out.precision.resize(size_t(kT) * kR * K * kA * kM);
    out.scores.resize(out.precision.size());
    out.recall.resize(size_t(kT) * K * kA * kM);
    for (int k = 0; k < K; ++k)
      for (int t = 0; t < kT; ++t)
        for (int a = 0; a < kA; ++a)
          for (int m = 0; m < kM; ++m) {
            out.recall[((size_t(t) * K + k) * kA + a) * kM + m] = curves[k].recall[(t * kA + a) * kM + m];
            for (int r = 0; r < kR; ++r) {
              const size_t from = ((size_t(t) * kR + r) * kA + a) * kM + m;
              const size_t to = (((size_t(t) * kR + r) * K + k) * kA + a) * kM + m;
              out.precision[to] = curves[k].precision[from];
              out.scores[to] = curves[k].scores[from];
            }
          }
  }
  out.ar50 = ar50.Value();
  out.ar75 = ar75.Value();
  out.images.resize(matches.image_truths.size());
  for (size_t i = 0; i < matches.image_truths.size(); ++i) out.images[i].truths = matches.image_truths[i];
  for (const CocoKeptDetection& d : matches.detections) {
    CocoImageCounts& counts = out.images[d.image];
    for (int t = 0; t < kT; ++t) {
      if (d.flags[0] & (1u << (16 + t))) continue;  // ignored
      ++((d.flags[0] & (1u << t)) ? counts.true_positives[t] : counts.false_positives[t]);
    }
  }
  return out;
}

CocoParams CocoKeypointParams() {
  CocoParams p;
  p.ranges = {{{0, 1e10}, {32.0 * 32, 96.0 * 96}, {96.0 * 96, 1e10}, {1, 0}}};  // the last holds nothing
  p.max_dets = {1, 10, 20};
  return p;
}

std::array<double, 10> CocoKeypointStats(const CocoEvaluation& e) {
  const auto& s = e.stats;  // run with CocoKeypointParams: slot 1 medium, slot 2 large, maxDets 20 last
  return {s[0], s[1], s[2], s[3], s[4], s[8], e.ar50, e.ar75, s[9], s[10]};
}

std::string CocoKeypointSummaryText(const CocoEvaluation& evaluation) {
  struct Line {
    bool ap;
    const char* iou;
    const char* area;
  };
  static constexpr std::array<Line, 10> kLines = {{{true, "0.50:0.95", "all"},
                                                   {true, "0.50", "all"},
                                                   {true, "0.75", "all"},
                                                   {true, "0.50:0.95", "medium"},
                                                   {true, "0.50:0.95", "large"},
                                                   {false, "0.50:0.95", "all"},
                                                   {false, "0.50", "all"},
                                                   {false, "0.75", "all"},
                                                   {false, "0.50:0.95", "medium"},
                                                   {false, "0.50:0.95", "large"}}};
  const auto stats = CocoKeypointStats(evaluation);
  std::string text;
  for (size_t i = 0; i < kLines.size(); ++i) {
    const Line& l = kLines[i];
    text += fmt::format(" {:<18} {} @[ IoU={:<9} | area={:>6} | maxDets={:>3} ] = {:0.3f}\n",
                        l.ap ? "Average Precision" : "Average Recall", l.ap ? "(AP)" : "(AR)", l.iou, l.area, 20,
                        stats[i]);
  }
  return text;
}

std::string CocoSummaryText(const CocoEvaluation& evaluation) {
  struct Line {
    bool ap;
    const char* iou;
    int area;
    int max_dets;
  };
  static constexpr std::array<Line, 12> kLines = {{{true, "0.50:0.95", 0, 100},
                                                   {true, "0.50", 0, 100},
                                                   {true, "0.75", 0, 100},
                                                   {true, "0.50:0.95", 1, 100},
                                                   {true, "0.50:0.95", 2, 100},
                                                   {true, "0.50:0.95", 3, 100},
                                                   {false, "0.50:0.95", 0, 1},
                                                   {false, "0.50:0.95", 0, 10},
                                                   {false, "0.50:0.95", 0, 100},
                                                   {false, "0.50:0.95", 1, 100},
                                                   {false, "0.50:0.95", 2, 100},
                                                   {false, "0.50:0.95", 3, 100}}};
  std::string text;
  for (size_t i = 0; i < kLines.size(); ++i) {
    const Line& l = kLines[i];
    text += fmt::format(" {:<18} {} @[ IoU={:<9} | area={:>6} | maxDets={:>3} ] = {:0.3f}\n",
                        l.ap ? "Average Precision" : "Average Recall", l.ap ? "(AP)" : "(AR)", l.iou,
                        kAreaNames[l.area], l.max_dets, evaluation.stats[i]);
  }
  return text;
}

}  // namespace graspkit::infer
