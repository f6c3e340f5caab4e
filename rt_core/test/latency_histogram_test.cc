#include "liftsim/rt_core/latency_histogram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace liftsim {
namespace {

TEST(LatencyHistogram, SmallValuesAreExact) {
  LatencyHistogram h;
  for (int v = 0; v < 64; ++v)
    h.Record(v);
  EXPECT_EQ(h.count(), 64);
  EXPECT_DOUBLE_EQ(h.Quantile(0.0), 0.0);
  EXPECT_DOUBLE_EQ(h.Quantile(1.0), 63.0);
  EXPECT_DOUBLE_EQ(h.Quantile(0.5), 31.0);
}

TEST(LatencyHistogram, QuantilesWithinBucketPrecisionOfSortedSample) {
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> dist(9.0, 1.0);  // around 8 us, long tail
  std::vector<std::int64_t> values;
  LatencyHistogram h;
  for (int i = 0; i < 100000; ++i) {
    const auto v = static_cast<std::int64_t>(dist(rng));
    values.push_back(v);
    h.Record(v);
  }
  std::sort(values.begin(), values.end());
  for (double q : {0.5, 0.9, 0.99, 0.999}) {
    const double exact = static_cast<double>(values[static_cast<std::size_t>(q * 100000) - 1]);
    EXPECT_NEAR(h.Quantile(q), exact, exact / 32.0) << "q=" << q;
  }
  const LatencyStats s = h.Stats();
  EXPECT_EQ(s.min_ns, static_cast<double>(values.front()));
  EXPECT_EQ(s.max_ns, static_cast<double>(values.back()));
}

TEST(LatencyHistogram, HugeAndNegativeValuesAreClamped) {
  LatencyHistogram h;
  h.Record(-5);
  h.Record(std::int64_t{1} << 50);
  EXPECT_EQ(h.count(), 2);
  EXPECT_DOUBLE_EQ(h.Stats().max_ns, static_cast<double>(std::int64_t{1} << 50));
}

}  // namespace
}  // namespace liftsim
