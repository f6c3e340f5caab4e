#pragma once
// A fixed-size log-linear histogram of durations in nanoseconds (HdrHistogram-like: 64 linear
// sub-buckets per power of two, so a recorded value is known to within 1/64 = 1.6 %). Recording
// is O(1), allocation-free and lock-free for a single writer; reading happens after the run.

#include <array>
#include <cstdint>

namespace liftsim {

struct LatencyStats {
  std::int64_t count = 0;
  double min_ns = 0.0;
  double median_ns = 0.0;
  double p99_ns = 0.0;
  double p999_ns = 0.0;
  double max_ns = 0.0;
  double mean_ns = 0.0;
};

class LatencyHistogram {
 public:
  static constexpr int kSubBucketBits = 6;
  static constexpr int kSubBuckets = 1 << kSubBucketBits;
  static constexpr int kMagnitudes = 40;  // up to 2^45 ns, about 9.8 hours

  void Record(std::int64_t value_ns) noexcept;
  void Clear() noexcept;
  std::int64_t count() const noexcept { return count_; }
  // Value at quantile q in [0, 1] (upper edge of its bucket, clamped to the exact max).
  double Quantile(double q) const noexcept;
  LatencyStats Stats() const noexcept;

 private:
  static int BucketIndex(std::int64_t value_ns) noexcept;
  static double BucketUpperEdge(int index) noexcept;

  std::array<std::uint64_t, kSubBuckets * kMagnitudes> buckets_{};
  std::int64_t count_ = 0;
  std::int64_t min_ = 0;
  std::int64_t max_ = 0;
  double sum_ = 0.0;
};

}  // namespace liftsim
