#include "liftsim/rt_core/radiation/retardation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace liftsim {
namespace {

// sin(x)/x and (sin x - x cos x)/x^2, with their series near 0.
double Sinc(double x) {
  if (std::abs(x) < 1e-2) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
  }
  return std::sin(x) / x;
}

double G(double x) {
  if (std::abs(x) < 1e-2) {
    const double x2 = x * x;
    return x / 3.0 - x * x2 / 30.0 + x * x2 * x2 / 840.0;
  }
  return (std::sin(x) - x * std::cos(x)) / (x * x);
}

// Exact integrals over [a, b] of f(x) cos(t x) and f(x) sin(t x), f linear from fa to fb.
struct CosSin {
  double c = 0.0;
  double s = 0.0;
};

CosSin SegmentIntegral(double a, double b, double fa, double fb, double t) {
  const double d = 0.5 * (b - a);
  if (d <= 0.0) return {};
  const double m = 0.5 * (a + b);
  const double mean = 0.5 * (fa + fb);
  const double slope = (fb - fa) / (b - a);
  const double x = t * d;
  const double sinc = Sinc(x);
  const double g = G(x);
  const double cm = std::cos(t * m);
  const double sm = std::sin(t * m);
  return {2.0 * d * (mean * cm * sinc - slope * d * sm * g),
          2.0 * d * (mean * sm * sinc + slope * d * cm * g)};
}

}  // namespace

PairSeries ExtractPair(const HydroDatabase& db, int i, int j) {
  PairSeries out;
  const std::size_t n = db.omega_radps.size();
  out.omega.reserve(n);
  out.a.reserve(n);
  out.b.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!(db.omega_radps[k] > 0.0) || !std::isfinite(db.omega_radps[k])) continue;
    out.omega.push_back(db.omega_radps[k]);
    out.a.push_back(k < db.added_mass.size() ? db.added_mass[k](i, j) : 0.0);
    out.b.push_back(k < db.damping.size() ? db.damping[k](i, j) : 0.0);
  }
  return out;
}

double RetardationAt(const std::vector<double>& omega, const std::vector<double>& b, double t_s,
                     const RetardationOptions& options) {
  const std::size_t n = std::min(omega.size(), b.size());
  if (n == 0) return 0.0;
  double sum = 0.0;
  // B(0) = 0 below the first tabulated frequency.
  if (omega[0] > 0.0) sum += SegmentIntegral(0.0, omega[0], 0.0, b[0], t_s).c;
  for (std::size_t k = 1; k < n; ++k) {
    sum += SegmentIntegral(omega[k - 1], omega[k], b[k - 1], b[k], t_s).c;
  }
  const DampingTail& tail = options.tail;
  if (tail.enabled && tail.end_factor > 1.0 && b[n - 1] != 0.0) {
    const double wn = omega[n - 1];
    const double w_end = tail.end_factor * wn;
    constexpr double kRatio = 1.02;  // geometric nodes: linear interpolation error ~ 6e-4
    double w0 = wn;
    double f0 = b[n - 1];
    while (w0 < w_end) {
      const double w1 = std::min(w0 * kRatio, w_end);
      const double f1 = b[n - 1] * std::pow(wn / w1, tail.exponent);
      sum += SegmentIntegral(w0, w1, f0, f1, t_s).c;
      w0 = w1;
      f0 = f1;
    }
  }
  return 2.0 / std::numbers::pi * sum;
}

std::vector<double> RetardationSamples(const std::vector<double>& omega,
                                       const std::vector<double>& b, double dt_s, int count,
                                       const RetardationOptions& options) {
  std::vector<double> k(static_cast<std::size_t>(std::max(count, 0)));
  for (int m = 0; m < count; ++m) {
    k[static_cast<std::size_t>(m)] = RetardationAt(omega, b, m * dt_s, options);
  }
  return k;
}

double SineTransform(const std::vector<double>& k, double dt_s, double omega) {
  double sum = 0.0;
  for (std::size_t m = 1; m < k.size(); ++m) {
    sum += SegmentIntegral((m - 1) * dt_s, m * dt_s, k[m - 1], k[m], omega).s;
  }
  return sum;
}

double CosineTransform(const std::vector<double>& k, double dt_s, double omega) {
  double sum = 0.0;
  for (std::size_t m = 1; m < k.size(); ++m) {
    sum += SegmentIntegral((m - 1) * dt_s, m * dt_s, k[m - 1], k[m], omega).c;
  }
  return sum;
}

std::vector<std::complex<double>> RadiationFrequencyResponse(const PairSeries& series,
                                                             double a_inf) {
  std::vector<std::complex<double>> out(series.omega.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k] = {series.b[k], series.omega[k] * (series.a[k] - a_inf)};
  }
  return out;
}

OgilvieEstimate EstimateAddedMassInfinite(const PairSeries& series, const OgilvieOptions& options) {
  OgilvieEstimate out;
  const int count = std::max(2, static_cast<int>(std::ceil(options.memory_s / options.dt_s)) + 1);
  const std::vector<double> k =
      RetardationSamples(series.omega, series.b, options.dt_s, count, options.retardation);
  // Minimise sum_k (w_k A_k + S_k - w_k a_inf)^2.
  double num = 0.0;
  double den = 0.0;
  std::vector<double> estimates;
  for (std::size_t m = 0; m < series.omega.size(); ++m) {
    const double w = series.omega[m];
    if (w < options.omega_min_radps || w > options.omega_max_radps) continue;
    const double s = SineTransform(k, options.dt_s, w);
    num += w * (w * series.a[m] + s);
    den += w * w;
    estimates.push_back(series.a[m] + s / w);
  }
  if (den <= 0.0) return out;
  out.a_inf = num / den;
  double sq = 0.0;
  for (double e : estimates)
    sq += (e - out.a_inf) * (e - out.a_inf);
  out.frequencies_used = static_cast<int>(estimates.size());
  out.rms_spread = std::sqrt(sq / static_cast<double>(estimates.size()));
  return out;
}

}  // namespace liftsim
