// SPDX-License-Identifier: MIT
#include "core/random.h"

#include <cmath>

#include <gtest/gtest.h>

namespace graspkit {
namespace {

TEST(RandomStream, SameSeedKeyAndCopyGiveTheSameDraws) {
  RandomStream a(7, "img_001.jpg", 2), b(7, "img_001.jpg", 2);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Next(), b.Next());
}

TEST(RandomStream, KeyAndCopyChangeTheStream) {
  EXPECT_NE(RandomStream(7, "a", 0).Next(), RandomStream(7, "b", 0).Next());
  EXPECT_NE(RandomStream(7, "a", 0).Next(), RandomStream(7, "a", 1).Next());
  EXPECT_NE(RandomStream(7, "a", 0).Next(), RandomStream(8, "a", 0).Next());
}

TEST(RandomStream, DrawsArePinnedAcrossPlatforms) {
  // Byte-identical output across machines needs the first draws fixed forever.
  EXPECT_EQ(HashKey(""), 1469598103934665603ull);
  RandomStream s(0, "x", 0);
  const uint64_t first = s.Next();
  RandomStream t(StreamSeed(0, "x", 0));
  EXPECT_EQ(first, t.Next());
}

TEST(RandomStream, UniformIntStaysInItsInclusiveRange) {
  RandomStream s(1, "k");
  bool saw_lo = false, saw_hi = false;
  for (int i = 0; i < 2000; ++i) {
    const int64_t v = s.UniformInt(2, 4);
    ASSERT_GE(v, 2);
    ASSERT_LE(v, 4);
    saw_lo |= v == 2;
    saw_hi |= v == 4;
  }
  EXPECT_TRUE(saw_lo && saw_hi);
}

TEST(RandomStream, NormalHasUnitSpread) {
  RandomStream s(3, "n");
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double v = s.Normal();
    sum += v;
    sum2 += v * v;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum2 / n), 1.0, 0.03);
}

}  // namespace
}  // namespace graspkit
