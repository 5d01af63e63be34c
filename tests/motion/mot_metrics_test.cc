// SPDX-License-Identifier: MIT
#include "motion/mot_metrics.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/kit/test_kit.h"

namespace graspkit::motion {
namespace {

// Boxes of two objects 100 px apart, 10 frames, each as given by `id_of(object, frame)`.
TrackSequence TwoObjects(int (*id_of)(int object, int frame), int skip_object = -1, int skip_from = 99) {
  TrackSequence s;
  for (int f = 1; f <= 10; ++f)
    for (int o = 0; o < 2; ++o) {
      if (o == skip_object && f >= skip_from) continue;
      TrackBox row;
      row.frame = f;
      row.id = id_of(o, f);
      row.box = {100.0 * o + f, 10, 100.0 * o + f + 40, 50};
      s.rows.push_back(row);
    }
  s.Index();
  return s;
}

TEST(MotMetrics, PerfectTracksScoreOne) {
  const TrackSequence truth = TwoObjects([](int o, int) { return o + 1; });
  const TrackSequence tracks = TwoObjects([](int o, int) { return o + 7; });
  const MotFigures m = EvaluateTracking(truth, tracks, {});
  EXPECT_EQ(m.clear.tp, 20);
  EXPECT_DOUBLE_EQ(m.clear.mota, 1);
  EXPECT_DOUBLE_EQ(m.clear.motp, 1);
  EXPECT_EQ(m.clear.mt, 2);
  EXPECT_DOUBLE_EQ(m.identity.idf1, 1);
  EXPECT_DOUBLE_EQ(m.hota.mean_hota, 1);
  EXPECT_DOUBLE_EQ(m.hota.mean_loca, 1);
}

TEST(MotMetrics, OneIdSwitchWorkedOutByHand) {
  // Object 1 is track 1 for frames 1-5 and track 3 for 6-10; object 2 is track 2 throughout.
  const TrackSequence truth = TwoObjects([](int o, int) { return o + 1; });
  const TrackSequence tracks = TwoObjects([](int o, int f) { return o == 0 ? (f <= 5 ? 1 : 3) : 2; });
  const MotFigures m = EvaluateTracking(truth, tracks, {});
  // CLEAR: 20 matches, one switch: MOTA = (20 - 0 - 1) / 20.
  EXPECT_EQ(m.clear.idsw, 1);
  EXPECT_DOUBLE_EQ(m.clear.mota, 0.95);
  EXPECT_EQ(m.clear.frag, 0);
  // Identity: object 1 keeps the better of its two tracks (5 frames): IDTP = 10 + 5,
  // IDFN = IDFP = 5, IDF1 = 15 / 20.
  EXPECT_EQ(m.identity.idtp, 15);
  EXPECT_DOUBLE_EQ(m.identity.idf1, 0.75);
  // HOTA: detection perfect (DetA 1); association: object 2's pair has A = 1 over 10
  // matches, object 1's two pairs A = 5 / (10 + 5 - 5) = 0.5 over 5 each: AssA = 15 / 20.
  EXPECT_DOUBLE_EQ(m.hota.mean_deta, 1);
  EXPECT_NEAR(m.hota.mean_assa, 0.75, 1e-15);
  EXPECT_NEAR(m.hota.mean_hota, std::sqrt(0.75), 1e-15);
}

TEST(MotMetrics, MissesFragmentsAndMostlyTracked) {
  // Object 1 is missed in frames 4-5 and found again under the same track: one fragment,
  // tracked 80 % of its life (not more than 80 %: partly tracked); object 2 always tracked.
  const TrackSequence truth = TwoObjects([](int o, int) { return o + 1; });
  TrackSequence tracks = TwoObjects([](int o, int) { return o + 1; });
  std::erase_if(tracks.rows, [](const TrackBox& r) { return r.id == 1 && (r.frame == 4 || r.frame == 5); });
  tracks.Index();
  const MotFigures m = EvaluateTracking(truth, tracks, {});
  EXPECT_EQ(m.clear.tp, 18);
  EXPECT_EQ(m.clear.fn, 2);
  EXPECT_EQ(m.clear.idsw, 0);
  EXPECT_EQ(m.clear.frag, 1);
  EXPECT_EQ(m.clear.mt, 1);
  EXPECT_EQ(m.clear.pt, 1);
  EXPECT_EQ(m.clear.ml, 0);
}

TEST(MotMetrics, EmptyTrackerFrameKeepsTheMatchAsTrackEvalDoes) {
  // Frames 4-5 hold no track at all: TrackEval's CLEAR skips such a frame without
  // forgetting the previous frame's matches, so the gap is not a fragment.
  const TrackSequence truth = TwoObjects([](int o, int) { return o + 1; });
  TrackSequence tracks = TwoObjects([](int o, int) { return o + 1; });
  std::erase_if(tracks.rows, [](const TrackBox& r) { return r.frame == 4 || r.frame == 5; });
  tracks.Index();
  const MotFigures m = EvaluateTracking(truth, tracks, {});
  EXPECT_EQ(m.clear.fn, 4);
  EXPECT_EQ(m.clear.frag, 0);
}

TEST(MotMetrics, ZeroMarkedTruthIsIgnored) {
  TrackSequence truth = TwoObjects([](int o, int) { return o + 1; });
  for (TrackBox& row : truth.rows)
    if (row.id == 2) row.score = 0;  // consider flag 0
  const TrackSequence tracks = TwoObjects([](int o, int) { return o + 1; }, 1, 1);
  const MotFigures m = EvaluateTracking(truth, tracks, {});
  EXPECT_EQ(m.gt_dets, 10);
  EXPECT_DOUBLE_EQ(m.clear.mota, 1);
  MotOptions keep;
  keep.keep_zero_marked = true;
  EXPECT_EQ(EvaluateTracking(truth, tracks, keep).clear.fn, 10);
}

TEST(MotMetrics, EmptySides) {
  const TrackSequence truth = TwoObjects([](int o, int) { return o + 1; });
  TrackSequence none;
  none.Index();
  const MotFigures missed = EvaluateTracking(truth, none, {});
  EXPECT_EQ(missed.clear.fn, 20);
  EXPECT_EQ(missed.clear.ml, 2);
  EXPECT_EQ(missed.identity.idfn, 20);
  EXPECT_DOUBLE_EQ(missed.hota.mean_hota, 0);
  const MotFigures ghosts = EvaluateTracking(none, truth, {});
  EXPECT_EQ(ghosts.clear.fp, 20);
  EXPECT_DOUBLE_EQ(ghosts.clear.mota, 0);  // as TrackEval: a sequence without truth keeps MOTA 0
}

TEST(MotMetrics, IouAsTrackEval) {
  EXPECT_DOUBLE_EQ(TrackEvalIou({0, 0, 10, 10}, {5, 0, 15, 10}), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(TrackEvalIou({0, 0, 0, 10}, {0, 0, 0, 10}), 0);  // empty boxes never overlap
}

// Three sequences with misses, false positives, switches and a crossing, scored by
// tools/mot_reference.py (TrackEval's code paths in numpy and scipy).
TEST(MotMetrics, EqualsTheReferenceOnFixtures) {
  const auto dir = testing::SourceDir() / "tests/motion/data";
  const nlohmann::json expected = nlohmann::json::parse(testing::ReadText(dir / "expected.json"));
  std::vector<MotFigures> all;
  for (const auto& [name, want] : expected.items()) {
    SCOPED_TRACE(name);
    auto truth = ReadMot(dir / (name + "_gt.txt"), MotRole::kTruth);
    auto tracks = ReadMot(dir / (name + "_tracks.txt"), MotRole::kResults);
    ASSERT_TRUE(truth && tracks);
    const MotFigures m = EvaluateTracking(*truth, *tracks, {});
    all.push_back(m);
    const double tol = 1e-9;
    EXPECT_EQ(m.clear.tp, want["TP"].get<double>());
    EXPECT_EQ(m.clear.fn, want["FN"].get<double>());
    EXPECT_EQ(m.clear.fp, want["FP"].get<double>());
    EXPECT_EQ(m.clear.idsw, want["IDSW"].get<double>());
    EXPECT_EQ(m.clear.mt, want["MT"].get<double>());
    EXPECT_EQ(m.clear.pt, want["PT"].get<double>());
    EXPECT_EQ(m.clear.ml, want["ML"].get<double>());
    EXPECT_EQ(m.clear.frag, want["Frag"].get<double>());
    EXPECT_NEAR(m.clear.mota, want["MOTA"], tol);
    EXPECT_NEAR(m.clear.motp, want["MOTP"], tol);
    EXPECT_NEAR(m.clear.motal, want["MOTAL"], tol);
    EXPECT_NEAR(m.clear.smota, want["sMOTA"], tol);
    EXPECT_EQ(m.identity.idtp, want["IDTP"].get<double>());
    EXPECT_NEAR(m.identity.idf1, want["IDF1"], tol);
    EXPECT_NEAR(m.identity.idp, want["IDP"], tol);
    EXPECT_NEAR(m.identity.idr, want["IDR"], tol);
    EXPECT_NEAR(m.hota.mean_hota, want["HOTA"], tol);
    EXPECT_NEAR(m.hota.mean_deta, want["DetA"], tol);
    EXPECT_NEAR(m.hota.mean_assa, want["AssA"], tol);
    EXPECT_NEAR(m.hota.mean_loca, want["LocA"], tol);
    EXPECT_NEAR(m.hota.mean_detre, want["DetRe"], tol);
    EXPECT_NEAR(m.hota.mean_detpr, want["DetPr"], tol);
    EXPECT_NEAR(m.hota.mean_assre, want["AssRe"], tol);
    EXPECT_NEAR(m.hota.mean_asspr, want["AssPr"], tol);
    EXPECT_NEAR(m.hota.mean_owta, want["OWTA"], tol);
    EXPECT_NEAR(m.hota.hota0, want["HOTA(0)"], tol);
    EXPECT_NEAR(m.hota.loca0, want["LocA(0)"], tol);
  }
  // Combining one sequence changes nothing.
  const MotFigures one = CombineTracking({all[0]});
  EXPECT_NEAR(one.hota.mean_hota, all[0].hota.mean_hota, 1e-12);
  EXPECT_NEAR(one.clear.mota, all[0].clear.mota, 1e-12);
}

}  // namespace
}  // namespace graspkit::motion
