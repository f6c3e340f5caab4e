#pragma once
// Radiation in the time domain from frequency-domain data (Cummins, Ogilvie).
//
//   K_ij(t) = (2/pi) int_0^inf B_ij(w) cos(w t) dw                      (retardation function)
//   K_ij(iw) = int_0^inf K_ij(t) e^{-iwt} dt = B_ij(w) + i w (A_ij(w) - A_ij(inf))
//   A_ij(w) = A_ij(inf) - (1/w) int_0^inf K_ij(t) sin(w t) dt            (Ogilvie)
//
// B(w) is taken as piecewise linear between the tabulated frequencies, with B(0) = 0 prepended
// when the grid starts above zero (true for deep and finite water depth), and continued above
// the last tabulated frequency w_N by a power-law tail B(w) = B(w_N) (w_N / w)^p, integrated up to
// `end_factor` w_N (the rest is dropped: a fraction end_factor^(1-p) of the tail's area). Each
// segment of the cosine integral is integrated exactly for the linear interpolant (a Filon-type
// rule): for w t -> 0 it is the trapezoid rule, and it does not alias at large t, where a plain
// trapezoid sum on a grid of spacing dw repeats itself with period 2 pi / dw.
//
// Build-time code (allocates); nothing here runs in the real-time step.

#include <complex>
#include <vector>

#include "liftsim/rt_core/hydro_database.h"

namespace liftsim {

// High-frequency continuation of B(w) above the last tabulated frequency.
struct DampingTail {
  bool enabled = true;
  double exponent = 3.0;     // B(w) = B(w_N) (w_N / w)^exponent, exponent > 1
  double end_factor = 20.0;  // integrate the tail up to end_factor * w_N
};

struct RetardationOptions {
  DampingTail tail;
};

// One DOF pair (i, j) of a database as plain series (A and B at each tabulated frequency).
struct PairSeries {
  std::vector<double> omega;  // [rad/s], ascending, > 0
  std::vector<double> a;      // A_ij(w)
  std::vector<double> b;      // B_ij(w)
};

PairSeries ExtractPair(const HydroDatabase& db, int i, int j);

// K(t) for one pair from its damping series (omega ascending, positive).
double RetardationAt(const std::vector<double>& omega, const std::vector<double>& b, double t_s,
                     const RetardationOptions& options = {});

// K(m dt) for m = 0 .. count - 1.
std::vector<double> RetardationSamples(const std::vector<double>& omega,
                                       const std::vector<double>& b, double dt_s, int count,
                                       const RetardationOptions& options = {});

// int_0^{(n-1) dt} k(t) sin(w t) dt and the cosine counterpart, with k piecewise linear between
// the samples k[m] = K(m dt) (exact per segment).
double SineTransform(const std::vector<double>& k, double dt_s, double omega);
double CosineTransform(const std::vector<double>& k, double dt_s, double omega);

// K(iw) = B(w) + i w (A(w) - A_inf) at each tabulated frequency.
std::vector<std::complex<double>> RadiationFrequencyResponse(const PairSeries& series,
                                                             double a_inf);

// A_inf from Ogilvie's relation: with S(w) = int_0^T K(t) sin(w t) dt (K from the damping),
// A_inf = A(w) + S(w) / w at every frequency; the least-squares constant over the frequencies in
// [omega_min, omega_max] is taken in the sense of the frequency response (residual
// w (A(w) - A_inf) + S(w), i.e. the imaginary part of K(iw)), which weights frequency k by w_k^2.
struct OgilvieOptions {
  RetardationOptions retardation;
  double dt_s = 0.02;      // K(t) sampling
  double memory_s = 80.0;  // T: K(t) is integrated over [0, T]
  double omega_min_radps = 0.0;
  double omega_max_radps = 1e300;
};

struct OgilvieEstimate {
  double a_inf = 0.0;
  // RMS over the used frequencies of A(w) + S(w)/w - a_inf: how constant the estimate is (a
  // consistency measure of A and B; large values mean truncated or inconsistent data).
  double rms_spread = 0.0;
  int frequencies_used = 0;
};

OgilvieEstimate EstimateAddedMassInfinite(const PairSeries& series,
                                          const OgilvieOptions& options = {});

}  // namespace liftsim
