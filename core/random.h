// SPDX-License-Identifier: MIT
// Deterministic random streams. Every random draw in graspkit comes from a stream seeded
// by (global seed, item key, copy index), so output does not depend on thread count or
// processing order.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace graspkit {

// 64-bit FNV-1a of `key`; stable across platforms and runs.
uint64_t HashKey(std::string_view key);

// The seed of the stream for (seed, key, copy), mixed with splitmix64.
uint64_t StreamSeed(uint64_t seed, std::string_view key, uint64_t copy = 0);

// A generator whose draws are the same on every platform (mt19937_64 is specified by the
// standard; the distributions below are written here because std's are not).
class RandomStream {
 public:
  RandomStream(uint64_t seed, std::string_view key, uint64_t copy = 0)
      : engine_(StreamSeed(seed, key, copy)) {}
  explicit RandomStream(uint64_t raw_seed) : engine_(raw_seed) {}

  uint64_t Next() { return engine_(); }
  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [lo, hi] (inclusive).
  int64_t UniformInt(int64_t lo, int64_t hi);
  // True with probability p.
  bool Bernoulli(double p) { return Uniform() < p; }
  // Standard normal (Marsaglia polar method; deterministic across platforms).
  double Normal();
  double Normal(double mean, double stddev) { return mean + stddev * Normal(); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace graspkit
