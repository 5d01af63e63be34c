// SPDX-License-Identifier: MIT
#include "annotate/thread_limit.h"

#include <tbb/global_control.h>

namespace graspkit::annotate {

struct ThreadLimit::Control {
  explicit Control(int threads) : limit(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads)) {}
  tbb::global_control limit;
};

ThreadLimit::ThreadLimit(int threads) {
  if (threads > 0) control_ = std::make_unique<Control>(threads);
}

ThreadLimit::~ThreadLimit() = default;

}  // namespace graspkit::annotate
