// SPDX-License-Identifier: MIT
// --threads N for the annotate commands: caps the worker threads of everything run while
// the object lives (oneTBB's global limit).
#pragma once

#include <memory>

namespace graspkit::annotate {

class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);  // <= 0: all cores
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Control;
  std::unique_ptr<Control> control_;
};

}  // namespace graspkit::annotate
