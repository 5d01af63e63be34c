// SPDX-License-Identifier: MIT
#include "motion/predict_tracks.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "motion/prediction_file.h"
#include "motion/track_io.h"

namespace graspkit::motion {
Status PredictTracksOptions::Validate() const {
  GRASPKIT_RETURN_IF_ERROR(physics.Validate());
  if (frames < 1 || frames > 64) return Fail(fmt::format("frames: value must be within [1, 64], got {}", frames));
  if (horizon < 1 || horizon > 1000) return Fail(fmt::format("horizon: value must be within [1, 1000], got {}", horizon));
  if (interval < 1 || interval > 1000000)
    return Fail(fmt::format("interval: value must be within [1, 1000000], got {}", interval));
  if (!(fps > 0 && fps <= 10000)) return Fail(fmt::format("fps: value must be within (0, 10000], got {}", fps));
  if (every < 1 || every > 1000000) return Fail(fmt::format("every: value must be within [1, 1000000], got {}", every));
  return {};
}

Status RunPredictTracks(const PredictTracksOptions& o, Report& report) {
  GRASPKIT_RETURN_IF_ERROR(o.Validate());
  GRASPKIT_TRY(const TrackSet set, ReadTracks(o.tracks, MotRole::kResults, o.read, report));
  std::string predictions, truth;
  int64_t predicted = 0, with_truth = 0;
  for (const TrackSequence& sequence : set.sequences) {
    // Each track's rows by frame.
    std::map<int, std::map<int, size_t>> rows_of;
    for (size_t r = 0; r < sequence.rows.size(); ++r) {
      if (sequence.rows[r].id < 0 && set.dataset) {  // an object no track took
        report.Count("objects without a track_id skipped");
        continue;
      }
      if (sequence.rows[r].id < 0)
        return Fail(fmt::format("frame {} holds a box without a track id: number the detections with graspkit track first",
                                sequence.rows[r].frame),
                    o.tracks.string());
      rows_of[sequence.rows[r].id][sequence.rows[r].frame] = r;
    }
    struct Window {
      int frame, track;
    };
    std::vector<Window> windows;
    for (const auto& [track, by_frame] : rows_of)
      for (const auto& [frame, row] : by_frame) {
        if ((frame - 1) % o.every != 0) continue;
        bool full = true;
        for (int i = 1; i < o.frames && full; ++i) full = by_frame.count(frame - i * o.interval) > 0;
        if (full) windows.push_back({frame, track});
      }
    // Objects seen at one frame ride one platform: adjacent, as PredictPhysics groups them.
    std::stable_sort(windows.begin(), windows.end(), [](const Window& a, const Window& b) { return a.frame < b.frame; });
    std::vector<PredictItem> items;
    for (const Window& w : windows) {
      const auto& by_frame = rows_of.at(w.track);
      PredictItem item;
      item.id = fmt::format("{}/{}/{}", sequence.name, w.track, w.frame);
      item.group = fmt::format("{}/{}", sequence.name, w.frame);
      for (int i = o.frames - 1; i >= 0; --i) {
        const int f = w.frame - i * o.interval;
        const TrackBox& row = sequence.rows[by_frame.at(f)];
        item.observed.push_back({f / o.fps, row.Centre(), row.angle_rad});
      }
      const TrackBox& last = sequence.rows[by_frame.at(w.frame)];
      item.class_name = last.category >= 0 ? std::to_string(last.category) : "";
      if (set.dataset) item.class_name = set.dataset->CategoryName(last.category);
      for (int k = 1; k <= o.horizon; ++k) item.future_t_s.push_back((w.frame + k * o.interval) / o.fps);
      items.push_back(std::move(item));
    }
    const auto steps = PredictPhysics(items, o.physics);
    for (size_t n = 0; n < items.size(); ++n) {
      AppendPredictionSample(predictions, items[n].id, items[n].class_name, steps[n]);
      ++predicted;
      // Where the track really was at the predicted frames, when it was seen there.
      const auto& by_frame = rows_of.at(windows[n].track);
      std::vector<PredictedStep> real;
      for (int k = 1; k <= o.horizon; ++k) {
        const auto it = by_frame.find(windows[n].frame + k * o.interval);
        if (it == by_frame.end()) break;
        real.push_back({sequence.rows[it->second].Centre(), sequence.rows[it->second].angle_rad});
      }
      if (static_cast<int>(real.size()) == o.horizon) {
        AppendPredictionSample(truth, items[n].id, items[n].class_name, real);
        ++with_truth;
      }
    }
  }
  const std::string method = PredictMethodName(o.physics.method);
  const std::string header = "\"method\": " + nlohmann::json(method).dump() + ", \"observe\": \"tracks\"";
  GRASPKIT_RETURN_IF_ERROR(WritePredictionFile(o.out, header, {predictions}, o.overwrite));
  if (!o.future_truth.empty())
    GRASPKIT_RETURN_IF_ERROR(WritePredictionFile(o.future_truth, "\"method\": \"tracks\", \"observe\": \"tracks\"", {truth},
                                                 o.overwrite));
  report.figures()["method"] = method;
  report.figures()["predicted"] = predicted;
  if (!o.future_truth.empty()) report.figures()["with_future"] = with_truth;
  report.text() += fmt::format("predicted {} tracked objects' grasp points {} steps of {} frames ahead ({}): {}\n", predicted,
                               o.horizon, o.interval, method, o.out.string());
  if (!o.future_truth.empty())
    report.text() += fmt::format("{} of them were tracked to the last step: {}\n", with_truth, o.future_truth.string());
  return {};
}

}  // namespace graspkit::motion
