// SPDX-License-Identifier: MIT
#include "infer/fscore.h"

#include <algorithm>
#include <numeric>

#include "infer/overlap.h"

namespace graspkit::infer {
namespace {

using Outcome = FScoreOutcome;

bool Ignored(const Object& truth) { return truth.iscrowd || truth.difficult; }

// Greedy one-to-one matching over all images; matched[d] is the truth a detection took
// (-1 for none). Detections below `confidence` are left out (matched -2).
std::vector<int> Match(const EvalSet& set, const FScoreOptions& options, double confidence, bool by_class,
                       const std::vector<char>* held) {
  std::vector<int> matched(set.detections.size(), -2);
  const std::vector<int> truth_at = ImageOffsets(set.truths, set.images.size());
  const std::vector<int> det_at = ImageOffsets(set.detections, set.images.size());
  std::vector<char> taken;
  std::vector<int> order;
  for (size_t i = 0; i < set.images.size(); ++i) {
    if (held && !held->at(i)) continue;
    order.clear();
    for (int d = det_at[i]; d < det_at[i + 1]; ++d)
      if (set.detections[d].score >= confidence) order.push_back(d);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return set.detections[a].score > set.detections[b].score; });
    taken.assign(truth_at[i + 1] - truth_at[i], 0);
    Geometry det_scratch;
    for (int d : order) {
      const EvalObject& det = set.detections[d];
      int best = -1;
      double best_iou = 0;
      // A free regular truth first; an ignored one (which may absorb several) otherwise.
      for (int pass = 0; pass < 2 && best < 0; ++pass) {
        for (int g = truth_at[i]; g < truth_at[i + 1]; ++g) {
          const EvalObject& truth = set.truths[g];
          if (by_class && truth.category != det.category) continue;
          if (Ignored(*truth.object) != (pass == 1)) continue;
          if (pass == 0 && taken[g - truth_at[i]]) continue;
          const double iou = PairIou(GeometryOf(det, det_scratch), *truth.geometry, options.iou_type);
          if (iou >= options.iou_threshold && (best < 0 || iou > best_iou)) {
            best = g;
            best_iou = iou;
          }
        }
      }
      matched[d] = best;
      if (best >= 0) taken[best - truth_at[i]] = 1;
    }
  }
  return matched;
}

void Finish(FScoreCounts& c, double beta) {
  c.precision = c.tp + c.fp == 0 ? 0 : double(c.tp) / (c.tp + c.fp);
  c.recall = c.tp + c.fn == 0 ? 0 : double(c.tp) / (c.tp + c.fn);
  c.f = FBeta(c.precision, c.recall, beta);
}

// Sweeps detections from the highest score down: the F after every distinct score.
void FindBestConfidence(std::vector<std::pair<double, Outcome>> scored, int npos, double beta, FScoreCounts& c) {
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  FScoreCounts running;
  c.best_f = -1;
  for (size_t i = 0; i < scored.size(); ++i) {
    if (scored[i].second == Outcome::kTruePositive) ++running.tp;
    if (scored[i].second == Outcome::kFalsePositive) ++running.fp;
    if (i + 1 < scored.size() && scored[i + 1].first == scored[i].first) continue;
    running.fn = npos - running.tp;
    Finish(running, beta);
    if (running.f > c.best_f) {
      c.best_f = running.f;
      c.best_confidence = scored[i].first;
    }
  }
  if (c.best_f < 0) c.best_f = 0;
}

}  // namespace

double FBeta(double precision, double recall, double beta) {
  const double b2 = beta * beta;
  const double denominator = b2 * precision + recall;
  return denominator == 0 ? 0 : (1 + b2) * precision * recall / denominator;
}

FScoreEvaluation EvaluateFScore(const EvalSet& set, const FScoreOptions& options) {
  return AccumulateFScore(MatchFScore(set, options), set.classes, options);
}

FScoreMatches MatchFScore(const EvalSet& set, const FScoreOptions& options, const std::vector<char>* held) {
  const int K = int(set.classes.size());
  auto holds = [&](int image) { return !held || (*held)[image]; };
  FScoreMatches out;
  out.npos.assign(K, 0);
  for (const EvalObject& t : set.truths) out.npos[t.category] += holds(t.image) && !Ignored(*t.object);

  // One matching of every detection serves every confidence: greedy matching in score
  // order gives the higher-scored detections the same matches whatever follows them.
  const std::vector<int> matched = Match(set, options, 0.0, /*by_class=*/true, held);
  for (size_t d = 0; d < set.detections.size(); ++d) {
    const EvalObject& det = set.detections[d];
    if (!holds(det.image)) continue;
    Outcome o = matched[d] < 0                                   ? Outcome::kFalsePositive
                : Ignored(*set.truths[matched[d]].object) ? Outcome::kIgnored
                                                                 : Outcome::kTruePositive;
    out.detections.push_back(FScoreMatchedDetection{int(d), det.category, det.score, o});
  }

  out.confusion.assign(K + 1, std::vector<int>(K + 1, 0));
  const std::vector<int> any_class = Match(set, options, options.confidence, /*by_class=*/false, held);
  std::vector<char> found(set.truths.size(), 0);
  for (size_t d = 0; d < set.detections.size(); ++d) {
    const int g = any_class[d];
    if (g == -2) continue;  // below the confidence, or not held
    if (g == -1) {
      ++out.confusion[K][set.detections[d].category];
    } else if (!Ignored(*set.truths[g].object)) {
      ++out.confusion[set.truths[g].category][set.detections[d].category];
      found[g] = 1;
    }
  }
  for (size_t g = 0; g < set.truths.size(); ++g)
    if (holds(set.truths[g].image) && !found[g] && !Ignored(*set.truths[g].object))
      ++out.confusion[set.truths[g].category][K];
  return out;
}

FScoreEvaluation AccumulateFScore(const FScoreMatches& matches, const std::vector<std::string>& classes,
                                  const FScoreOptions& options) {
  const int K = int(classes.size());
  const std::vector<int>& npos = matches.npos;
  FScoreEvaluation out;
  out.classes.resize(K);
  std::vector<std::vector<std::pair<double, Outcome>>> scored(K);
  std::vector<std::pair<double, Outcome>> all;
  for (const FScoreMatchedDetection& det : matches.detections) {
    const Outcome o = det.outcome;
    scored[det.category].emplace_back(det.score, o);
    all.emplace_back(det.score, o);
    if (det.score < options.confidence) continue;
    FScoreCounts& c = out.classes[det.category];
    if (o == Outcome::kTruePositive) ++c.tp;
    if (o == Outcome::kFalsePositive) ++c.fp;
  }
  double macro = 0;
  int macro_n = 0;
  for (int k = 0; k < K; ++k) {
    FScoreCounts& c = out.classes[k];
    c.name = classes[k];
    c.fn = npos[k] - c.tp;
    Finish(c, options.beta);
    FindBestConfidence(scored[k], npos[k], options.beta, c);
    out.overall.tp += c.tp;
    out.overall.fp += c.fp;
    out.overall.fn += c.fn;
    if (npos[k] > 0 || !scored[k].empty()) {
      macro += c.f;
      ++macro_n;
    }
  }
  out.overall.name = "all";
  Finish(out.overall, options.beta);
  FindBestConfidence(all, std::accumulate(npos.begin(), npos.end(), 0), options.beta, out.overall);
  out.macro_f = macro_n == 0 ? 0 : macro / macro_n;
  out.confusion = matches.confusion;
  return out;
}

}  // namespace graspkit::infer
