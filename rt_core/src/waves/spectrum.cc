#include "liftsim/rt_core/waves/spectrum.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "liftsim/rt_core/waves/det_math.h"

namespace liftsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double PeakFrequency(double tp_s) {
  return kTwoPi / tp_s;
}

// Composite Simpson's rule with `panels` (even) subintervals.
template <typename F>
double Simpson(const F& f, double a, double b, int panels) {
  if (!(b > a)) return 0.0;
  const double h = (b - a) / panels;
  double odd = 0.0;
  double even = 0.0;
  for (int i = 1; i < panels; ++i) {
    const double v = f(a + i * h);
    if (i % 2 != 0) {
      odd += v;
    } else {
      even += v;
    }
  }
  return h / 3.0 * (f(a) + 4.0 * odd + 2.0 * even + f(b));
}

// int_{a}^{b} w^n (s0 + (s1 - s0) (w - w0) / (w1 - w0)) dw on one table segment, [a, b] inside
// [w0, w1]: S = alpha + beta w, then the integral of alpha w^n + beta w^(n+1) in closed form.
double SegmentMoment(int n, double w0, double s0, double w1, double s1, double a, double b) {
  const double beta = (s1 - s0) / (w1 - w0);
  const double alpha = s0 - beta * w0;
  const auto prim = [&](double w) {
    return alpha * DetPowInt(w, n + 1) / (n + 1) + beta * DetPowInt(w, n + 2) / (n + 2);
  };
  return prim(b) - prim(a);
}

double TableMoment(const WaveSpectrum& s, int n, double lo, double hi) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < s.omega_radps.size(); ++i) {
    const double w0 = s.omega_radps[i];
    const double w1 = s.omega_radps[i + 1];
    const double a = std::fmax(w0, lo);
    const double b = std::fmin(w1, hi);
    if (!(b > a)) continue;
    sum += SegmentMoment(n, w0, s.density_m2s[i], w1, s.density_m2s[i + 1], a, b);
  }
  return sum;
}

}  // namespace

WaveSpectrum JonswapSpectrum(double hs_m, double tp_s, double gamma) {
  WaveSpectrum s;
  s.kind = SpectrumKind::kJonswap;
  s.hs_m = hs_m;
  s.tp_s = tp_s;
  s.gamma = gamma;
  return s;
}

WaveSpectrum PiersonMoskowitzSpectrum(double hs_m, double tp_s) {
  WaveSpectrum s;
  s.kind = SpectrumKind::kPiersonMoskowitz;
  s.hs_m = hs_m;
  s.tp_s = tp_s;
  s.gamma = 1.0;
  return s;
}

WaveSpectrum TableSpectrum(std::vector<double> omega_radps, std::vector<double> density_m2s) {
  WaveSpectrum s;
  s.kind = SpectrumKind::kTable;
  s.omega_radps = std::move(omega_radps);
  s.density_m2s = std::move(density_m2s);
  return s;
}

double JonswapDefaultGamma(double hs_m, double tp_s) noexcept {
  const double r = tp_s / std::sqrt(hs_m);
  if (r <= 3.6) return 5.0;
  if (r < 5.0) return DetExp(5.75 - 1.15 * r);
  return 1.0;
}

double EffectiveGamma(const WaveSpectrum& spectrum) noexcept {
  switch (spectrum.kind) {
    case SpectrumKind::kJonswap:
      return spectrum.gamma > 0.0 ? spectrum.gamma
                                  : JonswapDefaultGamma(spectrum.hs_m, spectrum.tp_s);
    case SpectrumKind::kPiersonMoskowitz:
      return 1.0;
    case SpectrumKind::kTable:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double PiersonMoskowitzDensity(double omega_radps, double hs_m, double tp_s) noexcept {
  if (!(omega_radps > 0.0)) return 0.0;
  const double wp = PeakFrequency(tp_s);
  const double x = wp / omega_radps;  // (w / wp)^-1
  const double x4 = DetPowInt(x, 4);
  return 5.0 / 16.0 * hs_m * hs_m * DetPowInt(wp, 4) * DetPowInt(omega_radps, -5) *
         DetExp(-1.25 * x4);
}

double JonswapDensity(double omega_radps, double hs_m, double tp_s, double gamma) noexcept {
  if (!(omega_radps > 0.0)) return 0.0;
  const double wp = PeakFrequency(tp_s);
  const double sigma = omega_radps <= wp ? 0.07 : 0.09;
  const double d = (omega_radps - wp) / (sigma * wp);
  const double r = DetExp(-0.5 * d * d);
  const double ln_gamma = DetLog(gamma);
  const double a_gamma = 1.0 - 0.287 * ln_gamma;
  return a_gamma * PiersonMoskowitzDensity(omega_radps, hs_m, tp_s) * DetExp(r * ln_gamma);
}

double SpectralDensity(const WaveSpectrum& spectrum, double omega_radps) noexcept {
  switch (spectrum.kind) {
    case SpectrumKind::kJonswap:
      return JonswapDensity(omega_radps, spectrum.hs_m, spectrum.tp_s, EffectiveGamma(spectrum));
    case SpectrumKind::kPiersonMoskowitz:
      return PiersonMoskowitzDensity(omega_radps, spectrum.hs_m, spectrum.tp_s);
    case SpectrumKind::kTable: {
      const std::vector<double>& w = spectrum.omega_radps;
      const std::vector<double>& s = spectrum.density_m2s;
      if (w.size() < 2 || s.size() != w.size()) return 0.0;
      if (!(omega_radps >= w.front() && omega_radps <= w.back())) return 0.0;
      // Binary search for the segment [w[i], w[i+1]] holding omega.
      std::size_t lo = 0;
      std::size_t hi = w.size() - 1;
      while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        if (w[mid] <= omega_radps) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      const double f = (omega_radps - w[lo]) / (w[hi] - w[lo]);
      return s[lo] + f * (s[hi] - s[lo]);
    }
  }
  return 0.0;
}

double SpectralMoment(const WaveSpectrum& spectrum, int n, double omega_lo_radps,
                      double omega_hi_radps) {
  if (!(omega_hi_radps > omega_lo_radps)) return 0.0;
  if (spectrum.kind == SpectrumKind::kTable) {
    return TableMoment(spectrum, n, omega_lo_radps, omega_hi_radps);
  }
  const auto f = [&](double w) { return DetPowInt(w, n) * SpectralDensity(spectrum, w); };
  const double wp = PeakFrequency(spectrum.tp_s);
  // Panels: the peak region [0.5 wp, 3 wp] finely, the tails more coarsely; node at wp.
  const double edges[] = {0.0, 0.5 * wp, wp, 3.0 * wp, 20.0 * wp, kInf};
  const int panels[] = {2000, 20000, 40000, 40000, 20000};
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double a = std::fmax(edges[i], omega_lo_radps);
    const double b = std::fmin(edges[i + 1], omega_hi_radps);
    if (!(b > a)) continue;
    if (std::isinf(b)) return kInf;
    sum += Simpson(f, a, b, panels[i]);
  }
  return sum;
}

// Beyond W = 200 wp the spectrum is A_g 5/16 Hs^2 wp^4 w^-5 to 1e-9 (the exponential and the
// peak factor are 1), so int_W^inf w^n S dw = A_g 5/16 Hs^2 wp^4 W^(n-4) / (4 - n).
double SpectralMoment(const WaveSpectrum& spectrum, int n) {
  if (spectrum.kind == SpectrumKind::kTable) {
    if (spectrum.omega_radps.empty()) return 0.0;
    return TableMoment(spectrum, n, spectrum.omega_radps.front(), spectrum.omega_radps.back());
  }
  if (n >= 4) return kInf;
  const double wp = PeakFrequency(spectrum.tp_s);
  const double w_tail = 200.0 * wp;
  const double a_gamma = 1.0 - 0.287 * DetLog(EffectiveGamma(spectrum));
  const double tail = a_gamma * 5.0 / 16.0 * spectrum.hs_m * spectrum.hs_m * DetPowInt(wp, 4) *
                      DetPowInt(w_tail, n - 4) / (4 - n);
  return SpectralMoment(spectrum, n, 0.0, w_tail) + tail;
}

FrequencyRange DefaultFrequencyRange(const WaveSpectrum& spectrum) noexcept {
  if (spectrum.kind == SpectrumKind::kTable) {
    if (spectrum.omega_radps.empty()) return {};
    return {spectrum.omega_radps.front(), spectrum.omega_radps.back()};
  }
  const double wp = PeakFrequency(spectrum.tp_s);
  return {0.5 * wp, 8.0 * wp};
}

double SpectralTz(const WaveSpectrum& spectrum) {
  return kTwoPi * std::sqrt(SpectralMoment(spectrum, 0) / SpectralMoment(spectrum, 2));
}

std::string ValidateSpectrum(const WaveSpectrum& spectrum) {
  std::ostringstream err;
  if (spectrum.kind == SpectrumKind::kTable) {
    const std::vector<double>& w = spectrum.omega_radps;
    const std::vector<double>& s = spectrum.density_m2s;
    if (w.size() < 2) err << "spectrum table: needs at least two frequencies; ";
    if (s.size() != w.size()) err << "spectrum table: as many densities as frequencies needed; ";
    bool positive = false;
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (!std::isfinite(w[i]) || w[i] < 0.0) {
        err << "spectrum table: frequency " << i << " must be finite and >= 0; ";
      }
      if (i > 0 && !(w[i] > w[i - 1])) {
        err << "spectrum table: frequencies must be strictly ascending (at " << i << "); ";
      }
      if (i < s.size()) {
        if (!std::isfinite(s[i]) || s[i] < 0.0) {
          err << "spectrum table: density " << i << " must be finite and >= 0; ";
        }
        positive = positive || s[i] > 0.0;
      }
    }
    if (!positive && !s.empty()) err << "spectrum table: all densities are zero; ";
    return err.str();
  }
  if (!(spectrum.hs_m > 0.0) || !std::isfinite(spectrum.hs_m)) {
    err << "spectrum: Hs must be positive; ";
  }
  if (!(spectrum.tp_s > 0.0) || !std::isfinite(spectrum.tp_s)) {
    err << "spectrum: Tp must be positive; ";
  }
  if (spectrum.kind == SpectrumKind::kJonswap && spectrum.gamma != 0.0 &&
      !(spectrum.gamma >= 1.0 && spectrum.gamma <= 20.0)) {
    err << "spectrum: JONSWAP gamma must be in [1, 20] (or 0 for the default rule); ";
  }
  return err.str();
}

}  // namespace liftsim
