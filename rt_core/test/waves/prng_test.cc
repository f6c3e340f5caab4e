#include "liftsim/rt_core/waves/prng.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace liftsim {
namespace {

// Reference outputs of the published SplitMix64 algorithm for seed 0.
TEST(Prng, SplitMix64ReferenceValues) {
  SplitMix64 sm(0);
  EXPECT_EQ(sm.Next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(sm.Next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(sm.Next(), 0x06c45d188009454fULL);
}

// xoshiro256** seeded by SplitMix64: recordings depend on this stream, so a change here changes
// every recorded irregular sea. The pinned values come from an independent implementation of the
// published algorithms (Python, arbitrary-precision integers masked to 64 bits).
TEST(Prng, XoshiroStreamIsStable) {
  Xoshiro256StarStar rng(42);
  const std::uint64_t first = rng.Next();
  const std::uint64_t second = rng.Next();
  Xoshiro256StarStar again(42);
  EXPECT_EQ(again.Next(), first);
  EXPECT_EQ(again.Next(), second);
  Xoshiro256StarStar other(43);
  EXPECT_NE(other.Next(), first);
  Xoshiro256StarStar pinned(20240601);
  const std::uint64_t expected[3] = {0x59761096949c683dULL, 0x7e436068556fab29ULL,
                                     0xe6a51fbfd60edd06ULL};
  for (std::uint64_t e : expected)
    EXPECT_EQ(pinned.Next(), e);
}

TEST(Prng, UnitIntervalAndPhaseAreHalfOpen) {
  EXPECT_EQ(UnitIntervalFromBits(0), 0.0);
  EXPECT_LT(UnitIntervalFromBits(~0ULL), 1.0);
  EXPECT_EQ(UnitIntervalFromBits(~0ULL), 1.0 - 0x1p-53);
  EXPECT_LT(PhaseFromBits(~0ULL), kTwoPi);
  EXPECT_GE(PhaseFromBits(0), 0.0);
  // Roughly uniform: mean of many draws near 1/2.
  Xoshiro256StarStar rng(7);
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i)
    sum += UnitIntervalFromBits(rng.Next());
  EXPECT_NEAR(sum / n, 0.5, 0.005);
}

}  // namespace
}  // namespace liftsim
