// SPDX-License-Identifier: MIT
// What the COCO benchmarks share: wall and CPU clocks, and the parse floor (load the bytes,
// parse them with simdjson's DOM parser, nothing else).
#pragma once

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <simdjson.h>
#include <sys/resource.h>

namespace graspkit::bench {

using Clock = std::chrono::steady_clock;

inline double Seconds(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// CPU seconds (user + system, all threads) of the process so far: on a shared machine the
// wall clock also measures the other processes.
inline double CpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Wall seconds to load `path` and parse it whole with a fresh simdjson DOM parser; `cpu`
// becomes the smaller of itself and the CPU seconds it took.
inline double ParseFloor(const std::string& path, double& cpu) {
  const double cpu_start = CpuSeconds();
  const auto start = Clock::now();
  simdjson::padded_string text;
  simdjson::dom::parser parser;
  simdjson::dom::element root;
  if (simdjson::padded_string::load(path).get(text) || parser.parse(text).get(root)) {
    std::fprintf(stderr, "cannot parse %s\n", path.c_str());
    std::exit(1);
  }
  const double wall = Seconds(start);
  cpu = std::min(cpu, CpuSeconds() - cpu_start);
  return wall;
}

}  // namespace graspkit::bench
