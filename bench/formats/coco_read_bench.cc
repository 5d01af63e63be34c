// SPDX-License-Identifier: MIT
// Times reading a COCO ground truth + results pair into Datasets (what the evaluator
// does before matching) against the floor: loading the same bytes and parsing them with
// the same parser (simdjson DOM) and nothing else. Best of N runs.
// usage: coco_read_bench GT.json DT.json [runs=5]
#include <chrono>
#include <cstdio>
#include <string>

#include <simdjson.h>

#include "bench/formats/coco_bench_clock.h"
#include "formats/coco.h"
#include "formats/json_input.h"

namespace {

using graspkit::bench::Seconds;

double ParseOnly(const std::string& path) {
  double cpu = 1e9;
  return graspkit::bench::ParseFloor(path, cpu);
}

// The windowed reader's own floor: the same file through the same windows and parser,
// every element visited and nothing done with it.
double WindowedParseOnly(const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  size_t n = 0;
  const graspkit::Status status = graspkit::formats::json::ForEachArrayElementInFile(
      path, "a list", [&](const graspkit::formats::json::element&, const graspkit::formats::json::Path&) {
        ++n;
        return graspkit::Status{};
      });
  if (!status) {
    std::fprintf(stderr, "%s\n", status.error().ToString().c_str());
    std::exit(1);
  }
  return Seconds(start);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: coco_read_bench GT.json DT.json [runs=5]\n");
    return 2;
  }
  const std::string gt_path = argv[1], dt_path = argv[2];
  const int runs = argc > 3 ? std::stoi(argv[3]) : 5;
  double floor_gt = 1e9, floor_dt = 1e9, window_dt = 1e9, read_gt = 1e9, read_dt = 1e9, table_dt = 1e9;
  size_t objects = 0, detections = 0;
  for (int r = 0; r < runs; ++r) {
    floor_gt = std::min(floor_gt, ParseOnly(gt_path));
    floor_dt = std::min(floor_dt, ParseOnly(dt_path));
    window_dt = std::min(window_dt, WindowedParseOnly(dt_path));
    graspkit::Report report;
    auto start = std::chrono::steady_clock::now();
    auto gt = graspkit::formats::ReadCoco(gt_path, {}, report);
    read_gt = std::min(read_gt, Seconds(start));
    if (!gt) {
      std::fprintf(stderr, "%s\n", gt.error().ToString().c_str());
      return 1;
    }
    start = std::chrono::steady_clock::now();
    auto table = graspkit::formats::ReadCocoDetections(dt_path, *gt, {}, report);
    table_dt = std::min(table_dt, Seconds(start));
    if (!table) {
      std::fprintf(stderr, "%s\n", table.error().ToString().c_str());
      return 1;
    }
    start = std::chrono::steady_clock::now();
    auto dt = graspkit::formats::ReadCocoResults(dt_path, *gt, {}, report);
    read_dt = std::min(read_dt, Seconds(start));
    if (!dt) {
      std::fprintf(stderr, "%s\n", dt.error().ToString().c_str());
      return 1;
    }
    objects = gt->ObjectCount();
    detections = dt->ObjectCount();
  }
  std::printf("ground truth: %zu annotations, read %.3f s, floor (load + simdjson parse) %.3f s, ratio %.2f\n",
              objects, read_gt, floor_gt, read_gt / floor_gt);
  std::printf("results:      %zu detections, floor (load + simdjson parse) %.3f s, windowed floor %.3f s\n",
              detections, floor_dt, window_dt);
  std::printf("  into a DetectionTable (ReadCocoDetections): %.3f s, ratio %.2f (%.2f to the windowed floor)\n",
              table_dt, table_dt / floor_dt, table_dt / window_dt);
  std::printf("  into a Dataset (ReadCocoResults):           %.3f s, ratio %.2f\n", read_dt, read_dt / floor_dt);
  std::printf("both files, truth + table: %.3f s (floor %.3f s)\n", read_gt + table_dt, floor_gt + floor_dt);
  return 0;
}
