#include "liftsim/io/watchdog.h"

#include <gtest/gtest.h>

namespace liftsim::io {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(WatchdogTest, NeverFedIsNeutralWithoutAlarm) {
  Watchdog w;
  EXPECT_EQ(w.timeout_ns(), 200 * kMs);
  EXPECT_FALSE(w.Update(0));
  EXPECT_FALSE(w.Update(10'000 * kMs));
  EXPECT_FALSE(w.live());
  EXPECT_FALSE(w.tripped());
  EXPECT_FALSE(w.ever_fed());
  EXPECT_EQ(w.trip_count(), 0);
}

TEST(WatchdogTest, TripsAtExactlyTheTimeout) {
  Watchdog w;
  w.Feed(1000 * kMs);
  EXPECT_TRUE(w.Update(1000 * kMs));
  EXPECT_TRUE(w.Update(1200 * kMs - 1));  // 1 ns before the boundary: still live
  EXPECT_FALSE(w.tripped());
  EXPECT_FALSE(w.Update(1200 * kMs));  // exactly 200 ms after the last frame: tripped
  EXPECT_TRUE(w.tripped());
  EXPECT_EQ(w.trip_count(), 1);
  EXPECT_FALSE(w.Update(5000 * kMs));
  EXPECT_EQ(w.trip_count(), 1);  // one trip per silence, not one per update
}

TEST(WatchdogTest, FeedingKeepsItLiveAndRecoveryClearsTheAlarm) {
  Watchdog w;
  for (std::int64_t t = 0; t <= 2000 * kMs; t += 100 * kMs) {
    w.Feed(t);
    EXPECT_TRUE(w.Update(t + 199 * kMs));
  }
  EXPECT_EQ(w.trip_count(), 0);
  EXPECT_FALSE(w.Update(2200 * kMs));
  EXPECT_TRUE(w.tripped());
  w.Feed(2300 * kMs);
  EXPECT_TRUE(w.Update(2300 * kMs));
  EXPECT_FALSE(w.tripped());
  EXPECT_FALSE(w.Update(2500 * kMs));
  EXPECT_EQ(w.trip_count(), 2);
  EXPECT_EQ(w.last_feed_ns(), 2300 * kMs);
}

TEST(WatchdogTest, ConfigurableTimeout) {
  Watchdog w(50 * kMs);
  w.Feed(0);
  EXPECT_TRUE(w.Update(49 * kMs));
  EXPECT_FALSE(w.Update(50 * kMs));
  EXPECT_TRUE(w.tripped());
}

}  // namespace
}  // namespace liftsim::io
