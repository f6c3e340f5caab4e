#include "liftsim/rt_core/waves/det_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "liftsim/rt_core/waves/prng.h"

namespace liftsim {
namespace {

// Distance in units in the last place between two finite doubles of the same sign, measured at
// the reference value's magnitude.
double Ulps(double value, double reference) {
  if (value == reference) return 0.0;
  const double ulp = std::nextafter(std::fabs(reference), std::numeric_limits<double>::infinity()) -
                     std::fabs(reference);
  return std::fabs(value - reference) / ulp;
}

TEST(DetMath, ExpMatchesLibmWithinTwoUlp) {
  Xoshiro256StarStar rng(1);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = -700.0 + 1400.0 * UnitIntervalFromBits(rng.Next());
    worst = std::fmax(worst, Ulps(DetExp(x), std::exp(x)));
  }
  for (int i = 0; i < 200000; ++i) {
    const double x = -2.0 + 4.0 * UnitIntervalFromBits(rng.Next());
    worst = std::fmax(worst, Ulps(DetExp(x), std::exp(x)));
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(DetExp(0.0), 1.0);
  EXPECT_EQ(DetExp(-800.0), 0.0);
  EXPECT_TRUE(std::isinf(DetExp(710.0)));
  EXPECT_TRUE(std::isnan(DetExp(std::numeric_limits<double>::quiet_NaN())));
}

TEST(DetMath, Expm1AccurateNearZero) {
  Xoshiro256StarStar rng(2);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = -3.0 + 6.0 * UnitIntervalFromBits(rng.Next());
    worst = std::fmax(worst, Ulps(DetExpm1(x), std::expm1(x)));
  }
  EXPECT_LE(worst, 3.0);
  EXPECT_EQ(DetExpm1(1e-300), 1e-300);
  EXPECT_NEAR(DetExpm1(1e-10), 1.00000000005e-10, 1e-25);
}

TEST(DetMath, LogMatchesLibmWithinTwoUlp) {
  Xoshiro256StarStar rng(3);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = std::ldexp(0.5 + UnitIntervalFromBits(rng.Next()), (i % 200) - 100);
    worst = std::fmax(worst, Ulps(DetLog(x), std::log(x)));
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(DetLog(1.0), 0.0);
  EXPECT_TRUE(std::isinf(DetLog(0.0)));
  EXPECT_TRUE(std::isnan(DetLog(-1.0)));
  EXPECT_NEAR(DetLog(4.9e-324), std::log(4.9e-324), 1e-12);  // subnormal input
}

TEST(DetMath, SinCosMatchLibmWithinTwoUlp) {
  Xoshiro256StarStar rng(4);
  double worst_abs = 0.0;
  // Near multiples of pi/2 the result is small, so measure the absolute error in ulps of 1 (the
  // error of the argument reduction is absolute), and in ulps of the value elsewhere.
  double worst_rel = 0.0;
  for (int i = 0; i < 400000; ++i) {
    const double span = (i % 4 == 0) ? 1e6 : ((i % 4 == 1) ? 1e3 : 10.0);
    const double x = span * (2.0 * UnitIntervalFromBits(rng.Next()) - 1.0);
    double s = 0.0;
    double c = 0.0;
    DetSinCos(x, &s, &c);
    const double rs = std::sin(x);
    const double rc = std::cos(x);
    worst_abs = std::fmax(worst_abs, std::fabs(s - rs) / 0x1p-53);
    worst_abs = std::fmax(worst_abs, std::fabs(c - rc) / 0x1p-53);
    if (std::fabs(rs) > 0.1) worst_rel = std::fmax(worst_rel, Ulps(s, rs));
    if (std::fabs(rc) > 0.1) worst_rel = std::fmax(worst_rel, Ulps(c, rc));
  }
  EXPECT_LE(worst_rel, 2.0);
  EXPECT_LE(worst_abs, 2.0);
  EXPECT_EQ(DetSin(0.0), 0.0);
  EXPECT_EQ(DetCos(0.0), 1.0);
  EXPECT_NEAR(DetSin(kPi), 1.2246467991473532e-16, 1e-30);
  EXPECT_EQ(DetSin(-0.5), -DetSin(0.5));
}

TEST(DetMath, TanhPowLogGamma) {
  for (double x : {1e-8, 1e-3, 0.1, 0.5, 1.0, 3.0, 10.0, 19.0, 25.0}) {
    EXPECT_LE(Ulps(DetTanh(x), std::tanh(x)), 3.0) << x;
    EXPECT_EQ(DetTanh(-x), -DetTanh(x));
  }
  EXPECT_NEAR(DetPow(2.0, 0.5), std::sqrt(2.0), 4e-16);
  EXPECT_NEAR(DetPow(1.9323, 0.7), std::pow(1.9323, 0.7), 1e-15);
  EXPECT_EQ(DetPowInt(3.0, 4), 81.0);
  EXPECT_EQ(DetPowInt(2.0, -3), 0.125);
  for (double x : {0.5, 1.0, 1.5, 2.5, 7.25, 15.0, 40.0, 170.5}) {
    EXPECT_NEAR(DetLogGamma(x), std::lgamma(x), 1e-13 * std::fmax(1.0, std::fabs(std::lgamma(x))))
        << x;
  }
}

}  // namespace
}  // namespace liftsim
