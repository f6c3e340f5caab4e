#include "liftsim/rt_core/waves/dispersion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "liftsim/rt_core/waves/det_math.h"

namespace liftsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// REFERENCE.md section 2: T 10 s, h 20 m -> k = 0.051826 1/m. The value is for g = 9.81 m/s^2
// (with standard gravity 9.80665 the root is 0.051837).
TEST(Dispersion, ReferenceCheckValue) {
  const double k = WaveNumber(kTwoPi / 10.0, 20.0, 9.81);
  EXPECT_NEAR(k, 0.051826, 5e-7);
  EXPECT_NEAR(WaveNumber(kTwoPi / 10.0, 20.0, 9.80665), 0.0518373, 5e-7);
}

TEST(Dispersion, ResidualAtMachinePrecisionOverAWideSweep) {
  const double g = 9.80665;
  for (double h : {0.1, 1.0, 5.0, 20.0, 100.0, 1000.0, 5000.0}) {
    for (double omega = 0.01; omega < 20.0; omega *= 1.13) {
      const double k = WaveNumber(omega, h, g);
      ASSERT_GT(k, 0.0);
      const double residual = g * k * std::tanh(k * h) - omega * omega;
      EXPECT_LE(std::fabs(residual), 1e-14 * omega * omega) << "h " << h << " omega " << omega;
    }
  }
}

TEST(Dispersion, DeepWaterLimit) {
  const double g = 9.80665;
  const double omega = 1.2;
  EXPECT_EQ(WaveNumber(omega, kInf, g), omega * omega / g);
  EXPECT_EQ(DeepWaterWaveNumber(omega, g), omega * omega / g);
  // k h = 0.147 * 500 = 73: tanh is 1 in double precision.
  EXPECT_EQ(WaveNumber(omega, 500.0, g), omega * omega / g);
  // k h = 7.3: 1.7e-6 longer than deep water (1 / tanh(7.3) - 1).
  EXPECT_NEAR(WaveNumber(omega, 50.0, g) / (omega * omega / g) - 1.0, 1.0 / std::tanh(7.34) - 1.0,
              1e-7);
  // k h = pi (half a wavelength deep): 0.4 % longer wave number than deep water.
  const double k_deep = omega * omega / g;
  const double k = WaveNumber(omega, kPi / k_deep, g);
  EXPECT_NEAR(k / k_deep, 1.0 / std::tanh(k * kPi / k_deep), 1e-14);
  EXPECT_GT(k, k_deep);
}

// Shallow water: omega = k sqrt(g h) (1 - (k h)^2 / 6 + ...), so k sqrt(g h) / omega - 1 is
// (k h)^2 / 6 to leading order.
TEST(Dispersion, ShallowWaterLimit) {
  const double g = 9.80665;
  const double h = 0.5;
  const double omega = kTwoPi / 60.0;
  const double k = WaveNumber(omega, h, g);
  const double kh = k * h;
  ASSERT_LT(kh, 0.05);
  EXPECT_NEAR(k * std::sqrt(g * h) / omega - 1.0, kh * kh / 6.0, 1e-3 * kh * kh);
}

TEST(Dispersion, InverseAndEdgeCases) {
  const double g = 9.81;
  for (double h : {3.0, 30.0, kInf}) {
    for (double omega : {0.2, 0.7, 2.5}) {
      EXPECT_NEAR(DispersionFrequency(WaveNumber(omega, h, g), h, g), omega, 1e-14 * omega);
    }
  }
  EXPECT_EQ(WaveNumber(0.0, 20.0, g), 0.0);
  EXPECT_TRUE(std::isnan(WaveNumber(1.0, 0.0, g)));
  EXPECT_TRUE(std::isnan(WaveNumber(1.0, 20.0, -1.0)));
  // Monotone in omega.
  double prev = 0.0;
  for (double omega = 0.05; omega < 5.0; omega += 0.05) {
    const double k = WaveNumber(omega, 15.0, g);
    EXPECT_GT(k, prev);
    prev = k;
  }
}

}  // namespace
}  // namespace liftsim
