// SPDX-License-Identifier: MIT
// Multi-object tracking metrics as TrackEval (JonathonLuiten/TrackEval, the MOTChallenge
// evaluator) defines them, figure for figure:
//   CLEAR (Bernardin & Stiefelhagen 2008; TrackEval clear.py): per frame, Hungarian on
//     IoU with a 0.5 threshold where a pair continuing last frame's match gets +1000;
//     MOTA = (TP - FP - IDSW) / GT, MOTP = mean IoU of matches, IDSW against the last
//     track the object ever had, Frag = interruptions, MT / PT / ML at 80 % / 20 %.
//   Identity (Ristani et al. 2016; identity.py): one global object-to-track assignment
//     maximising the frames matched (IoU >= 0.5); IDF1 = 2 IDTP / (2 IDTP + IDFP + IDFN).
//   HOTA (Luiten et al. 2021; hota.py): for alpha = 0.05, 0.10, ..., 0.95, per frame the
//     Hungarian on IoU weighted by each pair's global alignment, pairs at IoU >= alpha
//     count; DetA = TP / (TP + FN + FP), AssA = mean over matches of the pair's
//     TPA / (TPA + FNA + FPA), HOTA = sqrt(DetA AssA), LocA = mean IoU; reported as the
//     mean over the 19 alphas (HOTA(0) and LocA(0) at alpha 0.05).
// Several sequences combine as TrackEval combines them: counts summed, AssA / AssRe /
// AssPr and LocA weighted by each sequence's HOTA TP, ratios recomputed.
// Objects are class-agnostic (MOTChallenge's single class); truth rows whose consider
// flag is 0 are removed before matching, as TrackEval's MOTChallenge preprocessing does.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "motion/track_table.h"

namespace graspkit::motion {

inline constexpr int kHotaAlphas = 19;  // 0.05, 0.10, ..., 0.95

struct ClearFigures {
  int64_t tp = 0, fn = 0, fp = 0, idsw = 0, mt = 0, pt = 0, ml = 0, frag = 0;
  double motp_sum = 0;
  double mota = 0, motp = 0, moda = 0, motal = 0, smota = 0, recall = 0, precision = 0, f1 = 0;
};

struct IdentityFigures {
  int64_t idtp = 0, idfn = 0, idfp = 0;
  double idf1 = 0, idp = 0, idr = 0;
};

struct HotaFigures {
  // Per alpha.
  std::array<double, kHotaAlphas> tp{}, fn{}, fp{}, loca{}, assa{}, assre{}, asspr{};
  std::array<double, kHotaAlphas> deta{}, detre{}, detpr{}, hota{}, owta{};
  // Means over the alphas (what TrackEval's summary prints), and at alpha 0.05.
  double mean_hota = 0, mean_deta = 0, mean_assa = 0, mean_loca = 0, mean_detre = 0, mean_detpr = 0;
  double mean_assre = 0, mean_asspr = 0, mean_owta = 0, hota0 = 0, loca0 = 0;
};

struct MotFigures {
  std::string sequence;  // "COMBINED" for the combination
  int64_t gt_ids = 0, tracker_ids = 0, gt_dets = 0, tracker_dets = 0, frames = 0;
  ClearFigures clear;
  IdentityFigures identity;
  HotaFigures hota;
};

struct MotOptions {
  double threshold = 0.5;        // CLEAR and Identity IoU threshold, (0, 1]
  bool keep_zero_marked = false;  // keep truth rows whose consider flag is 0
  Status Validate() const;
};

MotFigures EvaluateTracking(const TrackSequence& truth, const TrackSequence& tracks, const MotOptions& options);
MotFigures CombineTracking(const std::vector<MotFigures>& sequences);

// TrackEval's box IoU (xywh boxes; empty boxes never overlap).
double TrackEvalIou(const Box& a, const Box& b);

}  // namespace graspkit::motion
