#include "liftsim/rt_core/waves/dispersion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "liftsim/rt_core/waves/det_math.h"

namespace liftsim {

double DeepWaterWaveNumber(double omega_radps, double gravity_mps2) noexcept {
  return omega_radps * omega_radps / gravity_mps2;
}

// x tanh x = y, x = k h, y = omega^2 h / g.
double WaveNumber(double omega_radps, double water_depth_m, double gravity_mps2) noexcept {
  if (!(gravity_mps2 > 0.0) || !(water_depth_m > 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (!(omega_radps > 0.0)) return 0.0;
  const double k_deep = DeepWaterWaveNumber(omega_radps, gravity_mps2);
  if (std::isinf(water_depth_m)) return k_deep;
  const double h = water_depth_m;
  const double y = k_deep * h;
  if (y >= 20.0) return k_deep;
  double lo = std::max(y, std::sqrt(y));
  double hi = 0.5 * (y + std::sqrt(y * y + 4.0 * y));
  double x = y / std::sqrt(DetTanh(y));
  x = std::clamp(x, lo, hi);
  for (int it = 0; it < 60; ++it) {
    const double t = DetTanh(x);
    const double f = x * t - y;
    if (f == 0.0) break;
    if (f > 0.0) {
      hi = std::min(hi, x);
    } else {
      lo = std::max(lo, x);
    }
    const double df = t + x * (1.0 - t * t);
    double next = x - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // outside the bracket: bisect
    const double step = next - x;
    x = next;
    if (std::fabs(step) <= 4.0 * std::numeric_limits<double>::epsilon() * x) break;
  }
  return x / h;
}

double DispersionFrequency(double k_radpm, double water_depth_m, double gravity_mps2) noexcept {
  if (!(k_radpm > 0.0)) return 0.0;
  const double kh = k_radpm * water_depth_m;
  const double t = std::isinf(water_depth_m) || kh >= 20.0 ? 1.0 : DetTanh(kh);
  return std::sqrt(gravity_mps2 * k_radpm * t);
}

}  // namespace liftsim
