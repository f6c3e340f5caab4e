#include "liftsim/rt_core/waves/spreading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "liftsim/rt_core/waves/det_math.h"

namespace liftsim {
namespace {

// Simpson over [a, b] with n (even) panels.
template <typename F>
double Integrate(const F& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i)
    sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

TEST(Spreading, Cos2sIntegratesToOne) {
  for (double s : {1.0, 2.0, 5.0, 15.5, 75.0}) {
    const DirectionalSpreading d = Cos2sSpreading(0.3, s, 1);
    const double integral =
        Integrate([&](double b) { return SpreadingDensity(d, b); }, 0.3 - kPi, 0.3 + kPi, 20000);
    EXPECT_NEAR(integral, 1.0, 1e-10) << "s = " << s;
    // Analytic constant Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) from libm, as a second source.
    EXPECT_NEAR(SpreadingNormalisation(SpreadingKind::kCos2s, s),
                std::tgamma(s + 1.0) / (2.0 * std::sqrt(kPi) * std::tgamma(s + 0.5)), 1e-12);
  }
}

TEST(Spreading, CosNIntegratesToOne) {
  for (double n : {2.0, 4.0, 7.3, 20.0}) {
    const DirectionalSpreading d = CosNSpreading(-1.0, n, 1);
    const double integral = Integrate([&](double b) { return SpreadingDensity(d, b); },
                                      -1.0 - 0.5 * kPi, -1.0 + 0.5 * kPi, 20000);
    EXPECT_NEAR(integral, 1.0, 1e-9) << "n = " << n;
    EXPECT_EQ(SpreadingDensity(d, -1.0 + 0.6 * kPi), 0.0);  // outside |theta| <= pi/2
  }
  // cos^2: C = 2 / pi.
  EXPECT_NEAR(SpreadingNormalisation(SpreadingKind::kCosN, 2.0), 2.0 / kPi, 1e-14);
}

TEST(Spreading, DensityIsPeriodicAndSymmetric) {
  const DirectionalSpreading d = Cos2sSpreading(kPi, 4.0, 1);
  EXPECT_NEAR(SpreadingDensity(d, kPi + 0.4), SpreadingDensity(d, kPi - 0.4), 1e-14);
  EXPECT_NEAR(SpreadingDensity(d, -kPi + 0.4), SpreadingDensity(d, kPi + 0.4), 1e-14);
  EXPECT_NEAR(SpreadingDensity(d, 0.0), 0.0, 1e-14);  // opposite to the mean: cos(pi/2) = 0
}

TEST(Spreading, DiscreteWeightsSumToOneAndMatchBinIntegrals) {
  const DirectionalSpreading d = CosNSpreading(0.5, 4.0, 9);
  std::vector<DirectionBin> bins;
  ASSERT_EQ(DiscretiseSpreading(d, &bins), "");
  ASSERT_EQ(bins.size(), 9u);
  double sum = 0.0;
  const double width = kPi / 9.0;
  for (const DirectionBin& b : bins) {
    sum += b.weight;
    const double expected =
        Integrate([&](double x) { return SpreadingDensity(d, x); }, b.direction_rad - 0.5 * width,
                  b.direction_rad + 0.5 * width, 2000);
    EXPECT_NEAR(b.weight, expected, 1e-9);
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
  EXPECT_NEAR(bins[4].direction_rad, 0.5, 1e-15);  // odd count: centre bin on the mean
  EXPECT_NEAR(bins[3].weight, bins[5].weight, 1e-14);
}

TEST(Spreading, NarrowSpreadingDropsEmptyBinsAndRenormalises) {
  // cos-2s with s = 40 over the full circle: the back half carries nothing.
  const DirectionalSpreading d = Cos2sSpreading(0.0, 40.0, 15);
  std::vector<DirectionBin> bins;
  ASSERT_EQ(DiscretiseSpreading(d, &bins), "");
  EXPECT_LT(bins.size(), 15u);
  double sum = 0.0;
  for (const DirectionBin& b : bins) {
    sum += b.weight;
    EXPECT_LT(std::fabs(b.direction_rad), 0.5 * kPi);
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
}

TEST(Spreading, LongCrestedIsOneDirection) {
  std::vector<DirectionBin> bins;
  ASSERT_EQ(DiscretiseSpreading(LongCrested(1.2), &bins), "");
  ASSERT_EQ(bins.size(), 1u);
  EXPECT_EQ(bins[0].direction_rad, 1.2);
  EXPECT_EQ(bins[0].weight, 1.0);
}

TEST(Spreading, ValidationNamesTheProblem) {
  std::vector<DirectionBin> bins;
  EXPECT_NE(DiscretiseSpreading(Cos2sSpreading(0.0, -1.0, 5), &bins).find("exponent"),
            std::string::npos);
  EXPECT_NE(DiscretiseSpreading(CosNSpreading(0.0, 2.0, 0), &bins).find("direction"),
            std::string::npos);
  DirectionalSpreading wide = CosNSpreading(0.0, 2.0, 5);
  wide.half_width_rad = 2.0;
  EXPECT_NE(DiscretiseSpreading(wide, &bins).find("half width"), std::string::npos);
}

}  // namespace
}  // namespace liftsim
