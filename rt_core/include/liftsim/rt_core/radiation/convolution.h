#pragma once
// Reference radiation model: the Cummins memory integral evaluated directly on the fixed step,
//
//   mu_i(t_n) = sum_j int_0^{t_n} K_ij(t_n - s) nu_j(s) ds
//             ~ dt sum_j sum_{m=0}^{L-1} w_m K_ij(m dt) nu_j(t_{n-m}),
//
// trapezoid weights w_0 = w_{L-1} = 1/2 (else 1), over the L = min(n + 1, N) samples of a
// fixed-length history of N steps (the kernel length: K is taken as zero beyond (N - 1) dt).
// The velocity at t_n is part of the sum (K(0) nu(t_n) dt / 2), so the force at a step needs the
// velocity at that step. Costs O(N x pairs) per step: for tests and validation, not for the
// real-time loop. Allocates at construction only.

#include <string>
#include <vector>

#include "liftsim/rt_core/hydro_database.h"
#include "liftsim/rt_core/radiation/retardation.h"
#include "liftsim/rt_core/spatial.h"

namespace liftsim {

struct RetardationKernel {
  int row = 0;            // force DOF i
  int col = 0;            // velocity DOF j
  std::vector<double> k;  // K_ij(m dt), m = 0 .. N - 1
};

// Kernels of every pair whose B_ij is not identically zero, from the database's damping
// (cosine transform, see retardation.h), sampled at dt over memory_s.
std::vector<RetardationKernel> RetardationKernels(const HydroDatabase& db, double dt_s,
                                                  double memory_s,
                                                  const RetardationOptions& options = {});

class ConvolutionRadiation {
 public:
  // All kernels must have the same length N >= 2.
  ConvolutionRadiation(std::vector<RetardationKernel> kernels, double dt_s);

  // Appends the body velocity at the next step (the first call is t = 0).
  void Push(const Vec6& nu) noexcept;
  // mu at the step of the latest Push (zero before any).
  Vec6 Memory() const noexcept;
  Vec6 Force() const noexcept { return -Memory(); }
  void Reset() noexcept;

  double dt_s() const { return dt_s_; }
  int history_length() const { return length_; }

 private:
  std::vector<RetardationKernel> kernels_;
  double dt_s_ = 0.0;
  int length_ = 0;
  std::vector<Vec6> history_;  // ring buffer, history_[head_] is the latest
  int head_ = -1;
  long long count_ = 0;
};

}  // namespace liftsim
