#include "liftsim/rt_core/spsc_ring.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <thread>

namespace liftsim {
namespace {

TEST(SpscRing, FifoAndOverflowCount) {
  SpscRing<int, 4> ring;
  for (int i = 0; i < 4; ++i)
    EXPECT_TRUE(ring.TryPush(i));
  EXPECT_FALSE(ring.TryPush(99));
  EXPECT_EQ(ring.overflow_count(), 1u);
  int v = -1;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(ring.TryPop(&v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(ring.TryPop(&v));
  EXPECT_TRUE(ring.empty());
}

// Two threads, a million items: every item arrives once, in order, none invented.
TEST(SpscRing, ConcurrentProducerConsumerKeepsOrder) {
  static SpscRing<std::uint64_t, 1024> ring;
  constexpr std::uint64_t kItems = 1'000'000;
  std::uint64_t attempts = 0;
  std::thread producer([&attempts] {
    for (std::uint64_t i = 0; i < kItems; ++attempts) {
      if (ring.TryPush(i)) ++i;
    }
  });
  std::uint64_t expected = 0;
  std::uint64_t v = 0;
  while (expected < kItems) {
    if (ring.TryPop(&v)) {
      ASSERT_EQ(v, expected);
      ++expected;
    }
  }
  producer.join();
  EXPECT_EQ(ring.pushed_count(), kItems);
  // Every refused push is counted as an overflow.
  EXPECT_EQ(attempts, kItems + ring.overflow_count());
}

}  // namespace
}  // namespace liftsim
