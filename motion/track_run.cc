// SPDX-License-Identifier: MIT
#include "motion/track_run.h"


#include <fmt/format.h>

#include "motion/mot_eval.h"
#include "motion/track_draw.h"
#include "motion/track_io.h"

namespace graspkit::motion {

Status RunTrack(const TrackRunOptions& options, Report& report) {
  if (auto ok = options.tracker.Validate(); !ok) return ok;
  auto input = options.frames.empty() ? ReadTracks(options.detections, MotRole::kResults, options.read, report)
                                      : ReadCocoResultTracks(options.detections, options.frames, options.read, report);
  if (!input) return Fail(input.error());
  std::optional<TrackSet> truth;
  if (!options.truth.empty()) {
    formats::ReadOptions read = options.read;
    read.format.reset();
    auto t = ReadTracks(options.truth, MotRole::kTruth, read, report);
    if (!t) return Fail(t.error());
    truth = std::move(*t);
  }
  std::vector<TrackSequence> tracks;
  nlohmann::ordered_json per_sequence = nlohmann::ordered_json::array();
  TrackStats total;
  double length_sum = 0;
  std::string text = fmt::format("{:<16} {:>7} {:>7} {:>9} {:>10} {:>7} {:>11}\n", "sequence", "frames", "tracks",
                                 "numbered", "unnumbered", "filled", "mean length");
  for (const TrackSequence& sequence : input->sequences) {
    TrackStats stats;
    tracks.push_back(TrackDetections(sequence, options.tracker, stats));
    text += fmt::format("{:<16} {:>7} {:>7} {:>9} {:>10} {:>7} {:>11.1f}\n", sequence.name.substr(0, 16), stats.frames,
                        stats.tracks, stats.numbered, stats.unnumbered, stats.filled, stats.mean_length);
    per_sequence.push_back({{"sequence", sequence.name},
                            {"frames", stats.frames},
                            {"tracks", stats.tracks},
                            {"numbered", stats.numbered},
                            {"unnumbered", stats.unnumbered},
                            {"filled", stats.filled},
                            {"mean_track_length", stats.mean_length}});
    total.frames += stats.frames;
    total.tracks += stats.tracks;
    total.numbered += stats.numbered;
    total.unnumbered += stats.unnumbered;
    length_sum += stats.mean_length * stats.tracks;
  }
  if (auto ok = WriteTracks(*input, tracks, options.out, options.to, options.overwrite, report); !ok) return ok;
  report.figures()["method"] = TrackMethodName(options.tracker.method);
  report.figures()["sequences"] = per_sequence;
  report.figures()["tracks"] = total.tracks;
  report.figures()["mean_track_length"] = total.tracks ? length_sum / total.tracks : 0;
  report.text() += fmt::format("method: {}\n", TrackMethodName(options.tracker.method)) + text;
  if (truth) {
    GRASPKIT_TRY(const std::vector<MotFigures> figures,  // sequences tracked beyond the truth go unscored
                 ScoreSequences(truth->sequences, tracks, {}, ExtraResults::kIgnore, options.out.string()));
    Report scores;
    ReportTracking(figures, CombineTracking(figures), scores);
    report.figures()["scores"] = scores.figures();
    report.text() += scores.text();
  }
  if (!options.draw.empty()) {
    int64_t pictures = 0;
    for (const TrackSequence& t : tracks) {
      GRASPKIT_TRY(const int64_t n, DrawTracks(t, tracks.size() == 1 ? options.draw : options.draw / t.name, {}, report));
      pictures += n;
    }
    report.text() += fmt::format("drew {} frames: {}\n", pictures, options.draw.string());
  }
  report.text() += "wrote " + options.out.string() + "\n";
  return {};
}

}  // namespace graspkit::motion
