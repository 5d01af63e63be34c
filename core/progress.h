// SPDX-License-Identifier: MIT
// What every long-running command shares: a progress bar on stderr and --threads N.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace graspkit {

// A progress bar on stderr, safe to tick from many threads. It draws only when enabled
// and stderr is a terminal, at most ten times a second.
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

// Caps the worker threads of everything run while it lives (oneTBB's global limit);
// `threads` <= 0 leaves every core.
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  std::unique_ptr<struct ThreadLimitState> state_;
};

}  // namespace graspkit
