// SPDX-License-Identifier: MIT
// Hand-eye accuracy benchmark: graspkit against OpenCV's calibrateHandEye (TSAI, PARK,
// HORAUD, ANDREFF, DANIILIDIS) and calibrateRobotWorldHandEye (SHAH, LI) on the same
// simulated data (calib/simulate.h), over a grid of pose counts, robot/camera pose noise
// and outlier fractions. OpenCV gets the PnP poses of the same noisy corners graspkit
// refines. For the outlier-free cells it also draws the errors of an efficient estimator
// from the Cramer-Rao bound (hand_eye_bound.h), the floor no method can beat on average.
// Prints a Markdown report.
//
// usage: bench_calib_hand_eye [--trials N] [--setup eye-in-hand|eye-to-hand] [--threads N]
//                             [--closed-forms-only 1]   (skips graspkit's solves: a quick look at the bound)
//                             [--only-poses 5|10|20]    (only the cells with that many poses)
//                             [--known-outliers 1]      (graspkit solves without the bad poses: an oracle)
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "bench/calib/hand_eye_bound.h"
#include "calib/hand_eye_closed_form.h"
#include "calib/pnp.h"
#include "calib/simulate.h"
#include "core/random.h"

namespace {

using namespace graspkit::calib;

// graspkit --robot-noise none, auto, the default (held-out: the model chosen by the
// leave-one-out error), 7 OpenCV. One default solve gives all three graspkit figures: it
// solves both models (the same solves as alone) and keeps one.
constexpr int kMethods = 10;
constexpr int kNone = 0, kAuto = 1, kDefault = 2, kFirstOpenCv = 3;
const char* kNames[kMethods] = {"graspkit none", "graspkit auto", "graspkit default", "TSAI", "PARK",
                                "HORAUD",        "ANDREFF",       "DANIILIDIS",       "SHAH", "LI"};

struct Cell {
  int poses;
  double rot_deg, trans_mm, outliers;
  int index;  // in the full grid: the seed, so that a subset sees the same data
};

struct Trial {
  std::array<double, kMethods> rot_deg, trans_mm;  // NaN when the method failed
  double solve_ms = 0;                             // graspkit default (both models, held-out figures)
  double held_out_ms = 0;                          // of which the two models' leave-one-out re-solves (wall)
  bool picked_auto = false;
  std::vector<double> bound_rot_deg, bound_trans_mm;  // draws at the bound; outlier-free cells only
};

constexpr int kBoundDraws = 25;  // per trial, so that the bound's median rests on 5,000 draws

double Quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::floor(q * (v.size() - 1) + 0.5)));
  return v[k];
}

double Ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// CPU time of the calling thread, so that a loaded machine does not inflate solve times.
double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

Trial RunTrial(Setup setup, const Cell& cell, uint64_t seed, bool closed_forms_only, bool known_outliers) {
  SimulationOptions o;
  o.setup = setup;
  o.poses = cell.poses;
  o.rot_noise_deg = cell.rot_deg;
  o.trans_noise_mm = cell.trans_mm;
  o.pixel_noise_px = 0.3;
  o.outliers = cell.outliers;
  o.seed = seed;
  const Simulation sim = *Simulate(o);
  Trial t;
  t.rot_deg.fill(NAN);
  t.trans_mm.fill(NAN);
  {
    // The bound; with outlier poses, that of the same data without them (what a method
    // that knew the bad poses could reach).
    Simulation clean = sim;
    clean.problem.views.clear();
    clean.true_base_from_gripper.clear();
    clean.true_camera_from_target.clear();
    for (size_t i = 0; i < sim.outlier.size(); ++i) {
      if (sim.outlier[i]) continue;
      clean.problem.views.push_back(sim.problem.views[i]);
      clean.true_base_from_gripper.push_back(sim.true_base_from_gripper[i]);
      clean.true_camera_from_target.push_back(sim.true_camera_from_target[i]);
    }
    const auto covariance = graspkit::bench::HandEyeBound(clean, cell.rot_deg, cell.trans_mm, o.pixel_noise_px);
    graspkit::RandomStream random(seed, "bound");
    for (int k = 0; k < kBoundDraws; ++k) {
      const auto e = graspkit::bench::DrawBoundError(covariance, random);
      t.bound_rot_deg.push_back(e.rot_deg);
      t.bound_trans_mm.push_back(e.trans_mm);
    }
  }
  if (!closed_forms_only) {
    HandEyeSolveOptions options;  // the default: --robot-noise held-out
    options.bootstrap = 0;        // the spread does not change X; off to keep the grid's run time down
    const double start = ThreadCpuMs();
    // --known-outliers: graspkit is given the data without the bad poses (an oracle): how
    // close the method itself comes to the bound, outlier detection aside.
    HandEyeProblem problem = sim.problem;
    if (known_outliers) {
      problem.views.clear();
      for (size_t i = 0; i < sim.outlier.size(); ++i)
        if (!sim.outlier[i]) problem.views.push_back(sim.problem.views[i]);
    }
    const auto s = SolveHandEye(problem, options);
    t.solve_ms = ThreadCpuMs() - start;
    if (!s) {
      static std::atomic<int> shown{0};
      if (shown++ < 3) fmt::print(stderr, "default: {}\n", s.error().ToString());
    } else {
      t.rot_deg[kDefault] = RotationErrorDeg(s->x, sim.true_x);
      t.trans_mm[kDefault] = TranslationErrorMm(s->x, sim.true_x);
      t.picked_auto = s->noise_model == "auto";
      for (const NoiseCandidate& c : s->noise_candidates) {
        const int m = c.model == "none" ? kNone : kAuto;
        t.rot_deg[m] = RotationErrorDeg(c.x, sim.true_x);
        t.trans_mm[m] = TranslationErrorMm(c.x, sim.true_x);
        t.held_out_ms += c.held_out.seconds * 1000;
      }
    }
  }
  std::vector<Rigid> p, c;
  for (const HandEyeView& v : sim.problem.views) {
    const auto pose = EstimateBoardPose(sim.problem.camera, sim.problem.board, v.corners);
    if (!pose) continue;
    p.push_back(ChainRobot(setup, v.base_from_gripper));
    c.push_back(*pose);
  }
  int m = kFirstOpenCv;
  for (ClosedForm method : kAllClosedForms) {
    const ClosedFormResult r = SolveClosedForm(method, p, c);
    if (r.valid) {
      t.rot_deg[m] = RotationErrorDeg(r.x, sim.true_x);
      t.trans_mm[m] = TranslationErrorMm(r.x, sim.true_x);
    }
    ++m;
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int trials = 200, threads = 2, only_poses = 0;
  bool closed_forms_only = false, known_outliers = false;
  Setup setup = Setup::kEyeInHand;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--trials")) trials = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--closed-forms-only")) closed_forms_only = std::atoi(argv[i + 1]) != 0;
    if (!std::strcmp(argv[i], "--only-poses")) only_poses = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--known-outliers")) known_outliers = std::atoi(argv[i + 1]) != 0;
    if (!std::strcmp(argv[i], "--setup")) setup = std::strcmp(argv[i + 1], "eye-to-hand") ? Setup::kEyeInHand : Setup::kEyeToHand;
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::vector<Cell> cells;
  int full_grid = 0;
  for (double outliers : {0.0, 0.1})
    for (int poses : {5, 10, 20})
      for (double rot : {0.05, 0.1, 0.5})
        for (double trans : {0.5, 1.0, 5.0}) {
          const int index = full_grid++;
          if (only_poses == 0 || poses == only_poses) cells.push_back({poses, rot, trans, outliers, index});
        }

  const auto begin = std::chrono::steady_clock::now();
  std::vector<std::vector<Trial>> results(cells.size(), std::vector<Trial>(trials));
  tbb::parallel_for(size_t{0}, cells.size() * trials, [&](size_t k) {
    const size_t c = k / trials, t = k % trials;
    results[c][t] = RunTrial(setup, cells[c], graspkit::StreamSeed(7, fmt::format("cell{}", cells[c].index), t),
                             closed_forms_only, known_outliers);
  });
  const double total_s = Ms(begin, std::chrono::steady_clock::now()) / 1000;

  fmt::print("Setup {}, {} trials per cell, pixel noise 0.3 px, outlier poses 5 deg / 50 mm; {} threads, {:.0f} s.\n\n",
             SetupName(setup), trials, threads, total_s);
  struct Summary {
    double rot[kMethods], mm[kMethods], bound_rot, bound_mm, picked_auto;
  };
  std::vector<Summary> medians(cells.size());
  int failures[kMethods] = {};
  std::vector<double> times20, held_out20;
  for (size_t c = 0; c < cells.size(); ++c) {
    for (int m = 0; m < kMethods; ++m) {
      std::vector<double> rot, mm;
      for (const Trial& t : results[c]) {
        rot.push_back(t.rot_deg[m]);
        mm.push_back(t.trans_mm[m]);
        if (!std::isfinite(t.rot_deg[m])) ++failures[m];
      }
      medians[c].rot[m] = Quantile(rot, 0.5);
      medians[c].mm[m] = Quantile(mm, 0.5);
    }
    std::vector<double> rot, mm;
    int picked = 0;
    for (const Trial& t : results[c]) {
      rot.insert(rot.end(), t.bound_rot_deg.begin(), t.bound_rot_deg.end());
      mm.insert(mm.end(), t.bound_trans_mm.begin(), t.bound_trans_mm.end());
      picked += t.picked_auto;
      if (cells[c].poses == 20) times20.push_back(t.solve_ms), held_out20.push_back(t.held_out_ms);
    }
    medians[c].bound_rot = Quantile(rot, 0.5);
    medians[c].bound_mm = Quantile(mm, 0.5);
    medians[c].picked_auto = 100.0 * picked / results[c].size();
  }

  // Issue 18's targets: the default against the better of the two models, and the bound.
  fmt::print("The default (`--robot-noise held-out`) against the better of `none` and `auto` per cell (their medians, "
             "the better picked after the fact, rotation and translation separately) and against the Cramer-Rao "
             "bound (with outlier poses: the bound of the same data without them). Medians; ratios below 1.2 meet "
             "the targets.\n\n");
  fmt::print("| poses | rot noise deg | trans noise mm | outliers | none rot / mm | auto rot / mm | default rot / mm | "
             "auto chosen | default / better (rot, mm) | bound rot / mm | default / bound (rot, mm) |\n"
             "|---|---|---|---|---|---|---|---|---|---|---|\n");
  int met_better = 0, met_bound = 0, met_bound_auto = 0;
  double worst_better = 0, worst_bound = 0;
  for (size_t c = 0; c < cells.size(); ++c) {
    const Cell& cell = cells[c];
    const Summary& m = medians[c];
    const double better_rot = std::min(m.rot[kNone], m.rot[kAuto]), better_mm = std::min(m.mm[kNone], m.mm[kAuto]);
    const double rb = m.rot[kDefault] / better_rot, mb = m.mm[kDefault] / better_mm;
    const double rc = m.rot[kDefault] / m.bound_rot, mc = m.mm[kDefault] / m.bound_mm;
    met_better += rb <= 1.2 && mb <= 1.2;
    met_bound += rc <= 1.2 && mc <= 1.2;
    met_bound_auto += m.rot[kAuto] / m.bound_rot <= 1.2 && m.mm[kAuto] / m.bound_mm <= 1.2;
    worst_better = std::max({worst_better, rb, mb});
    worst_bound = std::max({worst_bound, rc, mc});
    fmt::print("| {} | {} | {} | {:.0f} % | {:.3f} / {:.2f} | {:.3f} / {:.2f} | {:.3f} / {:.2f} | {:.0f} % | {:.2f}, {:.2f} "
               "| {:.3f} / {:.2f} | {:.2f}, {:.2f} |\n",
               cell.poses, cell.rot_deg, cell.trans_mm, cell.outliers * 100, m.rot[kNone], m.mm[kNone], m.rot[kAuto],
               m.mm[kAuto], m.rot[kDefault], m.mm[kDefault], m.picked_auto, rb, mb, m.bound_rot, m.bound_mm, rc, mc);
  }
  fmt::print("\nCells where the default is within 1.2 x the better model (rotation and translation): {} of {} (worst "
             "ratio {:.2f}). Within 1.2 x the bound: {} of {} (worst ratio {:.2f}); `auto` alone: {} of {}.\n",
             met_better, cells.size(), worst_better, met_bound, cells.size(), worst_bound, met_bound_auto, cells.size());
  fmt::print("\nDefault solve, 20 poses x 54 corners (both models, each with its leave-one-out re-solves; no "
             "bootstrap), thread CPU time: median {:.0f} ms (95th {:.0f} ms); of which the leave-one-out re-solves of "
             "both models, wall time: median {:.0f} ms (95th {:.0f} ms).\n",
             Quantile(times20, 0.5), Quantile(times20, 0.95), Quantile(held_out20, 0.5), Quantile(held_out20, 0.95));

  fmt::print("\nFull table. Median (95th percentile) errors of the hand-eye transform: rotation in degrees "
             "(geodesic), translation in mm. Failures (no result, NaN) are left out of the quantiles and counted.\n\n");
  fmt::print("| poses | rot noise deg | trans noise mm | outliers |");
  for (const char* name : kNames) fmt::print(" {} rot | {} mm |", name, name);
  fmt::print(" best OpenCV (rot / mm) | default / best OpenCV (rot, mm) |\n|---|---|---|---|");
  for (int m = 0; m < kMethods; ++m) fmt::print("---|---|");
  fmt::print("---|---|\n");
  for (size_t c = 0; c < cells.size(); ++c) {
    const Cell& cell = cells[c];
    fmt::print("| {} | {} | {} | {:.0f} % |", cell.poses, cell.rot_deg, cell.trans_mm, cell.outliers * 100);
    for (int m = 0; m < kMethods; ++m) {
      std::vector<double> rot, mm;
      for (const Trial& t : results[c]) rot.push_back(t.rot_deg[m]), mm.push_back(t.trans_mm[m]);
      fmt::print(" {:.3f} ({:.3f}) | {:.2f} ({:.2f}) |", medians[c].rot[m], Quantile(rot, 0.95), medians[c].mm[m],
                 Quantile(mm, 0.95));
    }
    double best_rot = INFINITY, best_mm = INFINITY;
    int best_rot_m = kFirstOpenCv, best_mm_m = kFirstOpenCv;
    for (int m = kFirstOpenCv; m < kMethods; ++m) {
      if (medians[c].rot[m] < best_rot) best_rot = medians[c].rot[m], best_rot_m = m;
      if (medians[c].mm[m] < best_mm) best_mm = medians[c].mm[m], best_mm_m = m;
    }
    fmt::print(" {} {:.3f} / {} {:.2f} | {:.2f}, {:.2f} |\n", kNames[best_rot_m], best_rot, kNames[best_mm_m], best_mm,
               medians[c].rot[kDefault] / best_rot, medians[c].mm[kDefault] / best_mm);
  }
  fmt::print("\nFailures over all cells:");
  for (int m = 0; m < kMethods; ++m) fmt::print(" {} {},", kNames[m], failures[m]);
  fmt::print("\n");
  return 0;
}
