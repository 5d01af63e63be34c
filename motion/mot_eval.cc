// SPDX-License-Identifier: MIT
#include "motion/mot_eval.h"

#include <map>

#include <fmt/format.h>

namespace graspkit::motion {
namespace {

nlohmann::ordered_json FiguresJson(const MotFigures& m) {
  nlohmann::ordered_json j;
  j["sequence"] = m.sequence;
  j["HOTA"] = m.hota.mean_hota;
  j["DetA"] = m.hota.mean_deta;
  j["AssA"] = m.hota.mean_assa;
  j["LocA"] = m.hota.mean_loca;
  j["DetRe"] = m.hota.mean_detre;
  j["DetPr"] = m.hota.mean_detpr;
  j["AssRe"] = m.hota.mean_assre;
  j["AssPr"] = m.hota.mean_asspr;
  j["OWTA"] = m.hota.mean_owta;
  j["HOTA(0)"] = m.hota.hota0;
  j["LocA(0)"] = m.hota.loca0;
  j["MOTA"] = m.clear.mota;
  j["MOTP"] = m.clear.motp;
  j["MODA"] = m.clear.moda;
  j["MOTAL"] = m.clear.motal;
  j["sMOTA"] = m.clear.smota;
  j["CLR_Re"] = m.clear.recall;
  j["CLR_Pr"] = m.clear.precision;
  j["CLR_F1"] = m.clear.f1;
  j["CLR_TP"] = m.clear.tp;
  j["CLR_FN"] = m.clear.fn;
  j["CLR_FP"] = m.clear.fp;
  j["IDSW"] = m.clear.idsw;
  j["MT"] = m.clear.mt;
  j["PT"] = m.clear.pt;
  j["ML"] = m.clear.ml;
  j["Frag"] = m.clear.frag;
  j["IDF1"] = m.identity.idf1;
  j["IDP"] = m.identity.idp;
  j["IDR"] = m.identity.idr;
  j["IDTP"] = m.identity.idtp;
  j["IDFN"] = m.identity.idfn;
  j["IDFP"] = m.identity.idfp;
  j["gt_ids"] = m.gt_ids;
  j["tracker_ids"] = m.tracker_ids;
  j["gt_dets"] = m.gt_dets;
  j["tracker_dets"] = m.tracker_dets;
  j["frames"] = m.frames;
  return j;
}

std::string Row(const MotFigures& m) {
  return fmt::format("{:<16} {:6.2f} {:6.2f} {:6.2f} {:6.2f} {:6.2f} {:6.2f} {:6.2f} {:6.2f} {:6.2f} {:5d} {:5d} {:4d} {:4d} {:4d}\n",
                     m.sequence.substr(0, 16), 100 * m.hota.mean_hota, 100 * m.hota.mean_deta, 100 * m.hota.mean_assa,
                     100 * m.hota.mean_loca, 100 * m.clear.mota, 100 * m.clear.motp, 100 * m.identity.idf1,
                     100 * m.identity.idp, 100 * m.identity.idr, m.clear.idsw, m.clear.frag, m.clear.mt, m.clear.pt,
                     m.clear.ml);
}

}  // namespace

void ReportTracking(const std::vector<MotFigures>& sequences, const MotFigures& combined, Report& report) {
  std::string text = fmt::format("{:<16} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>5} {:>5} {:>4} {:>4} {:>4}\n",
                                 "sequence", "HOTA", "DetA", "AssA", "LocA", "MOTA", "MOTP", "IDF1", "IDP", "IDR", "IDSW",
                                 "Frag", "MT", "PT", "ML");
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const MotFigures& m : sequences) {
    text += Row(m);
    list.push_back(FiguresJson(m));
  }
  if (sequences.size() > 1) text += Row(combined);
  text += "(percent; HOTA, DetA, AssA, LocA: means over IoU thresholds 0.05..0.95; MOTA, MOTP, IDF1: IoU 0.5; "
          "TrackEval's definitions)\n";
  report.text() += text;
  report.figures()["sequences"] = list;
  report.figures()["combined"] = FiguresJson(combined);
}

Result<std::vector<MotFigures>> ScoreSequences(const std::vector<TrackSequence>& truth,
                                               const std::vector<TrackSequence>& results, const MotOptions& options,
                                               ExtraResults extra, const std::string& results_path) {
  std::map<std::string, const TrackSequence*> by_name;
  for (const TrackSequence& s : results) by_name[s.name] = &s;
  const bool one_to_one = truth.size() == 1 && results.size() == 1;
  std::vector<MotFigures> figures;
  for (const TrackSequence& t : truth) {
    const TrackSequence* r = one_to_one ? &results[0] : nullptr;
    if (!r) {
      auto it = by_name.find(t.name);
      if (it == by_name.end())
        return Fail(fmt::format("no results for sequence '{}' (results hold {} sequences)", t.name, results.size()),
                    results_path);
      r = it->second;
      by_name.erase(it);
    }
    for (const TrackBox& row : r->rows)
      if (row.id < 0)
        return Fail(fmt::format("frame {} holds a box without a track id: these are detections; number them with "
                                "graspkit track first",
                                row.frame),
                    results_path);
    figures.push_back(EvaluateTracking(t, *r, options));
  }
  if (!one_to_one && !by_name.empty() && extra == ExtraResults::kRefuse)
    return Fail(fmt::format("results for sequence '{}', which the truth does not have", by_name.begin()->first),
                results_path);
  return figures;
}

Status EvaluateMot(const MotEvalOptions& options, Report& report) {
  if (auto ok = options.metrics.Validate(); !ok) return ok;
  auto truth = ReadTracks(options.truth, MotRole::kTruth, options.read, report);
  if (!truth) return Fail(truth.error());
  formats::ReadOptions read = options.read;
  read.format.reset();
  auto results = ReadTracks(options.results, MotRole::kResults, read, report);
  if (!results) return Fail(results.error());
  if (results->dataset)  // a dataset's objects without a track_id were not tracked: not part of the result
    for (TrackSequence& s : results->sequences) {
      const size_t before = s.rows.size();
      std::erase_if(s.rows, [](const TrackBox& r) { return r.id < 0; });
      if (s.rows.size() != before) {
        report.Count("objects without a track_id ignored (not tracked)", static_cast<int64_t>(before - s.rows.size()));
        s.Index();
      }
    }
  GRASPKIT_TRY(const std::vector<MotFigures> figures,
               ScoreSequences(truth->sequences, results->sequences, options.metrics, ExtraResults::kRefuse,
                              options.results.string()));
  ReportTracking(figures, CombineTracking(figures), report);
  return {};
}

}  // namespace graspkit::motion
