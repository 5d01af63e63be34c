// SPDX-License-Identifier: MIT
#include "core/progress.h"

#include <unistd.h>

#include <cstdio>
#include <optional>

#include <fmt/format.h>
#include <tbb/global_control.h>

namespace graspkit {

ProgressBar::ProgressBar(std::string what, int64_t total, bool enabled)
    : what_(std::move(what)), total_(total), enabled_(enabled && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (!enabled_) return;
  Draw(done_.load());
  std::fputc('\n', stderr);
}

void ProgressBar::Tick(int64_t n) {
  const int64_t done = done_.fetch_add(n) + n;
  if (!enabled_) return;
  std::unique_lock lock(draw_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  const auto now = std::chrono::steady_clock::now();
  if (drew_ && now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
  last_draw_ = now;
  Draw(done);
}

void ProgressBar::Draw(int64_t done) {
  drew_ = true;
  constexpr int kWidth = 30;
  const double share = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
  const int filled = static_cast<int>(share * kWidth);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0 ? done / seconds : 0;
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  std::fputs(fmt::format("\r[{}] {}/{} {} ({:.0f}/s)", bar, done, total_, what_, rate).c_str(), stderr);
  std::fflush(stderr);
}

struct ThreadLimitState {
  std::optional<tbb::global_control> control;
};

ThreadLimit::ThreadLimit(int threads) : state_(std::make_unique<ThreadLimitState>()) {
  if (threads > 0) state_->control.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
}

ThreadLimit::~ThreadLimit() = default;

}  // namespace graspkit
