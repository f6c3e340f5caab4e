#include "liftsim/rt_core/radiation/retardation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic_radiation.h"

namespace liftsim {
namespace {

using testing::AnalyticKernel;
using testing::Grid;
using testing::HeaveKernel;

struct Series {
  std::vector<double> omega;
  std::vector<double> a;
  std::vector<double> b;
};

Series AnalyticSeries(const AnalyticKernel& k, double a_inf, double w_hi, double dw) {
  Series s;
  s.omega = Grid(dw, w_hi, dw);
  for (double w : s.omega) {
    s.b.push_back(k.K(w).real());
    s.a.push_back(a_inf + k.K(w).imag() / w);
  }
  return s;
}

RetardationOptions AnalyticTail() {
  // The analytic kernels decay as B ~ w^-2 (relative degree one).
  RetardationOptions o;
  o.tail.exponent = 2.0;
  o.tail.end_factor = 200.0;
  return o;
}

TEST(Retardation, CosineTransformOfAnalyticDampingMatchesImpulseResponse) {
  const AnalyticKernel k = HeaveKernel();
  const Series s = AnalyticSeries(k, 0.0, 8.0, 0.02);
  const double k0 = k.Impulse(0.0);
  double max_err = 0.0;
  for (double t = 0.0; t <= 30.0; t += 0.05) {
    const double kt = RetardationAt(s.omega, s.b, t, AnalyticTail());
    max_err = std::max(max_err, std::abs(kt - k.Impulse(t)));
  }
  EXPECT_LT(max_err, 2e-3 * k0) << "max |K - K_exact| = " << max_err << ", K(0) = " << k0;
}

TEST(Retardation, TailMattersAtSmallTimes) {
  const AnalyticKernel k = HeaveKernel();
  const Series s = AnalyticSeries(k, 0.0, 4.0, 0.02);
  RetardationOptions none;
  none.tail.enabled = false;
  const double k0 = k.Impulse(0.0);
  const double err_tail = std::abs(RetardationAt(s.omega, s.b, 0.0, AnalyticTail()) - k0);
  const double err_none = std::abs(RetardationAt(s.omega, s.b, 0.0, none) - k0);
  EXPECT_LT(err_tail, 0.2 * err_none);
}

TEST(Retardation, SegmentRuleIsExactForPiecewiseLinearDamping) {
  // B = w on [0, 1], then zero: K(t) = (2/pi) (cos t + t sin t - 1) / t^2.
  const std::vector<double> omega = {0.25, 0.5, 0.75, 1.0, 1.0 + 1e-12};
  const std::vector<double> b = {0.25, 0.5, 0.75, 1.0, 0.0};
  RetardationOptions none;
  none.tail.enabled = false;
  for (double t : {0.0, 1e-4, 0.3, 2.0, 17.0, 250.0}) {
    // (cos t + t sin t - 1) / t^2 = 1/2 - t^2/8 + ... (series where the closed form cancels).
    const double exact =
        t < 1e-2 ? 2.0 / std::numbers::pi * (0.5 - t * t / 8.0)
                 : 2.0 / std::numbers::pi * (std::cos(t) + t * std::sin(t) - 1.0) / (t * t);
    EXPECT_NEAR(RetardationAt(omega, b, t, none), exact, 1e-9) << "t = " << t;
  }
}

TEST(Retardation, TransformsOfImpulseResponseGiveFrequencyResponse) {
  const AnalyticKernel k = HeaveKernel();
  const double dt = 0.01;
  std::vector<double> samples;
  for (int m = 0; m * dt <= 60.0; ++m)
    samples.push_back(k.Impulse(m * dt));
  for (double w : {0.3, 0.8, 1.5, 3.0}) {
    const std::complex<double> kw = k.K(w);
    // K(iw) = int K cos - i int K sin.
    EXPECT_NEAR(CosineTransform(samples, dt, w), kw.real(), 1e-4 * std::abs(kw)) << w;
    EXPECT_NEAR(-SineTransform(samples, dt, w), kw.imag(), 1e-4 * std::abs(kw)) << w;
  }
}

TEST(Retardation, FrequencyResponseFromAddedMassAndDamping) {
  const AnalyticKernel k = HeaveKernel();
  const Series s = AnalyticSeries(k, 3.0e6, 5.0, 0.05);
  const PairSeries p{s.omega, s.a, s.b};
  const auto kw = RadiationFrequencyResponse(p, 3.0e6);
  for (std::size_t m = 0; m < kw.size(); ++m) {
    EXPECT_NEAR(std::abs(kw[m] - k.K(s.omega[m])), 0.0, 1e-9 * std::abs(k.K(s.omega[m])));
  }
}

TEST(Retardation, OgilvieRecoversInfiniteFrequencyAddedMass) {
  const AnalyticKernel k = HeaveKernel();
  const double a_inf = 3.0e6;
  // A realistic database range: 0.05 .. 5 rad/s, step 0.05 (as the ITI barge).
  const Series s = AnalyticSeries(k, a_inf, 5.0, 0.05);
  OgilvieOptions o;
  o.retardation.tail.exponent = 2.0;
  o.retardation.tail.end_factor = 200.0;
  const OgilvieEstimate e = EstimateAddedMassInfinite({s.omega, s.a, s.b}, o);
  // The A(w) - A_inf variation is about 2.5e6 over the band.
  EXPECT_NEAR(e.a_inf, a_inf, 2e-3 * a_inf) << "spread " << e.rms_spread;
  EXPECT_EQ(e.frequencies_used, static_cast<int>(s.omega.size()));
  EXPECT_LT(e.rms_spread, 1e-2 * a_inf);
}

TEST(Retardation, ExtractPairSkipsZeroFrequency) {
  HydroDatabase db;
  db.omega_radps = {0.0, 0.5, 1.0};
  db.added_mass.assign(3, Mat6::Identity());
  db.damping.assign(3, 2.0 * Mat6::Identity());
  const PairSeries p = ExtractPair(db, 2, 2);
  ASSERT_EQ(p.omega.size(), 2u);
  EXPECT_EQ(p.omega[0], 0.5);
  EXPECT_EQ(p.a[1], 1.0);
  EXPECT_EQ(p.b[1], 2.0);
}

}  // namespace
}  // namespace liftsim
