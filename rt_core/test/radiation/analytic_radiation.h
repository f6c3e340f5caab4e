#pragma once
// Analytic radiation test case: K(s) = sum_m b_m s / (s^2 + 2 zeta_m w0_m s + w0_m^2), whose
// damping B(w) = Re K(iw), added mass A(w) = A_inf + Im K(iw) / w and impulse response K(t) are
// exact.

#include <cmath>
#include <complex>
#include <vector>

#include "liftsim/rt_core/hydro_database.h"

namespace liftsim::testing {

struct SecondOrderTerm {
  double b = 0.0;
  double w0 = 0.0;
  double zeta = 0.0;

  std::complex<double> K(std::complex<double> s) const {
    return b * s / (s * s + 2.0 * zeta * w0 * s + w0 * w0);
  }
  double Impulse(double t) const {  // zeta < 1
    const double sigma = zeta * w0;
    const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
    return b * std::exp(-sigma * t) * (std::cos(wd * t) - sigma / wd * std::sin(wd * t));
  }
  double Step(double t) const {  // int_0^t K = b e^{-sigma t} sin(wd t) / wd
    const double sigma = zeta * w0;
    const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
    return b * std::exp(-sigma * t) * std::sin(wd * t) / wd;
  }
  std::complex<double> Pole() const { return {-zeta * w0, w0 * std::sqrt(1.0 - zeta * zeta)}; }
  // Residue of K at Pole(): b p / (p - conj(p)).
  std::complex<double> Residue() const {
    const std::complex<double> p = Pole();
    return b * p / (p - std::conj(p));
  }
};

struct AnalyticKernel {
  std::vector<SecondOrderTerm> terms;
  std::complex<double> K(double omega) const {
    std::complex<double> k = 0.0;
    for (const auto& t : terms)
      k += t.K({0.0, omega});
    return k;
  }
  double Impulse(double t) const {
    double k = 0.0;
    for (const auto& term : terms)
      k += term.Impulse(t);
    return k;
  }
  double Step(double t) const {
    double k = 0.0;
    for (const auto& term : terms)
      k += term.Step(t);
    return k;
  }
};

inline std::vector<double> Grid(double w_lo, double w_hi, double dw) {
  std::vector<double> w;
  for (double x = w_lo; x <= w_hi + 1e-9; x += dw)
    w.push_back(x);
  return w;
}

// A heave-like fourth-order kernel and a roll-like second-order kernel.
inline AnalyticKernel HeaveKernel() {
  return {{{2.0e6, 0.8, 0.35}, {0.6e6, 2.0, 0.5}}};
}
inline AnalyticKernel RollKernel() {
  return {{{3.0e8, 0.9, 0.25}}};
}
// Sway-roll coupling, small enough that B22 B44 - B24^2 > 0 everywhere.
inline AnalyticKernel SwayKernel() {
  return {{{1.0e6, 1.0, 0.4}}};
}
inline AnalyticKernel SwayRollKernel() {
  return {{{-2.0e6, 0.95, 0.3}}};
}

// A database with these kernels on (2,2), (2,4)=(4,2), (3,3), (4,4), a negligible yaw damping, and
// A_inf on the diagonal.
inline HydroDatabase AnalyticDatabase(const std::vector<double>& omega, bool with_a_inf) {
  HydroDatabase db;
  db.source = "analytic";
  db.omega_radps = omega;
  db.has_added_mass_infinite = with_a_inf;
  Mat6 a_inf = Mat6::Zero();
  a_inf.diagonal() << 1.0e6, 1.5e6, 3.0e6, 4.0e8, 5.0e8, 6.0e8;
  a_inf(1, 3) = a_inf(3, 1) = -2.0e6;
  db.added_mass_infinite = a_inf;
  const AnalyticKernel sway = SwayKernel();
  const AnalyticKernel heave = HeaveKernel();
  const AnalyticKernel roll = RollKernel();
  const AnalyticKernel coupling = SwayRollKernel();
  const AnalyticKernel yaw{{{1.0, 1.0, 0.5}}};  // negligible against yaw added mass
  for (double w : omega) {
    Mat6 a = a_inf;
    Mat6 b = Mat6::Zero();
    auto put = [&](int i, int j, const AnalyticKernel& k) {
      const std::complex<double> v = k.K(w);
      b(i, j) = v.real();
      a(i, j) = a_inf(i, j) + v.imag() / w;
    };
    put(1, 1, sway);
    put(2, 2, heave);
    put(3, 3, roll);
    put(1, 3, coupling);
    put(3, 1, coupling);
    put(5, 5, yaw);
    db.added_mass.push_back(a);
    db.damping.push_back(b);
  }
  return db;
}

}  // namespace liftsim::testing
