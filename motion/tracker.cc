// SPDX-License-Identifier: MIT
#include "motion/tracker.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "motion/assignment.h"
#include "motion/box_kalman.h"
#include "motion/mot_metrics.h"

namespace graspkit::motion {
namespace {

// Collects the numbered detections; ids are renumbered 1, 2, ... in the order tracks are
// first reported, so trackers that make and drop tentative tracks still give dense ids.
class Numbering {
 public:
  explicit Numbering(const TrackSequence& detections) : detections_(detections) {
    result_.rows.reserve(detections.rows.size());
  }
  // Internal ids are 1, 2, ... as each tracker makes its tracks.
  void Emit(size_t row, int internal_id) {
    if (internal_id >= static_cast<int>(ids_.size())) ids_.resize(internal_id + 1, 0);
    int& id = ids_[internal_id];
    TrackBox out = detections_.rows[row];
    if (id == 0) {
      id = static_cast<int>(spans_.size()) + 1;
      spans_.emplace_back(out.frame, out.frame);
    }
    out.id = id;
    spans_[id - 1].second = out.frame;
    result_.rows.push_back(out);
  }
  TrackSequence Finish(TrackStats& stats) {
    result_.name = detections_.name;
    result_.frames = detections_.frames;
    result_.frame_images = detections_.frame_images;
    result_.Index();
    stats.tracks = static_cast<int64_t>(spans_.size());
    stats.numbered = static_cast<int64_t>(result_.rows.size());
    stats.unnumbered = static_cast<int64_t>(detections_.rows.size()) - stats.numbered;
    stats.frames = detections_.frames;
    double length = 0;
    for (const auto& span : spans_) length += span.second - span.first + 1;
    stats.mean_length = spans_.empty() ? 0 : length / spans_.size();
    return std::move(result_);
  }

 private:
  const TrackSequence& detections_;
  std::vector<int> ids_;                      // internal id -> output id, 0 = not reported yet
  std::vector<std::pair<int, int>> spans_;    // output id - 1 -> first and last frame
  TrackSequence result_;
};

std::vector<size_t> FrameDetections(const TrackSequence& detections, int frame, double min_score) {
  std::vector<size_t> rows;
  const auto [first, last] = detections.FrameRows(frame);
  for (size_t r = first; r < last; ++r)
    if (detections.rows[r].score >= min_score) rows.push_back(r);
  return rows;
}

// ---- greedy and hungarian: centre distance ------------------------------------------

struct CentreTrack {
  int id = 0;
  int hits = 1;
  Point last;
  int last_frame = 0;
  Point velocity{0, 0};  // px per frame
  double omega = 0;      // rad per frame about the turntable centre, clockwise
  bool moving = false;   // velocity / omega measured at least once
};

Point Rotate(const Point& p, const Point& c, double angle) {
  const double cs = std::cos(angle), sn = std::sin(angle);
  const Point d = p - c;
  return {c.x + cs * d.x - sn * d.y, c.y + sn * d.x + cs * d.y};
}

Point PredictCentre(const CentreTrack& t, int frame, const TrackerOptions& o) {
  const double dt = frame - t.last_frame;
  if (!t.moving || o.motion == MotionPrior::kNone) return t.last;
  if (o.motion == MotionPrior::kRotation) return Rotate(t.last, *o.turntable_centre, t.omega * dt);
  return t.last + t.velocity * dt;
}

void UpdateCentre(CentreTrack& t, const Point& z, int frame, const TrackerOptions& o) {
  const double dt = frame - t.last_frame;
  // Smoothed rates (half the new measurement): detector jitter is not taken for motion.
  const double keep = t.moving ? 0.5 : 0.0;
  const Point v = (z - t.last) * (1 / dt);
  t.velocity = t.velocity * keep + v * (1 - keep);
  if (o.motion == MotionPrior::kRotation) {
    const Point c = *o.turntable_centre;
    const double a = std::atan2(z.y - c.y, z.x - c.x) - std::atan2(t.last.y - c.y, t.last.x - c.x);
    const double step = std::remainder(a, 2 * M_PI) / dt;
    t.omega = t.omega * keep + step * (1 - keep);
  }
  t.moving = true;
  t.last = z;
  t.last_frame = frame;
}

TrackSequence TrackByCentre(const TrackSequence& detections, const TrackerOptions& o, TrackStats& stats) {
  Numbering numbering(detections);
  std::vector<CentreTrack> tracks;
  int next_id = 1;
  const int max_age = o.MaxAge();
  const int min_hits = o.MinHits();
  std::vector<std::tuple<double, int, int>> pairs;
  std::vector<double> cost;
  for (int frame = 1; frame <= detections.frames; ++frame) {
    // Tentative tracks (fewer than min_hits) end at their first miss; others after max_age.
    std::erase_if(tracks, [&](const CentreTrack& t) {
      return frame - t.last_frame - 1 > (t.hits < min_hits ? 0 : max_age);
    });
    const std::vector<size_t> rows = FrameDetections(detections, frame, o.min_score);
    std::vector<Point> predicted;
    for (const CentreTrack& t : tracks) predicted.push_back(PredictCentre(t, frame, o));
    std::vector<int> track_of(rows.size(), -1);
    std::vector<char> track_taken(tracks.size(), 0);
    // Established tracks choose first, tentative ones take what is left (one stage when
    // min_hits is 1).
    for (const bool established : {true, false}) {
      auto eligible = [&](size_t t) {
        return !track_taken[t] && (min_hits <= 1 ? established : (tracks[t].hits >= min_hits) == established);
      };
      if (o.method == TrackMethod::kGreedy) {
        pairs.clear();
        for (size_t t = 0; t < tracks.size(); ++t) {
          if (!eligible(t)) continue;
          for (size_t d = 0; d < rows.size(); ++d) {
            if (track_of[d] >= 0) continue;
            const double distance = cv::norm(detections.rows[rows[d]].Centre() - predicted[t]);
            if (distance < o.gate_px) pairs.emplace_back(distance, static_cast<int>(t), static_cast<int>(d));
          }
        }
        std::sort(pairs.begin(), pairs.end());
        for (const auto& [distance, t, d] : pairs)
          if (!track_taken[t] && track_of[d] < 0) {
            track_taken[t] = 1;
            track_of[d] = t;
          }
      } else if (!tracks.empty() && !rows.empty()) {
        // Pairs beyond the gate (or not eligible) cost more than any set of gated pairs can:
        // the assignment takes as many gated pairs as possible, then the least total distance.
        const double beyond = o.gate_px * (std::min(tracks.size(), rows.size()) + 1);
        cost.assign(tracks.size() * rows.size(), 0);
        std::vector<char> gated(cost.size(), 0);
        for (size_t t = 0; t < tracks.size(); ++t)
          for (size_t d = 0; d < rows.size(); ++d) {
            const double distance = cv::norm(detections.rows[rows[d]].Centre() - predicted[t]);
            const bool allowed = eligible(t) && track_of[d] < 0 && distance < o.gate_px;
            cost[t * rows.size() + d] = allowed ? distance : beyond;
            gated[t * rows.size() + d] = allowed;
          }
        for (const AssignmentPart& part :
             ConnectedParts(gated, static_cast<int>(tracks.size()), static_cast<int>(rows.size()))) {
          const std::vector<double> sub = PartMatrix(cost, static_cast<int>(rows.size()), part);
          const Assignment match = SolveAssignment(sub, static_cast<int>(part.rows.size()), static_cast<int>(part.cols.size()));
          for (size_t k = 0; k < match.rows.size(); ++k)
            if (sub[match.rows[k] * part.cols.size() + match.cols[k]] < o.gate_px) {
              track_of[part.cols[match.cols[k]]] = part.rows[match.rows[k]];
              track_taken[part.rows[match.rows[k]]] = 1;
            }
        }
      }
      if (min_hits <= 1) break;
    }
    for (size_t d = 0; d < rows.size(); ++d) {
      const Point z = detections.rows[rows[d]].Centre();
      if (track_of[d] >= 0) {
        ++tracks[track_of[d]].hits;
        UpdateCentre(tracks[track_of[d]], z, frame, o);
        numbering.Emit(rows[d], tracks[track_of[d]].id);
      } else {
        CentreTrack t;
        t.id = next_id++;
        t.hits = frame == 1 ? std::max(1, min_hits) : 1;  // what the first frame shows is there (as SORT and ByteTrack)
        t.last = z;
        t.last_frame = frame;
        tracks.push_back(t);
        numbering.Emit(rows[d], t.id);
      }
    }
  }
  return numbering.Finish(stats);
}

// ---- SORT ----------------------------------------------------------------------------

struct SortTrack {
  int id;
  SortFilter filter;
  int since_update = 0, hits = 0, streak = 0;
  int row = -1;  // this frame's detection
};

TrackSequence TrackSort(const TrackSequence& detections, const TrackerOptions& o, TrackStats& stats) {
  Numbering numbering(detections);
  std::vector<SortTrack> tracks;
  int next_id = 1;
  const int max_age = o.MaxAge();
  std::vector<double> iou;
  for (int frame = 1; frame <= detections.frames; ++frame) {
    std::vector<Box> predicted;
    for (SortTrack& t : tracks) {
      t.filter.Predict();
      if (t.since_update > 0) t.streak = 0;
      ++t.since_update;
      t.row = -1;
    }
    std::erase_if(tracks, [](const SortTrack& t) { return std::isnan(t.filter.State().x0); });
    for (const SortTrack& t : tracks) predicted.push_back(t.filter.State());
    const std::vector<size_t> rows = FrameDetections(detections, frame, o.min_score);
    const size_t nd = rows.size(), nt = tracks.size();
    iou.assign(nd * nt, 0);
    for (size_t d = 0; d < nd; ++d)
      for (size_t t = 0; t < nt; ++t) iou[d * nt + t] = TrackEvalIou(detections.rows[rows[d]].box, predicted[t]);
    std::vector<int> track_of(nd, -1);
    if (nd > 0 && nt > 0) {
      // Pairs that do not overlap add nothing to the total IoU: each overlapping part is
      // its own assignment, with the optimum of the whole matrix.
      std::vector<char> overlap(iou.size());
      for (size_t k = 0; k < iou.size(); ++k) overlap[k] = iou[k] > 0;
      for (const AssignmentPart& part : ConnectedParts(overlap, static_cast<int>(nd), static_cast<int>(nt))) {
        const std::vector<double> sub = PartMatrix(iou, static_cast<int>(nt), part);
        const Assignment match = SolveMaxAssignment(sub, static_cast<int>(part.rows.size()), static_cast<int>(part.cols.size()));
        for (size_t k = 0; k < match.rows.size(); ++k)
          if (sub[match.rows[k] * part.cols.size() + match.cols[k]] >= o.iou)
            track_of[part.rows[match.rows[k]]] = part.cols[match.cols[k]];
      }
    }
    for (size_t d = 0; d < nd; ++d) {
      const Box& box = detections.rows[rows[d]].box;
      if (track_of[d] >= 0) {
        SortTrack& t = tracks[track_of[d]];
        t.since_update = 0;
        ++t.hits;
        ++t.streak;
        t.filter.Update(box);
        t.row = static_cast<int>(rows[d]);
      } else {
        tracks.push_back(SortTrack{next_id++, SortFilter(box), 0, 0, 0, static_cast<int>(rows[d])});
      }
    }
    for (const SortTrack& t : tracks)
      if (t.since_update < 1 && (t.streak >= o.MinHits() || frame <= o.MinHits()) && t.row >= 0)
        numbering.Emit(t.row, t.id);
    std::erase_if(tracks, [&](const SortTrack& t) { return t.since_update > max_age; });
  }
  return numbering.Finish(stats);
}

// ---- ByteTrack -----------------------------------------------------------------------

enum class ByteState { kTracked, kLost, kRemoved };

struct ByteTrack {
  int id;
  ByteFilter filter;
  ByteState state = ByteState::kTracked;
  bool activated = false;
  int frame = 0, start_frame = 0;  // last update, first frame
  int row = -1;
};

// lap.lapjv(cost, extend_cost=True, cost_limit=limit) as ByteTrack calls it: leaving a
// row or a column unmatched costs limit / 2, so no pair above the limit is taken. Solved
// per connected part of the pairs at or under the limit (the same optimum).
std::vector<std::pair<int, int>> LimitedAssignment(const std::vector<double>& cost, int rows, int cols, double limit) {
  std::vector<std::pair<int, int>> pairs;
  if (rows == 0 || cols == 0) return pairs;
  std::vector<char> allowed(cost.size());
  for (size_t k = 0; k < cost.size(); ++k) allowed[k] = cost[k] <= limit;
  for (const AssignmentPart& part : ConnectedParts(allowed, rows, cols)) {
    const int r = static_cast<int>(part.rows.size()), c = static_cast<int>(part.cols.size()), n = r + c;
    if (r == 1 && c == 1) {  // the usual part: one track, one detection under the limit
      pairs.emplace_back(part.rows[0], part.cols[0]);
      continue;
    }
    std::vector<double> extended(static_cast<size_t>(n) * n, limit / 2);
    for (int i = r; i < n; ++i)
      for (int j = c; j < n; ++j) extended[static_cast<size_t>(i) * n + j] = 0;
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) extended[static_cast<size_t>(i) * n + j] = cost[static_cast<size_t>(part.rows[i]) * cols + part.cols[j]];
    const Assignment match = SolveAssignment(extended, n, n);
    for (size_t k = 0; k < match.rows.size(); ++k)
      if (match.rows[k] < r && match.cols[k] < c) pairs.emplace_back(part.rows[match.rows[k]], part.cols[match.cols[k]]);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

TrackSequence TrackByte(const TrackSequence& detections, const TrackerOptions& o, TrackStats& stats) {
  Numbering numbering(detections);
  std::vector<ByteTrack> all;  // every track ever made; the lists below index it
  const int max_lost = o.MaxAge();
  const double new_track_score = o.high_score + 0.1;
  int next_id = 1;
  std::vector<int> tracked, lost;
  auto distances = [&](const std::vector<int>& tracks, const std::vector<size_t>& rows, bool fuse) {
    std::vector<double> cost(tracks.size() * rows.size());
    for (size_t t = 0; t < tracks.size(); ++t) {
      const Box state = all[tracks[t]].filter.State();
      for (size_t d = 0; d < rows.size(); ++d) {
        const TrackBox& det = detections.rows[rows[d]];
        const double similarity = TrackEvalIou(state, det.box);
        cost[t * rows.size() + d] = 1 - (fuse ? similarity * det.score : similarity);
      }
    }
    return cost;
  };
  auto take = [&](int index, size_t row, int frame) {
    ByteTrack& t = all[index];
    t.filter.Update(detections.rows[row].box);
    t.state = ByteState::kTracked;
    t.activated = true;
    t.frame = frame;
    t.row = static_cast<int>(row);
  };
  for (int frame = 1; frame <= detections.frames; ++frame) {
    std::vector<size_t> high, low;
    const auto [first, last] = detections.FrameRows(frame);
    for (size_t r = first; r < last; ++r) {
      const double s = detections.rows[r].score;
      if (s > o.high_score) high.push_back(r);
      else if (s > o.low_score) low.push_back(r);
    }
    std::vector<int> unconfirmed, pool;
    for (int t : tracked) (all[t].activated ? pool : unconfirmed).push_back(t);
    for (int t : lost) pool.push_back(t);
    for (int t : pool) {
      all[t].filter.Predict(all[t].state != ByteState::kTracked);
      all[t].row = -1;
    }
    for (int t : unconfirmed) all[t].row = -1;
    std::vector<int> now_tracked;  // activated or re-found this frame
    // Stage 1: high-score detections against every track, IoU fused with the score.
    std::vector<char> pool_used(pool.size(), 0), high_used(high.size(), 0);
    for (auto [t, d] : LimitedAssignment(distances(pool, high, true), pool.size(), high.size(), o.match_cost)) {
      take(pool[t], high[d], frame);
      pool_used[t] = high_used[d] = 1;
      now_tracked.push_back(pool[t]);
    }
    // Stage 2: tracks still tracked against low-score detections, plain IoU, 0.5.
    std::vector<int> remaining;
    for (size_t t = 0; t < pool.size(); ++t)
      if (!pool_used[t] && all[pool[t]].state == ByteState::kTracked) remaining.push_back(pool[t]);
    std::vector<char> remaining_used(remaining.size(), 0);
    for (auto [t, d] : LimitedAssignment(distances(remaining, low, false), remaining.size(), low.size(), 0.5)) {
      take(remaining[t], low[d], frame);
      remaining_used[t] = 1;
      now_tracked.push_back(remaining[t]);
    }
    std::vector<int> newly_lost;
    for (size_t t = 0; t < remaining.size(); ++t)
      if (!remaining_used[t]) {
        all[remaining[t]].state = ByteState::kLost;
        newly_lost.push_back(remaining[t]);
      }
    // Stage 3: tracks begun last frame against the high-score detections left, 0.7.
    std::vector<size_t> high_left;
    for (size_t d = 0; d < high.size(); ++d)
      if (!high_used[d]) high_left.push_back(high[d]);
    std::vector<char> unconfirmed_used(unconfirmed.size(), 0), left_used(high_left.size(), 0);
    for (auto [t, d] : LimitedAssignment(distances(unconfirmed, high_left, true), unconfirmed.size(), high_left.size(), 0.7)) {
      take(unconfirmed[t], high_left[d], frame);
      unconfirmed_used[t] = left_used[d] = 1;
      now_tracked.push_back(unconfirmed[t]);
    }
    for (size_t t = 0; t < unconfirmed.size(); ++t)
      if (!unconfirmed_used[t]) all[unconfirmed[t]].state = ByteState::kRemoved;
    // Stage 4: new tracks from confident detections nobody took.
    for (size_t d = 0; d < high_left.size(); ++d) {
      if (left_used[d] || detections.rows[high_left[d]].score < new_track_score) continue;
      ByteTrack t{next_id++, ByteFilter(detections.rows[high_left[d]].box)};
      t.activated = frame == 1;
      t.frame = t.start_frame = frame;
      t.row = static_cast<int>(high_left[d]);
      all.push_back(t);
      now_tracked.push_back(static_cast<int>(all.size()) - 1);
    }
    // Stage 5: lists for the next frame.
    for (int t : lost)
      if (all[t].state == ByteState::kLost && frame - all[t].frame > max_lost) all[t].state = ByteState::kRemoved;
    std::vector<int> next_tracked;
    auto add_unique = [](std::vector<int>& list, int t) {
      if (std::find(list.begin(), list.end(), t) == list.end()) list.push_back(t);
    };
    for (int t : tracked)
      if (all[t].state == ByteState::kTracked) add_unique(next_tracked, t);
    for (int t : now_tracked) add_unique(next_tracked, t);
    std::vector<int> next_lost;
    for (int t : lost)
      if (all[t].state == ByteState::kLost) add_unique(next_lost, t);
    for (int t : newly_lost) add_unique(next_lost, t);
    // Duplicates: a tracked and a lost track on the same object (IoU > 0.85): the younger goes.
    std::vector<char> drop_tracked(next_tracked.size(), 0), drop_lost(next_lost.size(), 0);
    for (size_t p = 0; p < next_tracked.size(); ++p)
      for (size_t q = 0; q < next_lost.size(); ++q) {
        const ByteTrack &a = all[next_tracked[p]], &b = all[next_lost[q]];
        if (1 - TrackEvalIou(a.filter.State(), b.filter.State()) >= 0.15) continue;
        if (a.frame - a.start_frame > b.frame - b.start_frame) drop_lost[q] = 1;
        else drop_tracked[p] = 1;
      }
    tracked.clear();
    lost.clear();
    for (size_t p = 0; p < next_tracked.size(); ++p)
      if (!drop_tracked[p]) tracked.push_back(next_tracked[p]);
    for (size_t q = 0; q < next_lost.size(); ++q)
      if (!drop_lost[q]) lost.push_back(next_lost[q]);
    std::vector<std::pair<int, int>> emitted;  // (row, id), in row order for a stable output
    for (int t : tracked)
      if (all[t].activated && all[t].row >= 0) emitted.emplace_back(all[t].row, all[t].id);
    std::sort(emitted.begin(), emitted.end());
    for (auto [row, id] : emitted) numbering.Emit(row, id);
  }
  return numbering.Finish(stats);
}

// Interpolates each track across gaps of up to `max_gap` frames.
void FillGaps(TrackSequence& tracks, int max_gap, TrackStats& stats) {
  std::map<int, std::vector<size_t>> rows_of;
  for (size_t r = 0; r < tracks.rows.size(); ++r) rows_of[tracks.rows[r].id].push_back(r);
  std::vector<TrackBox> added;
  for (const auto& [id, rows] : rows_of)
    for (size_t k = 1; k < rows.size(); ++k) {
      const TrackBox &a = tracks.rows[rows[k - 1]], &b = tracks.rows[rows[k]];
      const int gap = b.frame - a.frame - 1;
      if (gap < 1 || gap > max_gap) continue;
      for (int f = a.frame + 1; f < b.frame; ++f) {
        const double t = static_cast<double>(f - a.frame) / (b.frame - a.frame);
        TrackBox row = a;
        row.frame = f;
        row.box = {a.box.x0 + t * (b.box.x0 - a.box.x0), a.box.y0 + t * (b.box.y0 - a.box.y0),
                   a.box.x1 + t * (b.box.x1 - a.box.x1), a.box.y1 + t * (b.box.y1 - a.box.y1)};
        row.centroid = {NAN, NAN};
        row.score = std::min(a.score, b.score);
        row.source = -1;
        added.push_back(row);
      }
    }
  stats.filled = static_cast<int64_t>(added.size());
  tracks.rows.insert(tracks.rows.end(), added.begin(), added.end());
  tracks.Index();
}

}  // namespace

int TrackerOptions::MinHits() const {
  if (min_hits >= 1) return min_hits;
  return method == TrackMethod::kSort ? 3 : 1;
}

int TrackerOptions::MaxAge() const {
  if (max_age >= 0) return max_age;
  switch (method) {
    case TrackMethod::kSort: return 1;
    case TrackMethod::kByteTrack: return 30;
    default: return 0;
  }
}

Status TrackerOptions::Validate() const {
  if (!(gate_px > 0)) return Fail(fmt::format("gate_px: value must be > 0, got {}", gate_px));
  if (max_age < -1 || max_age > 100000) return Fail(fmt::format("max_age: value must be within [0, 100000], got {}", max_age));
  if ((min_hits < 1 && min_hits != -1) || min_hits > 1000)
    return Fail(fmt::format("min_hits: value must be within [1, 1000], got {}", min_hits));
  if (!(iou > 0 && iou <= 1)) return Fail(fmt::format("iou: value must be within (0, 1], got {}", iou));
  if (!(min_score >= 0 && min_score <= 1)) return Fail(fmt::format("min_score: value must be within [0, 1], got {}", min_score));
  if (!(high_score > 0 && high_score < 1))
    return Fail(fmt::format("high_score: value must be within (0, 1), got {}", high_score));
  if (!(low_score >= 0 && low_score < high_score))
    return Fail(fmt::format("low_score: value must be within [0, high_score = {}), got {}", high_score, low_score));
  if (!(match_cost > 0 && match_cost <= 1))
    return Fail(fmt::format("match_cost: value must be within (0, 1], got {}", match_cost));
  if (fill_gaps < 0 || fill_gaps > 10000)
    return Fail(fmt::format("fill_gaps: value must be within [0, 10000], got {}", fill_gaps));
  if (motion == MotionPrior::kRotation && !turntable_centre)
    return Fail("motion: rotation needs the turntable's centre (turntable_centre)");
  if (motion != MotionPrior::kNone && (method == TrackMethod::kSort || method == TrackMethod::kByteTrack))
    return Fail("motion: sort and bytetrack predict with their own Kalman filter; a motion prior is for greedy and hungarian");
  return {};
}

TrackSequence TrackDetections(const TrackSequence& detections, const TrackerOptions& options, TrackStats& stats) {
  TrackSequence tracks;
  switch (options.method) {
    case TrackMethod::kSort: tracks = TrackSort(detections, options, stats); break;
    case TrackMethod::kByteTrack: tracks = TrackByte(detections, options, stats); break;
    default: tracks = TrackByCentre(detections, options, stats);
  }
  stats.filled = 0;
  if (options.fill_gaps > 0) FillGaps(tracks, options.fill_gaps, stats);
  return tracks;
}

const char* TrackMethodName(TrackMethod method) {
  switch (method) {
    case TrackMethod::kGreedy: return "greedy";
    case TrackMethod::kHungarian: return "hungarian";
    case TrackMethod::kSort: return "sort";
    case TrackMethod::kByteTrack: return "bytetrack";
  }
  return "?";
}

Result<TrackMethod> ParseTrackMethod(const std::string& name) {
  for (TrackMethod m : {TrackMethod::kGreedy, TrackMethod::kHungarian, TrackMethod::kSort, TrackMethod::kByteTrack})
    if (name == TrackMethodName(m)) return m;
  return Fail("unknown tracking method '" + name + "' (known: greedy, hungarian, sort, bytetrack)");
}

Result<MotionPrior> ParseMotionPrior(const std::string& name) {
  if (name == "none") return MotionPrior::kNone;
  if (name == "cv") return MotionPrior::kConstantVelocity;
  if (name == "rotation") return MotionPrior::kRotation;
  return Fail("unknown motion prior '" + name + "' (known: none, cv, rotation)");
}

}  // namespace graspkit::motion
