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

constexpr int kMethods = 9;  // graspkit, graspkit --robot-noise auto, 7 OpenCV
const char* kNames[kMethods] = {"graspkit",   "graspkit robot-noise", "TSAI", "PARK", "HORAUD",
                                "ANDREFF",    "DANIILIDIS",           "SHAH", "LI"};

struct Cell {
  int poses;
  double rot_deg, trans_mm, outliers;
};

struct Trial {
  std::array<double, kMethods> rot_deg, trans_mm;  // NaN when the method failed
  double solve_ms = 0;                             // graspkit default
  double solve_robot_ms = 0;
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

Trial RunTrial(Setup setup, const Cell& cell, uint64_t seed, bool closed_forms_only) {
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
  if (cell.outliers == 0) {
    const auto covariance = graspkit::bench::HandEyeBound(sim, cell.rot_deg, cell.trans_mm, o.pixel_noise_px);
    graspkit::RandomStream random(seed, "bound");
    for (int k = 0; k < kBoundDraws; ++k) {
      const auto e = graspkit::bench::DrawBoundError(covariance, random);
      t.bound_rot_deg.push_back(e.rot_deg);
      t.bound_trans_mm.push_back(e.trans_mm);
    }
  }
  for (int m = 0; m < (closed_forms_only ? 0 : 2); ++m) {
    HandEyeSolveOptions options;
    options.robot_noise = m == 0 ? RobotNoise::kNone : RobotNoise::kEstimate;
    const double start = ThreadCpuMs();
    const auto s = SolveHandEye(sim.problem, options);
    (m == 0 ? t.solve_ms : t.solve_robot_ms) = ThreadCpuMs() - start;
    if (!s) {
      static std::atomic<int> shown{0};
      if (shown++ < 3) fmt::print(stderr, "{}: {}\n", kNames[m], s.error().ToString());
      continue;
    }
    t.rot_deg[m] = RotationErrorDeg(s->x, sim.true_x);
    t.trans_mm[m] = TranslationErrorMm(s->x, sim.true_x);
  }
  std::vector<Rigid> p, c;
  for (const HandEyeView& v : sim.problem.views) {
    const auto pose = EstimateBoardPose(sim.problem.camera, sim.problem.board, v.corners);
    if (!pose) continue;
    p.push_back(ChainRobot(setup, v.base_from_gripper));
    c.push_back(*pose);
  }
  int m = 2;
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
  int trials = 200, threads = 2;
  bool closed_forms_only = false;
  Setup setup = Setup::kEyeInHand;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--trials")) trials = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--closed-forms-only")) closed_forms_only = std::atoi(argv[i + 1]) != 0;
    if (!std::strcmp(argv[i], "--setup")) setup = std::strcmp(argv[i + 1], "eye-to-hand") ? Setup::kEyeInHand : Setup::kEyeToHand;
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::vector<Cell> cells;
  for (double outliers : {0.0, 0.1})
    for (int poses : {5, 10, 20})
      for (double rot : {0.05, 0.1, 0.5})
        for (double trans : {0.5, 1.0, 5.0}) cells.push_back({poses, rot, trans, outliers});

  const auto begin = std::chrono::steady_clock::now();
  std::vector<std::vector<Trial>> results(cells.size(), std::vector<Trial>(trials));
  tbb::parallel_for(size_t{0}, cells.size() * trials, [&](size_t k) {
    const size_t c = k / trials, t = k % trials;
    results[c][t] = RunTrial(setup, cells[c], graspkit::StreamSeed(7, fmt::format("cell{}", c), t),
                             closed_forms_only);
  });
  const double total_s = Ms(begin, std::chrono::steady_clock::now()) / 1000;

  fmt::print("Setup {}, {} trials per cell, pixel noise 0.3 px, outlier poses 5 deg / 50 mm; {} threads, {:.0f} s.\n\n",
             SetupName(setup), trials, threads, total_s);
  fmt::print("Median (95th percentile) errors of the hand-eye transform: rotation in degrees (geodesic), translation "
             "in mm. Failures (no result, NaN) are left out of the quantiles and counted.\n\n");
  fmt::print("| poses | rot noise deg | trans noise mm | outliers |");
  for (const char* name : kNames) fmt::print(" {} rot | {} mm |", name, name);
  fmt::print(" best OpenCV (rot / mm) | graspkit / best OpenCV (rot, mm) | robot-noise / best OpenCV (rot, mm) |\n");
  fmt::print("|---|---|---|---|");
  for (int m = 0; m < kMethods; ++m) fmt::print("---|---|");
  fmt::print("---|---|---|\n");
  struct Summary {
    double rot[kMethods], mm[kMethods];
  };
  std::vector<Summary> medians(cells.size());
  std::vector<double> times20, times20_robot;
  int failures[kMethods] = {};
  for (size_t c = 0; c < cells.size(); ++c) {
    const Cell& cell = cells[c];
    fmt::print("| {} | {} | {} | {:.0f} % |", cell.poses, cell.rot_deg, cell.trans_mm, cell.outliers * 100);
    int best = -1;
    for (int m = 0; m < kMethods; ++m) {
      std::vector<double> rot, mm;
      for (const Trial& t : results[c]) {
        rot.push_back(t.rot_deg[m]);
        mm.push_back(t.trans_mm[m]);
        if (!std::isfinite(t.rot_deg[m])) ++failures[m];
      }
      medians[c].rot[m] = Quantile(rot, 0.5);
      medians[c].mm[m] = Quantile(mm, 0.5);
      fmt::print(" {:.3f} ({:.3f}) | {:.2f} ({:.2f}) |", medians[c].rot[m], Quantile(rot, 0.95), medians[c].mm[m],
                 Quantile(mm, 0.95));
    }
    // The best OpenCV method by median rotation and, separately, by median translation.
    double best_rot = INFINITY, best_mm = INFINITY;
    int best_rot_m = 2, best_mm_m = 2;
    for (int m = 2; m < kMethods; ++m) {
      if (medians[c].rot[m] < best_rot) best_rot = medians[c].rot[m], best_rot_m = m;
      if (medians[c].mm[m] < best_mm) best_mm = medians[c].mm[m], best_mm_m = m;
    }
    (void)best;
    fmt::print(" {} {:.3f} / {} {:.2f} | {:.2f}, {:.2f} | {:.2f}, {:.2f} |\n", kNames[best_rot_m], best_rot,
               kNames[best_mm_m], best_mm, medians[c].rot[0] / best_rot, medians[c].mm[0] / best_mm,
               medians[c].rot[1] / best_rot, medians[c].mm[1] / best_mm);
    if (cell.poses == 20)
      for (const Trial& t : results[c]) {
        times20.push_back(t.solve_ms);
        times20_robot.push_back(t.solve_robot_ms);
      }
  }
  fmt::print("\nFailures over all cells:");
  for (int m = 0; m < kMethods; ++m) fmt::print(" {} {},", kNames[m], failures[m]);
  fmt::print("\n\nTargets. Outlier-free cells where the median is at most 0.7 x the best OpenCV method's (rotation and "
             "translation both):");
  const size_t half = cells.size() / 2;
  for (int m = 0; m < 2; ++m) {
    int pass = 0;
    for (size_t c = 0; c < half; ++c) {
      double best_rot = INFINITY, best_mm = INFINITY;
      for (int k = 2; k < kMethods; ++k) best_rot = std::min(best_rot, medians[c].rot[k]), best_mm = std::min(best_mm, medians[c].mm[k]);
      pass += medians[c].rot[m] <= 0.7 * best_rot && medians[c].mm[m] <= 0.7 * best_mm;
    }
    fmt::print(" {} {} of {};", kNames[m], pass, half);
  }
  fmt::print("\nCells with 10 % outliers whose medians stay within 2 x the same method's outlier-free medians:");
  for (int m = 0; m < kMethods; ++m) {
    int pass = 0;
    for (size_t c = half; c < cells.size(); ++c)
      pass += medians[c].rot[m] <= 2 * medians[c - half].rot[m] && medians[c].mm[m] <= 2 * medians[c - half].mm[m];
    fmt::print(" {} {} of {};", kNames[m], pass, half);
  }
  fmt::print("\n\nSolve time, 20 poses x 54 corners (whole SolveHandEye: PnP, 7 closed forms, refinement rounds, "
             "outlier pass, covariance), thread CPU time: graspkit median {:.1f} ms (95th {:.1f} ms), robot-noise "
             "median {:.1f} ms (95th {:.1f} ms).\n",
             Quantile(times20, 0.5), Quantile(times20, 0.95), Quantile(times20_robot, 0.5), Quantile(times20_robot, 0.95));

  // The bound: an efficient estimator's median errors, and how close the methods come.
  fmt::print("\nCramer-Rao bound, outlier-free cells: median errors of an efficient estimator ({} draws per trial from "
             "its covariance at the true poses), and each median over the bound's. The 0.7x target is reachable in a "
             "cell only where 0.7 x the best OpenCV median is at least the bound's (rotation and translation both).\n\n",
             kBoundDraws);
  fmt::print("| poses | rot noise deg | trans noise mm | bound rot / mm | best OpenCV / bound (rot, mm) | graspkit "
             "robot-noise / bound (rot, mm) | 0.7 x best OpenCV / bound (rot, mm) | reachable |\n|---|---|---|---|---|---|---|---|\n");
  int reachable = 0;
  for (size_t c = 0; c < half; ++c) {
    std::vector<double> rot, mm;
    for (const Trial& t : results[c]) {
      rot.insert(rot.end(), t.bound_rot_deg.begin(), t.bound_rot_deg.end());
      mm.insert(mm.end(), t.bound_trans_mm.begin(), t.bound_trans_mm.end());
    }
    const double bound_rot = Quantile(rot, 0.5), bound_mm = Quantile(mm, 0.5);
    double best_rot = INFINITY, best_mm = INFINITY;
    for (int k = 2; k < kMethods; ++k) best_rot = std::min(best_rot, medians[c].rot[k]), best_mm = std::min(best_mm, medians[c].mm[k]);
    const bool ok = 0.7 * best_rot >= bound_rot && 0.7 * best_mm >= bound_mm;
    reachable += ok;
    fmt::print("| {} | {} | {} | {:.3f} / {:.2f} | {:.2f}, {:.2f} | {:.2f}, {:.2f} | {:.2f}, {:.2f} | {} |\n", cells[c].poses,
               cells[c].rot_deg, cells[c].trans_mm, bound_rot, bound_mm, best_rot / bound_rot, best_mm / bound_mm,
               medians[c].rot[1] / bound_rot, medians[c].mm[1] / bound_mm, 0.7 * best_rot / bound_rot,
               0.7 * best_mm / bound_mm, ok ? "yes" : "no");
  }
  fmt::print("\nThe 0.7x target is reachable by an efficient estimator in {} of {} outlier-free cells.\n", reachable, half);
  return 0;
}
