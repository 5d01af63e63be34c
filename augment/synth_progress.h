// SPDX-License-Identifier: MIT
// A progress bar on stderr for long synthesis runs, safe to tick from many threads. It
// draws only when enabled and stderr is a terminal, at most ten times a second.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace graspkit::augment {

class ProgressBar {
 public:
  // `what` names the items ("images"); `enabled` false (--quiet) never draws.
  ProgressBar(std::string what, int64_t total, bool enabled);
  ~ProgressBar();  // ends the line it drew
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void Tick(int64_t n = 1);

 private:
  void Draw(int64_t done);

  std::string what_;
  int64_t total_ = 0;
  bool enabled_ = false;
  std::atomic<int64_t> done_{0};
  std::mutex draw_mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drew_ = false;
};

}  // namespace graspkit::augment
