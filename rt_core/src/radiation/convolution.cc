#include "liftsim/rt_core/radiation/convolution.h"

#include <algorithm>
#include <cmath>

namespace liftsim {

std::vector<RetardationKernel> RetardationKernels(const HydroDatabase& db, double dt_s,
                                                  double memory_s,
                                                  const RetardationOptions& options) {
  std::vector<RetardationKernel> out;
  const int n = std::max(2, static_cast<int>(std::ceil(memory_s / dt_s)) + 1);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const PairSeries s = ExtractPair(db, i, j);
      const bool nonzero = std::any_of(s.b.begin(), s.b.end(), [](double v) { return v != 0.0; });
      if (!nonzero) continue;
      out.push_back({i, j, RetardationSamples(s.omega, s.b, dt_s, n, options)});
    }
  }
  return out;
}

ConvolutionRadiation::ConvolutionRadiation(std::vector<RetardationKernel> kernels, double dt_s)
    : kernels_(std::move(kernels)), dt_s_(dt_s) {
  length_ = 2;
  for (const RetardationKernel& k : kernels_)
    length_ = std::max(length_, int(k.k.size()));
  for (RetardationKernel& k : kernels_)
    k.k.resize(static_cast<std::size_t>(length_), 0.0);
  history_.assign(static_cast<std::size_t>(length_), Vec6::Zero());
}

void ConvolutionRadiation::Push(const Vec6& nu) noexcept {
  head_ = (head_ + 1) % length_;
  history_[static_cast<std::size_t>(head_)] = nu;
  ++count_;
}

Vec6 ConvolutionRadiation::Memory() const noexcept {
  Vec6 mu = Vec6::Zero();
  const int l = static_cast<int>(std::min<long long>(count_, length_));
  if (l < 2) return mu;
  for (const RetardationKernel& k : kernels_) {
    double sum = 0.5 * (k.k[0] * history_[static_cast<std::size_t>(head_)](k.col));
    int idx = head_;
    for (int m = 1; m < l; ++m) {
      idx = idx == 0 ? length_ - 1 : idx - 1;
      const double w = m == l - 1 ? 0.5 : 1.0;
      sum += w * k.k[static_cast<std::size_t>(m)] * history_[static_cast<std::size_t>(idx)](k.col);
    }
    mu(k.row) += dt_s_ * sum;
  }
  return mu;
}

void ConvolutionRadiation::Reset() noexcept {
  std::fill(history_.begin(), history_.end(), Vec6::Zero());
  head_ = -1;
  count_ = 0;
}

}  // namespace liftsim
