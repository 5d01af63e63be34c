// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "depth/object_points.h"

namespace graspkit::depth {

// Quantiles of an object's heights to a tenth of a millimetre from one counting pass
// (sorting thousands of heights per object cost more than the rest of a grasp).
class HeightHistogram {
 public:
  // Bins from kAboveTable up, filled by Add (the common case: one pass with the heights);
  // when a height is beyond them, overflow() tells the caller to build it again from all
  // heights with their range.
  HeightHistogram() : lo_(kAboveTable), counts_(kFixedBins, 0) {}
  // The heights in [from, ...) of `heights` (NaN = none), whose range is [lo, hi].
  HeightHistogram(const std::vector<float>& heights, double lo, double hi, double from) : lo_(lo) {
    counts_.assign(static_cast<size_t>((hi - lo) * kPerBin) + 2, 0);
    for (float h : heights)
      if (h >= from) ++counts_[static_cast<size_t>(std::max(0.0, (h - lo_) * kPerBin))], ++total_;
  }
  // The fixed bins' fill loop: `Count(h)` per height at or above kAboveTable (in locals,
  // so that the loop keeps its counters in registers), then `Close()`.
  class Filler {
   public:
    explicit Filler(HeightHistogram& h) : histogram_(h), bins_(h.counts_.data()), size_(h.counts_.size()) {}
    void Count(float h) {
      // Truncated through int as the four-at-a-time path does; beyond int: overflow.
      const float scaled = (h - static_cast<float>(kAboveTable)) * static_cast<float>(kPerBin);
      CountBin(scaled < 2e9f ? static_cast<int>(scaled) : -1);
    }
    // The same for a bin computed by the caller as Count computes it (negative: overflow).
    void CountBin(int bin) {
      if (static_cast<size_t>(bin) < size_) ++bins_[bin];
      else overflow_ = true;
    }
    // `counted`: how many heights were given (kept out of the loop: a counter there,
    // in memory beside the bins, chained every iteration on the one before).
    void Close(size_t counted) { histogram_.total_ = counted, histogram_.overflow_ = overflow_; }

   private:
    HeightHistogram& histogram_;
    uint32_t* bins_;
    size_t size_;
    bool overflow_ = false;
  };
  bool overflow() const { return overflow_; }
  // The centre of the bin holding the nearest-rank q-quantile.
  double Quantile(double q) const {
    const size_t rank = std::min(total_ - 1, static_cast<size_t>(q * static_cast<double>(total_ - 1) + 0.5));
    size_t seen = 0;
    for (size_t b = 0; b < counts_.size(); ++b) {
      seen += counts_[b];
      if (seen > rank) return lo_ + (static_cast<double>(b) + 0.5) / kPerBin;
    }
    return lo_ + static_cast<double>(counts_.size()) / kPerBin;
  }

  static constexpr double kPerBin = 10000;  // bins of a tenth of a millimetre

 private:
  static constexpr size_t kFixedBins = 5000;  // up to half a metre above the table
  double lo_ = 0;
  size_t total_ = 0;
  bool overflow_ = false;
  std::vector<uint32_t> counts_;
};

}  // namespace graspkit::depth
