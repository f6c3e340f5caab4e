#include "liftsim/rt_core/waves/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

#include "liftsim/rt_core/waves/det_math.h"

namespace liftsim {
namespace {

// REFERENCE.md section 2: Hs 2.5 m, Tp 7 s -> gamma = 1.9323, m0 = 0.3897 m^2.
TEST(Spectrum, JonswapReferenceCheckValues) {
  const WaveSpectrum s = JonswapSpectrum(2.5, 7.0);
  EXPECT_NEAR(EffectiveGamma(s), 1.9323, 5e-5);
  EXPECT_NEAR(SpectralMoment(s, 0), 0.3897, 5e-5);
  EXPECT_EQ(ValidateSpectrum(s), "");
}

TEST(Spectrum, DefaultGammaRule) {
  EXPECT_EQ(JonswapDefaultGamma(4.0, 7.0), 5.0);  // Tp / sqrt(Hs) = 3.5
  EXPECT_EQ(JonswapDefaultGamma(4.0, 7.2), 5.0);  // 3.6 exactly: still 5
  EXPECT_NEAR(JonswapDefaultGamma(4.0, 8.0), std::exp(5.75 - 1.15 * 4.0), 1e-14);  // 4.0
  EXPECT_EQ(JonswapDefaultGamma(1.0, 5.0), 1.0);                                   // 5.0
  EXPECT_EQ(JonswapDefaultGamma(1.0, 12.0), 1.0);
  EXPECT_EQ(EffectiveGamma(JonswapSpectrum(2.5, 7.0, 3.3)), 3.3);
  EXPECT_EQ(EffectiveGamma(PiersonMoskowitzSpectrum(2.5, 7.0)), 1.0);
}

// Pierson-Moskowitz closed forms: with c = 5/4 wp^4,
// m_n = 5/16 Hs^2 wp^4 Gamma((4 - n) / 4) / (4 c^((4 - n)/4)), so m0 = Hs^2 / 16.
TEST(Spectrum, PiersonMoskowitzMomentsMatchClosedForms) {
  const double hs = 3.0;
  const double tp = 9.0;
  const double wp = kTwoPi / tp;
  const WaveSpectrum s = PiersonMoskowitzSpectrum(hs, tp);
  const double c = 1.25 * std::pow(wp, 4);
  for (int n = 0; n <= 3; ++n) {
    const double p = (4.0 - n) / 4.0;
    const double expected =
        5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::tgamma(p) / (4.0 * std::pow(c, p));
    EXPECT_NEAR(SpectralMoment(s, n), expected, 2e-7 * expected) << "n = " << n;
  }
  EXPECT_NEAR(SpectralMoment(s, 0), hs * hs / 16.0, 1e-7);
  EXPECT_TRUE(std::isinf(SpectralMoment(s, 4)));
  // JONSWAP with gamma = 1 is Pierson-Moskowitz.
  EXPECT_DOUBLE_EQ(JonswapDensity(0.8, hs, tp, 1.0), PiersonMoskowitzDensity(0.8, hs, tp));
}

TEST(Spectrum, JonswapPeaksAtTheGivenPeriodAndIsEnhanced) {
  const double hs = 2.0;
  const double tp = 8.0;
  const double wp = kTwoPi / tp;
  const double peak = JonswapDensity(wp, hs, tp, 3.3);
  EXPECT_GT(peak, JonswapDensity(wp * 0.99, hs, tp, 3.3));
  EXPECT_GT(peak, JonswapDensity(wp * 1.01, hs, tp, 3.3));
  // At wp the peak factor is gamma itself.
  EXPECT_NEAR(peak / PiersonMoskowitzDensity(wp, hs, tp), (1.0 - 0.287 * std::log(3.3)) * 3.3,
              1e-13);
  // Far from the peak only A_gamma remains.
  EXPECT_NEAR(JonswapDensity(3.0 * wp, hs, tp, 3.3) / PiersonMoskowitzDensity(3.0 * wp, hs, tp),
              1.0 - 0.287 * std::log(3.3), 1e-12);
}

TEST(Spectrum, TableInterpolatesLinearlyAndIntegratesExactly) {
  const WaveSpectrum s = TableSpectrum({0.2, 0.6, 1.0, 2.0}, {0.0, 2.0, 1.0, 0.0});
  EXPECT_EQ(ValidateSpectrum(s), "");
  EXPECT_DOUBLE_EQ(SpectralDensity(s, 0.4), 1.0);
  EXPECT_DOUBLE_EQ(SpectralDensity(s, 1.5), 0.5);
  EXPECT_EQ(SpectralDensity(s, 0.1), 0.0);
  EXPECT_EQ(SpectralDensity(s, 2.1), 0.0);
  // m0: triangles and trapezoid: 0.4 * 2 / 2 + 0.4 * 1.5 + 1.0 * 1 / 2 = 1.5.
  EXPECT_NEAR(SpectralMoment(s, 0), 1.5, 1e-14);
  // m1 by a fine midpoint rule.
  double m1 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double w = 0.2 + (i + 0.5) * 1.8 / n;
    m1 += w * SpectralDensity(s, w) * 1.8 / n;
  }
  EXPECT_NEAR(SpectralMoment(s, 1), m1, 1e-9);
  // Partial range clips segments.
  EXPECT_NEAR(SpectralMoment(s, 0, 0.4, 0.6), 0.5 * (1.0 + 2.0) * 0.2, 1e-14);
}

TEST(Spectrum, ParametricMomentsOverARangeAreConsistent) {
  const WaveSpectrum s = JonswapSpectrum(2.5, 7.0);
  const FrequencyRange r = DefaultFrequencyRange(s);
  EXPECT_NEAR(r.lo_radps, 0.5 * kTwoPi / 7.0, 1e-15);
  EXPECT_NEAR(r.hi_radps, 8.0 * kTwoPi / 7.0, 1e-15);
  const double full = SpectralMoment(s, 0);
  const double part = SpectralMoment(s, 0, r.lo_radps, r.hi_radps);
  EXPECT_LT(part, full);
  EXPECT_GT(part, 0.9997 * full);
  const double m2_part = SpectralMoment(s, 2, r.lo_radps, r.hi_radps);
  EXPECT_GT(m2_part, 0.98 * SpectralMoment(s, 2));
  // Tz of JONSWAP Hs 2.5 Tp 7 (independent numerical integration: 5.2111 s).
  EXPECT_NEAR(SpectralTz(s), 5.2111, 2e-4);
}

TEST(Spectrum, ValidationNamesTheProblem) {
  EXPECT_NE(ValidateSpectrum(JonswapSpectrum(0.0, 7.0)).find("Hs"), std::string::npos);
  EXPECT_NE(ValidateSpectrum(JonswapSpectrum(2.0, -1.0)).find("Tp"), std::string::npos);
  EXPECT_NE(ValidateSpectrum(JonswapSpectrum(2.0, 7.0, 0.5)).find("gamma"), std::string::npos);
  EXPECT_NE(ValidateSpectrum(TableSpectrum({1.0}, {1.0})).find("two"), std::string::npos);
  EXPECT_NE(ValidateSpectrum(TableSpectrum({1.0, 0.5}, {1.0, 1.0})).find("ascending"),
            std::string::npos);
  EXPECT_NE(ValidateSpectrum(TableSpectrum({0.5, 1.0}, {1.0, -1.0})).find("density"),
            std::string::npos);
  EXPECT_NE(ValidateSpectrum(TableSpectrum({0.5, 1.0}, {0.0, 0.0})).find("zero"),
            std::string::npos);
}

}  // namespace
}  // namespace liftsim
