#include "liftsim/rt_core/latency_histogram.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace liftsim {

// Values below kSubBuckets are exact (magnitude 0). Above, magnitude k >= 1 covers
// [2^(k+5), 2^(k+6)) in kSubBuckets steps of 2^(k-1) ns.
int LatencyHistogram::BucketIndex(std::int64_t value_ns) noexcept {
  const auto v = static_cast<std::uint64_t>(std::max<std::int64_t>(value_ns, 0));
  if (v < static_cast<std::uint64_t>(kSubBuckets)) return static_cast<int>(v);
  const int msb = 63 - std::countl_zero(v);        // >= kSubBucketBits
  const int magnitude = msb - kSubBucketBits + 1;  // >= 1
  if (magnitude >= kMagnitudes) return kSubBuckets * kMagnitudes - 1;
  // v >> (magnitude - 1) is in [kSubBuckets, 2 kSubBuckets): map it to [0, kSubBuckets).
  const int sub_index = static_cast<int>((v >> (magnitude - 1)) - kSubBuckets);
  return magnitude * kSubBuckets + sub_index;
}

double LatencyHistogram::BucketUpperEdge(int index) noexcept {
  const int magnitude = index / kSubBuckets;
  const int sub = index % kSubBuckets;
  if (magnitude == 0) return static_cast<double>(sub);
  return std::ldexp(static_cast<double>(kSubBuckets + sub + 1), magnitude - 1) - 1.0;
}

void LatencyHistogram::Record(std::int64_t value_ns) noexcept {
  if (count_ == 0) {
    min_ = max_ = value_ns;
  } else {
    min_ = std::min(min_, value_ns);
    max_ = std::max(max_, value_ns);
  }
  ++count_;
  sum_ += static_cast<double>(value_ns);
  ++buckets_[static_cast<std::size_t>(BucketIndex(value_ns))];
}

void LatencyHistogram::Clear() noexcept {
  *this = LatencyHistogram();
}

double LatencyHistogram::Quantile(double q) const noexcept {
  if (count_ == 0) return 0.0;
  const auto rank =
      static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < buckets_.size(); ++i) {
    seen += buckets_[i];
    if (seen >= std::max<std::uint64_t>(rank, 1)) {
      return std::clamp(BucketUpperEdge(static_cast<int>(i)), static_cast<double>(min_),
                        static_cast<double>(max_));
    }
  }
  return static_cast<double>(max_);
}

LatencyStats LatencyHistogram::Stats() const noexcept {
  LatencyStats s;
  s.count = count_;
  if (count_ == 0) return s;
  s.min_ns = static_cast<double>(min_);
  s.max_ns = static_cast<double>(max_);
  s.mean_ns = sum_ / static_cast<double>(count_);
  s.median_ns = Quantile(0.5);
  s.p99_ns = Quantile(0.99);
  s.p999_ns = Quantile(0.999);
  return s;
}

}  // namespace liftsim
