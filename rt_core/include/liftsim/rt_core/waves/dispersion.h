#pragma once
// Linear dispersion relation of surface gravity waves: omega^2 = g k tanh(k h).

namespace liftsim {

// Above this k h the finite-depth and deep-water forms agree to double precision at the surface
// (coth(20) - 1 = 8.5e-18); the kinematics switch to the deep form (DESIGN: no overflow of cosh).
inline constexpr double kDeepWaterKh = 20.0;

// k = omega^2 / g.
double DeepWaterWaveNumber(double omega_radps, double gravity_mps2) noexcept;

// Solves omega^2 = g k tanh(k h) for k [rad/m]. water_depth_m may be +inf (deep water). In the
// scaled unknown x = k h, with y = omega^2 h / g, it solves x tanh x = y by Newton's method from
// Eckart's approximation x0 = y / sqrt(tanh y), safeguarded by the bracket
// max(y, sqrt(y)) <= x <= (y + sqrt(y^2 + 4 y)) / 2 (from tanh x <= min(1, x) and
// tanh x >= x / (1 + x)); x = y once y >= 20 (tanh = 1 to double precision). Returns 0 for
// omega <= 0 and NaN for a non-positive depth or gravity.
double WaveNumber(double omega_radps, double water_depth_m, double gravity_mps2) noexcept;

// omega = sqrt(g k tanh(k h)) [rad/s] (inverse of WaveNumber).
double DispersionFrequency(double k_radpm, double water_depth_m, double gravity_mps2) noexcept;

}  // namespace liftsim
