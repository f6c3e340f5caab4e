#include "liftsim/rt_core/radiation/rational_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic_radiation.h"

namespace liftsim {
namespace {

using testing::AnalyticKernel;
using testing::Grid;
using testing::HeaveKernel;
using testing::RollKernel;
using Cd = std::complex<double>;

std::vector<Cd> Sample(const AnalyticKernel& k, const std::vector<double>& omega) {
  std::vector<Cd> v;
  for (double w : omega)
    v.push_back(k.K(w));
  return v;
}

// The fitted pair closest to `pole`.
const ModalTerm& Nearest(const RationalModel& m, Cd pole) {
  return *std::min_element(m.terms.begin(), m.terms.end(), [&](const auto& a, const auto& b) {
    return std::abs(Cd(a.re, a.im) - pole) < std::abs(Cd(b.re, b.im) - pole);
  });
}

TEST(RationalFit, SecondOrderRecoversPoleAndResidue) {
  const AnalyticKernel k = RollKernel();
  const std::vector<double> omega = Grid(0.05, 5.0, 0.05);
  const RationalFit fit = FitRationalOrder(omega, Sample(k, omega), 2);
  ASSERT_EQ(fit.model.terms.size(), 1u);
  const ModalTerm& t = fit.model.terms[0];
  const Cd p = k.terms[0].Pole();
  const Cd r = k.terms[0].Residue();
  EXPECT_NEAR(t.re, p.real(), 1e-8 * std::abs(p));
  EXPECT_NEAR(t.im, p.imag(), 1e-8 * std::abs(p));
  EXPECT_NEAR(t.c1, r.real(), 1e-7 * std::abs(r));
  EXPECT_NEAR(t.c2, r.imag(), 1e-7 * std::abs(r));
  EXPECT_LT(fit.error, 1e-9);
  EXPECT_TRUE(fit.stable);
  EXPECT_TRUE(fit.passive);
  EXPECT_LT(fit.k0_relative, 1e-12);
}

TEST(RationalFit, FourthOrderFoundByOrderSelection) {
  const AnalyticKernel k = HeaveKernel();
  const std::vector<double> omega = Grid(0.05, 5.0, 0.05);
  RationalFitOptions o;
  o.target_error = 1e-6;
  const RationalFit fit = FitRational(omega, Sample(k, omega), o);
  EXPECT_EQ(fit.order, 4);
  EXPECT_TRUE(fit.target_met);
  EXPECT_LT(fit.error, 1e-8);
  ASSERT_EQ(fit.model.terms.size(), 2u);
  for (const auto& term : k.terms) {
    const ModalTerm& t = Nearest(fit.model, term.Pole());
    EXPECT_NEAR(std::abs(Cd(t.re, t.im) - term.Pole()), 0.0, 1e-6 * std::abs(term.Pole()));
    EXPECT_NEAR(std::abs(Cd(t.c1, t.c2) - term.Residue()), 0.0, 1e-5 * std::abs(term.Residue()));
  }
  EXPECT_TRUE(fit.passive);
  EXPECT_LT(fit.k0_relative, 1e-12);
}

TEST(RationalFit, LowOrderIsApproximateButStableAndZeroAtOrigin) {
  const AnalyticKernel k = HeaveKernel();
  const std::vector<double> omega = Grid(0.05, 5.0, 0.05);
  const RationalFit fit = FitRationalOrder(omega, Sample(k, omega), 2);
  EXPECT_GT(fit.error, 1e-4);
  EXPECT_LT(fit.error, 0.3);
  EXPECT_TRUE(fit.stable);
  EXPECT_LT(fit.k0_relative, 1e-12);
  // Strictly proper: |K(iw)| -> 0 as w -> inf.
  EXPECT_LT(std::abs(fit.model.Evaluate({0.0, 1e6})), 1e-4 * std::abs(k.K(0.8)));
}

TEST(RationalFit, OddOrderUsesARealPole) {
  // K(s) = s (s + 0.5) / ((s + a)(s^2 + 2 zeta w0 s + w0^2)): a real pole and a pair.
  const double a = 0.7;
  auto kfun = [&](double w) {
    const Cd s(0.0, w);
    return 1e6 * s * (s + 0.5) / ((s + a) * (s * s + 2.0 * 0.3 * 1.2 * s + 1.44));
  };
  const std::vector<double> omega = Grid(0.05, 5.0, 0.05);
  std::vector<Cd> data;
  for (double w : omega)
    data.push_back(kfun(w));
  RationalFitOptions o;
  o.enforce_passivity = false;  // only the structure is tested here
  const RationalFit fit = FitRationalOrder(omega, data, 3, o);
  EXPECT_LT(fit.error, 1e-8);
  ASSERT_EQ(fit.model.terms.size(), 2u);
  bool found_real = false;
  for (const ModalTerm& t : fit.model.terms) {
    if (!t.is_pair()) {
      found_real = true;
      EXPECT_NEAR(t.re, -a, 1e-7);
    }
  }
  EXPECT_TRUE(found_real);
}

TEST(RationalFit, SlightlyNegativeDampingIsMadePassive) {
  // Causal data whose damping dips below zero near 3.5 rad/s (BEM data does such things, e.g. the
  // ITI barge's roll damping above 4 rad/s): an exact sixth-order fit is not passive.
  const AnalyticKernel k = HeaveKernel();
  const std::vector<double> omega = Grid(0.05, 5.0, 0.05);
  const double peak = std::abs(k.K(0.8));
  const testing::SecondOrderTerm dip{0.1 * peak * 2.0 * 0.05 * 3.5, 3.5, 0.05};
  std::vector<Cd> data = Sample(k, omega);
  for (std::size_t m = 0; m < omega.size(); ++m)
    data[m] -= dip.K({0.0, omega[m]});
  RationalFitOptions off;
  off.enforce_passivity = false;
  const RationalFit raw = FitRationalOrder(omega, data, 6, off);
  ASSERT_FALSE(raw.passive) << "test premise: the unconstrained fit follows the dip";
  EXPECT_LT(raw.min_real_relative, -0.03);
  const RationalFit fit = FitRationalOrder(omega, data, 6);
  EXPECT_TRUE(fit.passive) << "min Re K / max |K| = " << fit.min_real_relative;
  EXPECT_GE(fit.min_real_relative, 0.0);
  EXPECT_GT(fit.passivity_rounds, 0);
  EXPECT_TRUE(fit.stable);
  EXPECT_LT(fit.k0_relative, 1e-12);
  EXPECT_LT(fit.error, 0.05);  // the price of removing a 4 % non-passive dip
}

TEST(RationalFit, RejectsDegenerateInput) {
  const RationalFit fit = FitRationalOrder({1.0}, {Cd(1.0, 0.0)}, 2);
  EXPECT_FALSE(fit.stable);
  const RationalFit zero = FitRationalOrder({1.0, 2.0, 3.0}, {0.0, 0.0, 0.0}, 2);
  EXPECT_FALSE(zero.stable);
}

}  // namespace
}  // namespace liftsim
