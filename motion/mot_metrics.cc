// SPDX-License-Identifier: MIT
#include "motion/mot_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include <fmt/format.h>

#include "motion/assignment.h"

namespace graspkit::motion {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();  // numpy's finfo('float').eps

// One frame as TrackEval holds it: dense ids (0..G-1, 0..T-1 in sorted original id order)
// and the IoU matrix, truth rows by tracker columns, both in file order.
struct Frame {
  std::vector<int> gt, tr;
  std::vector<double> similarity;  // gt.size() x tr.size()
  double Sim(size_t i, size_t j) const { return similarity[i * tr.size() + j]; }
};

struct Prepared {
  std::vector<Frame> frames;
  int gt_ids = 0, tracker_ids = 0;
  int64_t gt_dets = 0, tracker_dets = 0;
};

std::vector<int> DenseIds(const std::vector<const TrackBox*>& rows, int& count) {
  std::vector<int> ids;
  for (const TrackBox* row : rows) ids.push_back(row->id);
  std::vector<int> unique = ids;
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  for (int& id : ids) id = static_cast<int>(std::lower_bound(unique.begin(), unique.end(), id) - unique.begin());
  count = static_cast<int>(unique.size());
  return ids;
}

Prepared Prepare(const TrackSequence& truth, const TrackSequence& tracks, const MotOptions& options) {
  Prepared data;
  const int frames = std::max(truth.frames, tracks.frames);
  std::vector<const TrackBox*> gt_rows, tr_rows;
  std::vector<int> gt_frame_of, tr_frame_of;
  for (const TrackBox& row : truth.rows)
    if (options.keep_zero_marked || row.score != 0) gt_rows.push_back(&row);
  for (const TrackBox& row : tracks.rows) tr_rows.push_back(&row);
  const std::vector<int> gt_dense = DenseIds(gt_rows, data.gt_ids);
  const std::vector<int> tr_dense = DenseIds(tr_rows, data.tracker_ids);
  data.gt_dets = static_cast<int64_t>(gt_rows.size());
  data.tracker_dets = static_cast<int64_t>(tr_rows.size());
  data.frames.resize(frames);
  std::vector<std::vector<const Box*>> gt_boxes(frames), tr_boxes(frames);
  for (size_t r = 0; r < gt_rows.size(); ++r) {
    data.frames[gt_rows[r]->frame - 1].gt.push_back(gt_dense[r]);
    gt_boxes[gt_rows[r]->frame - 1].push_back(&gt_rows[r]->box);
  }
  for (size_t r = 0; r < tr_rows.size(); ++r) {
    data.frames[tr_rows[r]->frame - 1].tr.push_back(tr_dense[r]);
    tr_boxes[tr_rows[r]->frame - 1].push_back(&tr_rows[r]->box);
  }
  for (int f = 0; f < frames; ++f) {
    Frame& frame = data.frames[f];
    frame.similarity.resize(frame.gt.size() * frame.tr.size());
    for (size_t i = 0; i < frame.gt.size(); ++i)
      for (size_t j = 0; j < frame.tr.size(); ++j)
        frame.similarity[i * frame.tr.size() + j] = TrackEvalIou(*gt_boxes[f][i], *tr_boxes[f][j]);
  }
  return data;
}

uint64_t PairKey(int g, int t) { return static_cast<uint64_t>(g) << 32 | static_cast<uint32_t>(t); }

// ---- CLEAR ---------------------------------------------------------------------------

void ClearRatios(ClearFigures& c) {
  const double gt = std::max<double>(1, c.tp + c.fn);
  c.mota = (c.tp - c.fp - c.idsw) / gt;
  c.motp = c.motp_sum / std::max<double>(1, c.tp);
  c.moda = (c.tp - c.fp) / gt;
  c.motal = (c.tp - c.fp - (c.idsw > 0 ? std::log10(static_cast<double>(c.idsw)) : 0.0)) / gt;
  c.smota = (c.motp_sum - c.fp - c.idsw) / gt;
  c.recall = c.tp / gt;
  c.precision = c.tp / std::max<double>(1, c.tp + c.fp);
  c.f1 = c.tp / std::max(1.0, c.tp + 0.5 * c.fn + 0.5 * c.fp);
}

ClearFigures Clear(const Prepared& data, double threshold) {
  ClearFigures c;
  if (data.tracker_dets == 0) {
    c.fn = data.gt_dets;
    c.ml = data.gt_ids;
    return c;
  }
  if (data.gt_dets == 0) {  // TrackEval returns the count alone, its ratios left at 0
    c.fp = data.tracker_dets;
    return c;
  }
  std::vector<int> gt_count(data.gt_ids, 0), matched_count(data.gt_ids, 0), frag_count(data.gt_ids, 0);
  std::vector<int> last_tracker(data.gt_ids, -1), previous_step(data.gt_ids, -1);
  std::vector<double> score;
  std::vector<int> matched_rows, matched_cols;
  for (const Frame& frame : data.frames) {
    const size_t ng = frame.gt.size(), nt = frame.tr.size();
    if (ng == 0) {
      c.fp += nt;
      continue;
    }
    if (nt == 0) {  // as TrackEval: the previous step's matches survive an empty frame
      c.fn += ng;
      for (int g : frame.gt) ++gt_count[g];
      continue;
    }
    score.assign(ng * nt, 0);
    for (size_t i = 0; i < ng; ++i)
      for (size_t j = 0; j < nt; ++j) {
        const double sim = frame.Sim(i, j);
        score[i * nt + j] = sim < threshold - kEps ? 0 : 1000.0 * (frame.tr[j] == previous_step[frame.gt[i]]) + sim;
      }
    const Assignment match = SolveMaxAssignment(score, static_cast<int>(ng), static_cast<int>(nt));
    matched_rows.clear();
    matched_cols.clear();
    for (size_t k = 0; k < match.rows.size(); ++k)
      if (score[match.rows[k] * nt + match.cols[k]] > 0 + kEps) {
        matched_rows.push_back(match.rows[k]);
        matched_cols.push_back(match.cols[k]);
      }
    for (size_t k = 0; k < matched_rows.size(); ++k) {
      const int g = frame.gt[matched_rows[k]], t = frame.tr[matched_cols[k]];
      if (last_tracker[g] >= 0 && last_tracker[g] != t) ++c.idsw;
    }
    for (int g : frame.gt) ++gt_count[g];
    std::vector<int> was_tracked = previous_step;
    std::fill(previous_step.begin(), previous_step.end(), -1);
    for (size_t k = 0; k < matched_rows.size(); ++k) {
      const int g = frame.gt[matched_rows[k]], t = frame.tr[matched_cols[k]];
      ++matched_count[g];
      last_tracker[g] = t;
      previous_step[g] = t;
      if (was_tracked[g] < 0) ++frag_count[g];
      c.motp_sum += frame.Sim(matched_rows[k], matched_cols[k]);
    }
    const int64_t matches = static_cast<int64_t>(matched_rows.size());
    c.tp += matches;
    c.fn += ng - matches;
    c.fp += nt - matches;
  }
  for (int g = 0; g < data.gt_ids; ++g) {
    if (gt_count[g] == 0) continue;
    const double ratio = static_cast<double>(matched_count[g]) / gt_count[g];
    if (ratio > 0.8) ++c.mt;
    else if (ratio >= 0.2) ++c.pt;
    if (frag_count[g] > 0) c.frag += frag_count[g] - 1;
  }
  c.ml = data.gt_ids - c.mt - c.pt;
  ClearRatios(c);
  return c;
}

// ---- Identity ------------------------------------------------------------------------

void IdentityRatios(IdentityFigures& d) {
  d.idr = d.idtp / std::max<double>(1, d.idtp + d.idfn);
  d.idp = d.idtp / std::max<double>(1, d.idtp + d.idfp);
  d.idf1 = d.idtp / std::max(1.0, d.idtp + 0.5 * d.idfp + 0.5 * d.idfn);
}

// The largest total of frames matched over one-to-one object-track pairs. Solved per
// connected part of the graph of pairs ever matched: the optimum is the same as
// TrackEval's one big assignment, at a fraction of the cost when there are many ids.
int64_t BestIdentityMatches(const std::unordered_map<uint64_t, int>& potential, int gt_ids, int tracker_ids) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(potential.size());
  for (const auto& entry : potential)
    edges.emplace_back(static_cast<int>(entry.first >> 32), static_cast<int>(entry.first & 0xffffffffu));
  int64_t total = 0;
  for (const AssignmentPart& part : ConnectedParts(edges, gt_ids, tracker_ids)) {
    std::vector<double> score(part.rows.size() * part.cols.size(), 0);
    for (size_t i = 0; i < part.rows.size(); ++i)
      for (size_t j = 0; j < part.cols.size(); ++j)
        if (auto it = potential.find(PairKey(part.rows[i], part.cols[j])); it != potential.end())
          score[i * part.cols.size() + j] = it->second;
    const Assignment match = SolveMaxAssignment(score, static_cast<int>(part.rows.size()), static_cast<int>(part.cols.size()));
    for (size_t k = 0; k < match.rows.size(); ++k)
      total += static_cast<int64_t>(score[match.rows[k] * part.cols.size() + match.cols[k]]);
  }
  return total;
}

IdentityFigures Identity(const Prepared& data, double threshold) {
  IdentityFigures d;
  if (data.tracker_dets == 0) {
    d.idfn = data.gt_dets;
    return d;
  }
  if (data.gt_dets == 0) {
    d.idfp = data.tracker_dets;
    return d;
  }
  std::unordered_map<uint64_t, int> potential;
  for (const Frame& frame : data.frames)
    for (size_t i = 0; i < frame.gt.size(); ++i)
      for (size_t j = 0; j < frame.tr.size(); ++j)
        if (frame.Sim(i, j) >= threshold) ++potential[PairKey(frame.gt[i], frame.tr[j])];
  d.idtp = BestIdentityMatches(potential, data.gt_ids, data.tracker_ids);
  d.idfn = data.gt_dets - d.idtp;
  d.idfp = data.tracker_dets - d.idtp;
  IdentityRatios(d);
  return d;
}

// ---- HOTA ----------------------------------------------------------------------------

double Alpha(int a) { return 0.05 + a * 0.05; }  // numpy.arange(0.05, 0.99, 0.05)

double Mean(const std::array<double, kHotaAlphas>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / kHotaAlphas;
}

void HotaRatios(HotaFigures& h) {
  for (int a = 0; a < kHotaAlphas; ++a) {
    h.detre[a] = h.tp[a] / std::max(1.0, h.tp[a] + h.fn[a]);
    h.detpr[a] = h.tp[a] / std::max(1.0, h.tp[a] + h.fp[a]);
    h.deta[a] = h.tp[a] / std::max(1.0, h.tp[a] + h.fn[a] + h.fp[a]);
    h.hota[a] = std::sqrt(h.deta[a] * h.assa[a]);
    h.owta[a] = std::sqrt(h.detre[a] * h.assa[a]);
  }
  h.mean_hota = Mean(h.hota);
  h.mean_deta = Mean(h.deta);
  h.mean_assa = Mean(h.assa);
  h.mean_loca = Mean(h.loca);
  h.mean_detre = Mean(h.detre);
  h.mean_detpr = Mean(h.detpr);
  h.mean_assre = Mean(h.assre);
  h.mean_asspr = Mean(h.asspr);
  h.mean_owta = Mean(h.owta);
  h.hota0 = h.hota[0];
  h.loca0 = h.loca[0];
}

HotaFigures Hota(const Prepared& data) {
  HotaFigures h;
  if (data.tracker_dets == 0 || data.gt_dets == 0) {
    (data.tracker_dets == 0 ? h.fn : h.fp).fill(static_cast<double>(data.tracker_dets == 0 ? data.gt_dets : data.tracker_dets));
    h.loca.fill(1);
    HotaRatios(h);
    return h;
  }
  std::unordered_map<uint64_t, double> potential;
  std::vector<double> gt_count(data.gt_ids, 0), tr_count(data.tracker_ids, 0);
  std::vector<double> row_sum, col_sum;
  for (const Frame& frame : data.frames) {
    const size_t ng = frame.gt.size(), nt = frame.tr.size();
    row_sum.assign(ng, 0);
    col_sum.assign(nt, 0);
    for (size_t i = 0; i < ng; ++i)
      for (size_t j = 0; j < nt; ++j) {
        row_sum[i] += frame.Sim(i, j);
        col_sum[j] += frame.Sim(i, j);
      }
    for (size_t i = 0; i < ng; ++i)
      for (size_t j = 0; j < nt; ++j) {
        const double sim = frame.Sim(i, j);
        const double denom = col_sum[j] + row_sum[i] - sim;
        if (sim != 0 && denom > 0 + kEps) potential[PairKey(frame.gt[i], frame.tr[j])] += sim / denom;
      }
    for (int g : frame.gt) gt_count[g] += 1;
    for (int t : frame.tr) tr_count[t] += 1;
  }
  auto alignment = [&](int g, int t) {
    auto it = potential.find(PairKey(g, t));
    if (it == potential.end()) return 0.0;
    return it->second / (gt_count[g] + tr_count[t] - it->second);
  };
  std::unordered_map<uint64_t, std::array<int, kHotaAlphas>> matches;
  std::vector<double> score;
  for (const Frame& frame : data.frames) {
    const size_t ng = frame.gt.size(), nt = frame.tr.size();
    if (ng == 0 || nt == 0) {
      for (int a = 0; a < kHotaAlphas; ++a) (ng == 0 ? h.fp[a] : h.fn[a]) += static_cast<double>(ng == 0 ? nt : ng);
      continue;
    }
    score.resize(ng * nt);
    for (size_t i = 0; i < ng; ++i)
      for (size_t j = 0; j < nt; ++j) score[i * nt + j] = alignment(frame.gt[i], frame.tr[j]) * frame.Sim(i, j);
    const Assignment match = SolveMaxAssignment(score, static_cast<int>(ng), static_cast<int>(nt));
    for (int a = 0; a < kHotaAlphas; ++a) {
      int count = 0;
      for (size_t k = 0; k < match.rows.size(); ++k) {
        const double sim = frame.Sim(match.rows[k], match.cols[k]);
        if (sim < Alpha(a) - kEps) continue;
        ++count;
        h.loca[a] += sim;
        auto [it, added] = matches.try_emplace(PairKey(frame.gt[match.rows[k]], frame.tr[match.cols[k]]));
        if (added) it->second.fill(0);
        ++it->second[a];
      }
      h.tp[a] += count;
      h.fn[a] += static_cast<double>(ng) - count;
      h.fp[a] += static_cast<double>(nt) - count;
    }
  }
  for (const auto& [key, counts] : matches) {
    const double gc = gt_count[key >> 32], tc = tr_count[key & 0xffffffffu];
    for (int a = 0; a < kHotaAlphas; ++a) {
      const double m = counts[a];
      h.assa[a] += m * (m / std::max(1.0, gc + tc - m));
      h.assre[a] += m * (m / std::max(1.0, gc));
      h.asspr[a] += m * (m / std::max(1.0, tc));
    }
  }
  for (int a = 0; a < kHotaAlphas; ++a) {
    h.assa[a] /= std::max(1.0, h.tp[a]);
    h.assre[a] /= std::max(1.0, h.tp[a]);
    h.asspr[a] /= std::max(1.0, h.tp[a]);
    h.loca[a] = std::max(1e-10, h.loca[a]) / std::max(1e-10, h.tp[a]);
  }
  HotaRatios(h);
  return h;
}

}  // namespace

Status MotOptions::Validate() const {
  if (!(threshold > 0 && threshold <= 1))
    return Fail(fmt::format("threshold: value must be within (0, 1], got {}", threshold));
  return {};
}

double TrackEvalIou(const Box& a, const Box& b) {
  const double iw = std::max(std::min(a.x1, b.x1) - std::max(a.x0, b.x0), 0.0);
  const double ih = std::max(std::min(a.y1, b.y1) - std::max(a.y0, b.y0), 0.0);
  double intersection = iw * ih;
  const double area_a = (a.x1 - a.x0) * (a.y1 - a.y0), area_b = (b.x1 - b.x0) * (b.y1 - b.y0);
  double union_area = area_a + area_b - intersection;
  if (area_a <= 0 + kEps || area_b <= 0 + kEps || intersection < 0 + kEps || union_area <= 0 + kEps) intersection = 0;
  if (union_area <= 0 + kEps) union_area = 1;
  return intersection / union_area;
}

MotFigures EvaluateTracking(const TrackSequence& truth, const TrackSequence& tracks, const MotOptions& options) {
  const Prepared data = Prepare(truth, tracks, options);
  MotFigures figures;
  figures.sequence = truth.name;
  figures.gt_ids = data.gt_ids;
  figures.tracker_ids = data.tracker_ids;
  figures.gt_dets = data.gt_dets;
  figures.tracker_dets = data.tracker_dets;
  figures.frames = static_cast<int64_t>(data.frames.size());
  figures.clear = Clear(data, options.threshold);
  figures.identity = Identity(data, options.threshold);
  figures.hota = Hota(data);
  return figures;
}

MotFigures CombineTracking(const std::vector<MotFigures>& sequences) {
  MotFigures all;
  all.sequence = "COMBINED";
  std::array<double, kHotaAlphas> loca_sum{}, assa_sum{}, assre_sum{}, asspr_sum{};
  for (const MotFigures& s : sequences) {
    all.gt_ids += s.gt_ids;
    all.tracker_ids += s.tracker_ids;
    all.gt_dets += s.gt_dets;
    all.tracker_dets += s.tracker_dets;
    all.frames += s.frames;
    ClearFigures& c = all.clear;
    c.tp += s.clear.tp, c.fn += s.clear.fn, c.fp += s.clear.fp, c.idsw += s.clear.idsw;
    c.mt += s.clear.mt, c.pt += s.clear.pt, c.ml += s.clear.ml, c.frag += s.clear.frag;
    c.motp_sum += s.clear.motp_sum;
    all.identity.idtp += s.identity.idtp, all.identity.idfn += s.identity.idfn, all.identity.idfp += s.identity.idfp;
    for (int a = 0; a < kHotaAlphas; ++a) {
      all.hota.tp[a] += s.hota.tp[a], all.hota.fn[a] += s.hota.fn[a], all.hota.fp[a] += s.hota.fp[a];
      loca_sum[a] += s.hota.loca[a] * s.hota.tp[a];
      assa_sum[a] += s.hota.assa[a] * s.hota.tp[a];
      assre_sum[a] += s.hota.assre[a] * s.hota.tp[a];
      asspr_sum[a] += s.hota.asspr[a] * s.hota.tp[a];
    }
  }
  ClearRatios(all.clear);
  IdentityRatios(all.identity);
  for (int a = 0; a < kHotaAlphas; ++a) {
    all.hota.assa[a] = assa_sum[a] / std::max(1.0, all.hota.tp[a]);
    all.hota.assre[a] = assre_sum[a] / std::max(1.0, all.hota.tp[a]);
    all.hota.asspr[a] = asspr_sum[a] / std::max(1.0, all.hota.tp[a]);
    all.hota.loca[a] = std::max(1e-10, loca_sum[a]) / std::max(1e-10, all.hota.tp[a]);
  }
  HotaRatios(all.hota);
  return all;
}

}  // namespace graspkit::motion
