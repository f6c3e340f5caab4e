#include "liftsim/rt_core/radiation/radiation_model.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <type_traits>

#include "analytic_radiation.h"

namespace liftsim {
namespace {

using testing::AnalyticDatabase;
using testing::Grid;
using Cd = std::complex<double>;

static_assert(std::is_trivially_copyable_v<RadiationState>, "State must stay a plain value");

RadiationSystem FitAnalytic(RadiationFitReport* report, bool with_a_inf = true) {
  const HydroDatabase db = AnalyticDatabase(Grid(0.05, 5.0, 0.05), with_a_inf);
  RadiationFitOptions o;
  o.rational.target_error = 1e-4;
  o.ogilvie.retardation.tail.exponent = 2.0;
  o.ogilvie.retardation.tail.end_factor = 200.0;
  RadiationSystem sys;
  const std::string err = FitRadiationSystem(db, o, &sys, report);
  EXPECT_EQ(err, "");
  return sys;
}

TEST(RadiationModel, FitSelectsSignificantPairsAndRecoversOrders) {
  RadiationFitReport rep;
  const RadiationSystem sys = FitAnalytic(&rep);
  int fitted = 0;
  for (const RadiationPairReport& p : rep.pairs) {
    if (p.row == 5 && p.col == 5) {
      EXPECT_FALSE(p.fitted) << "negligible yaw damping gets no states";
      continue;
    }
    if (!p.fitted) continue;
    ++fitted;
    EXPECT_LT(p.error, 1e-4) << rep.Summary();
    if (p.row == 2) {
      EXPECT_EQ(p.order, 4);
    }
    if (p.row == 3 && p.col == 3) {
      EXPECT_EQ(p.order, 2);
    }
  }
  EXPECT_EQ(fitted, 4);             // 22, 24, 33, 44
  EXPECT_EQ(sys.pairs.size(), 5u);  // 24 used for 42 too
  EXPECT_EQ(sys.num_states(), 2 + 2 + 2 + 4 + 2);
  EXPECT_EQ(rep.num_states, sys.num_states());
  const CMat6 k = sys.FrequencyResponse(0.9);
  EXPECT_NEAR(std::abs(k(2, 2) - testing::HeaveKernel().K(0.9)), 0.0,
              1e-4 * std::abs(testing::HeaveKernel().K(0.9)));
  EXPECT_EQ(k(1, 3), k(3, 1));
}

TEST(RadiationModel, FitWithoutInfiniteAddedMassUsesOgilvie) {
  RadiationFitReport rep;
  const RadiationSystem sys = FitAnalytic(&rep, false);
  EXPECT_TRUE(rep.a_inf_estimated);
  EXPECT_NEAR(rep.a_inf(2, 2), 3.0e6, 0.01 * 3.0e6);
  EXPECT_NEAR(rep.a_inf(3, 3), 4.0e8, 0.01 * 4.0e8);
  EXPECT_GT(sys.num_states(), 0);
}

// Causality at the low-frequency end (RadiationFitOptions::low_frequency_consistency): a
// database whose added mass at its lowest frequency contradicts its damping (as strip theory's
// does, docs/radiation.md) is fitted to the causal Im K of its B there; a consistent one is not
// touched.
TEST(RadiationModel, LowFrequencyAddedMassThatContradictsTheDampingIsNotFitted) {
  const std::vector<double> grid = Grid(0.05, 5.0, 0.05);
  HydroDatabase db = AnalyticDatabase(grid, true);
  RadiationFitOptions o;
  o.rational.target_error = 1e-3;
  o.ogilvie.retardation.tail.exponent = 2.0;
  o.ogilvie.retardation.tail.end_factor = 200.0;
  RadiationSystem sys;
  RadiationFitReport rep;
  ASSERT_EQ(FitRadiationSystem(db, o, &sys, &rep), "");
  for (const RadiationPairReport& p : rep.pairs) {
    if (!p.fitted) continue;
    EXPECT_EQ(p.low_frequency_replaced, 0) << "K" << p.row + 1 << p.col + 1;
    EXPECT_EQ(p.omega_fit_min_im, p.omega_fit_min);
    EXPECT_EQ(p.low_frequency_points, 0) << "B(w1) < 1 % of the peak";
  }
  // Heave's added mass at the lowest frequency off by 10 % of max |K33| (in w (A - A_inf)).
  const testing::AnalyticKernel heave = testing::HeaveKernel();
  double max_k = 0.0;
  for (double w : grid)
    max_k = std::max(max_k, std::abs(heave.K(w)));
  const double w1 = grid.front();
  db.added_mass.front()(2, 2) -= 0.1 * max_k / w1;
  ASSERT_EQ(FitRadiationSystem(db, o, &sys, &rep), "");
  for (const RadiationPairReport& p : rep.pairs) {
    if (!p.fitted) continue;
    const bool heave_pair = p.row == 2 && p.col == 2;
    EXPECT_EQ(p.low_frequency_replaced, heave_pair ? 1 : 0) << "K" << p.row + 1 << p.col + 1;
    EXPECT_EQ(p.omega_fit_min_im, heave_pair ? grid[1] : grid.front());
    if (heave_pair) {
      EXPECT_LT(p.error, 1e-3);  // against the data it uses
    }
  }
  const double dev = std::abs(sys.FrequencyResponse(w1)(2, 2) - heave.K(w1)) / max_k;
  EXPECT_LT(dev, 2e-3) << "the fit follows the causal K of B at w1";
  // Off: the fit follows the contradicting added mass.
  o.low_frequency_consistency = 0.0;
  RadiationSystem raw;
  ASSERT_EQ(FitRadiationSystem(db, o, &raw, &rep), "");
  const double dev_raw = std::abs(raw.FrequencyResponse(w1)(2, 2) - heave.K(w1)) / max_k;
  EXPECT_GT(dev_raw, 0.05);
  std::printf("K33(i w1) - exact: %.2e of max |K| (causal), %.2e (database's A)\n", dev, dev_raw);
}

TEST(RadiationModel, ChecksOnTheAnalyticFit) {
  RadiationFitReport rep;
  const RadiationSystem sys = FitAnalytic(&rep);
  const RadiationChecks c = CheckRadiationSystem(sys);
  EXPECT_TRUE(c.stable);
  EXPECT_LT(c.max_pole_real, 0.0);
  EXPECT_TRUE(c.strictly_proper);
  EXPECT_TRUE(c.zero_at_origin) << c.max_k0_relative;
  EXPECT_TRUE(c.passive) << c.min_damping_relative << " at " << c.worst_omega;
  // The dense realisation agrees: eig(A) < 0, K(0) = -C A^-1 B = 0, and its frequency response.
  Eigen::MatrixXd a, b, cm;
  RealiseStateSpace(sys, &a, &b, &cm);
  EXPECT_LT(a.eigenvalues().real().maxCoeff(), 0.0);
  const Eigen::MatrixXd k0 = -cm * a.partialPivLu().solve(b);
  EXPECT_LT(k0.cwiseAbs().maxCoeff(), 1e-9 * std::abs(testing::RollKernel().K(0.9)));
  const double w = 1.3;
  const Eigen::MatrixXcd kw =
      cm.cast<Cd>() * (Cd(0.0, w) * Eigen::MatrixXcd::Identity(a.rows(), a.rows()) - a.cast<Cd>())
                          .partialPivLu()
                          .solve(b.cast<Cd>());
  const CMat6 kp = sys.FrequencyResponse(w);
  EXPECT_LT((kw - kp).cwiseAbs().maxCoeff(), 1e-9 * kp.cwiseAbs().maxCoeff());
}

TEST(RadiationModel, ImportFromDenseStateSpaceRoundTrips) {
  RadiationFitReport rep;
  const RadiationSystem sys = FitAnalytic(&rep);
  Eigen::MatrixXd a, b, c;
  RealiseStateSpace(sys, &a, &b, &c);
  // Scramble the basis: T^-1 A T etc. is the same system.
  Eigen::MatrixXd t = Eigen::MatrixXd::Identity(a.rows(), a.rows());
  for (int i = 0; i + 1 < a.rows(); ++i)
    t(i, i + 1) = 0.3;
  const Eigen::MatrixXd ti = t.inverse();
  RadiationSystem back;
  ASSERT_EQ(RadiationSystemFromStateSpace(ti * a * t, ti * b, c * t, &back), "");
  // K24 and K42 share their poles (a repeated eigenvalue): the eigenvectors of that eigenspace
  // mix the two pairs, so those modes are repeated in both (same transfer function, more states).
  EXPECT_GE(back.num_states(), sys.num_states());
  EXPECT_LE(back.num_states(), sys.num_states() + 4);
  for (double w : {0.2, 0.9, 3.0}) {
    const CMat6 k1 = sys.FrequencyResponse(w);
    const CMat6 k2 = back.FrequencyResponse(w);
    EXPECT_LT((k1 - k2).cwiseAbs().maxCoeff(), 1e-8 * k1.cwiseAbs().maxCoeff()) << w;
  }
  Eigen::MatrixXd unstable = a;
  unstable(0, 0) = 0.1;
  unstable(1, 1) = 0.1;
  EXPECT_NE(RadiationSystemFromStateSpace(unstable, b, c, &back), "");
}

// Steady state of the discrete model under nu_j = sin(w t) vs Re/Im of K(iw).
double SteadyStateError(const RadiationSystem& sys, RadiationHold hold, double dt, double w) {
  RadiationModel m;
  EXPECT_EQ(DiscretiseRadiation(sys, dt, hold, &m), "");
  RadiationState x;
  const CMat6 k = sys.FrequencyResponse(w);
  double max_err = 0.0;
  double max_ref = 0.0;
  const int steps = static_cast<int>(std::round(120.0 / dt));
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    Vec6 nb = Vec6::Zero();
    Vec6 ne = Vec6::Zero();
    nb(2) = std::sin(w * t);
    ne(2) = std::sin(w * (t + dt));
    AdvanceRadiation(m, nb, ne, &x);
    if (t + dt > 80.0) {
      // mu(t) = Im{K(iw) e^{iwt}} for nu = Im{e^{iwt}}
      const double ref = (k(2, 2) * std::exp(Cd(0.0, w * (t + dt)))).imag();
      max_err = std::max(max_err, std::abs(RadiationMemory(m, x)(2) - ref));
      max_ref = std::max(max_ref, std::abs(ref));
    }
  }
  return max_err / max_ref;
}

TEST(RadiationModel, DiscretisationMatchesFrequencyResponse) {
  RadiationFitReport rep;
  const RadiationSystem sys = FitAnalytic(&rep);
  // First-order hold: O(dt^2); zero-order hold: O(dt) (a half-step delay).
  const double foh = SteadyStateError(sys, RadiationHold::kFirstOrder, 0.05, 0.8);
  const double zoh = SteadyStateError(sys, RadiationHold::kZeroOrder, 0.05, 0.8);
  EXPECT_LT(foh, 2e-3);
  EXPECT_LT(zoh, 5e-2);
  EXPECT_LT(foh, 0.2 * zoh);
  EXPECT_LT(SteadyStateError(sys, RadiationHold::kFirstOrder, 0.01, 0.8), 1e-4);
}

TEST(RadiationModel, StepResponseIsTheIntegralOfTheImpulseResponse) {
  RadiationFitReport rep;
  const RadiationSystem sys = FitAnalytic(&rep);
  RadiationModel m;
  const double dt = 0.01;
  ASSERT_EQ(DiscretiseRadiation(sys, dt, RadiationHold::kFirstOrder, &m), "");
  RadiationState x;
  Vec6 nu = Vec6::Zero();
  nu(3) = 1.0;  // unit roll rate from t = 0
  const testing::AnalyticKernel roll = testing::RollKernel();
  double max_err = 0.0;
  for (int n = 1; n <= 2000; ++n) {
    AdvanceRadiation(m, nu, nu, &x);
    max_err = std::max(max_err, std::abs(RadiationMemory(m, x)(3) - roll.Step(n * dt)));
  }
  // Exact for a constant input up to the fit error (1e-4 of the response peak).
  EXPECT_LT(max_err, 2e-4 * roll.terms[0].b / roll.terms[0].w0);
  EXPECT_EQ(RadiationForce(m, x), -RadiationMemory(m, x));
}

TEST(RadiationModel, CapacityAndInputErrors) {
  RadiationSystem big;
  RadiationPair p;
  p.row = p.col = 2;
  for (int i = 0; i < kMaxRadiationStates / 2 + 1; ++i)
    p.k.terms.push_back({-1.0, 1.0 + i, 1.0, 0.0});
  big.pairs.push_back(p);
  RadiationModel m;
  EXPECT_NE(DiscretiseRadiation(big, 0.01, RadiationHold::kFirstOrder, &m), "");
  RadiationSystem ok;
  ok.pairs.push_back({2, 2, {{{-1.0, 1.0, 1.0, 0.0}}}});
  EXPECT_NE(DiscretiseRadiation(ok, 0.0, RadiationHold::kFirstOrder, &m), "");
  ok.pairs[0].k.terms[0].re = 0.5;
  EXPECT_NE(DiscretiseRadiation(ok, 0.01, RadiationHold::kFirstOrder, &m), "");
  HydroDatabase empty;
  RadiationSystem sys;
  EXPECT_NE(FitRadiationSystem(empty, {}, &sys), "");
}

TEST(RadiationModel, UpdateIsDeterministic) {
  RadiationFitReport rep;
  const RadiationSystem sys = FitAnalytic(&rep);
  RadiationModel m;
  ASSERT_EQ(DiscretiseRadiation(sys, 0.001, RadiationHold::kFirstOrder, &m), "");
  RadiationState a;
  RadiationState b;
  for (int n = 0; n < 1000; ++n) {
    Vec6 nu;
    nu << std::sin(0.01 * n), 0.0, std::cos(0.02 * n), 0.1, 0.0, 0.0;
    AdvanceRadiation(m, nu, nu, &a);
    AdvanceRadiation(m, nu, nu, &b);
  }
  EXPECT_EQ(0, std::memcmp(&a, &b, sizeof a));
}

// b s / (s^2 + 2 zeta w0 s + w0^2) as one modal pair (residue b a / (a - conj(a)) at a).
ModalTerm SecondOrder(double b, double w0, double zeta) {
  const Cd a(-zeta * w0, w0 * std::sqrt(1.0 - zeta * zeta));
  const Cd r = b * a / (a - std::conj(a));
  return {a.real(), a.imag(), r.real(), r.imag()};
}

// Surge and pitch with a coupling 0.5 % too strong for their damping around 1 rad/s (as the ITI
// barge's as fitted), and heave on its own. Scaled by the peaks (1.25e6, 5e8), Re K15 peaks at
// 1.005 sqrt(1.25e6 5e8) and is narrower (zeta 0.3 against 0.4), so the 2x2 damping matrix is
// indefinite near 1 rad/s only.
RadiationSystem IndefiniteSurgePitch() {
  RadiationSystem sys;
  const double b15 = -1.005 * std::sqrt(1.25e6 * 5e8) * 2.0 * 0.3;
  sys.pairs.push_back({0, 0, {{SecondOrder(1.0e6, 1.0, 0.4)}}});
  sys.pairs.push_back({4, 4, {{SecondOrder(4.0e8, 1.0, 0.4)}}});
  sys.pairs.push_back({0, 4, {{SecondOrder(b15, 1.0, 0.3)}}});
  sys.pairs.push_back({4, 0, {{SecondOrder(b15, 1.0, 0.3)}}});
  sys.pairs.push_back({2, 2, {{SecondOrder(3.0e6, 0.8, 0.35)}}});
  return sys;
}

TEST(RadiationModel, CoupledPassivityEnforcementOnAnIndefiniteSystem) {
  const RadiationSystem before = IndefiniteSurgePitch();
  const RadiationChecks c0 = CheckRadiationSystem(before);
  ASSERT_FALSE(c0.passive) << "test premise";
  EXPECT_NEAR(c0.min_damping_relative, -0.005, 0.002);
  EXPECT_NEAR(c0.worst_omega, 1.0, 0.1);
  RadiationSystem after = before;
  RadiationFitReport rep;
  EnforceCoupledPassivity(12, 0.02, &after, &rep);
  EXPECT_FALSE(rep.passivity_rejected);
  const RadiationChecks c1 = CheckRadiationSystem(after);
  EXPECT_TRUE(c1.passive) << c1.min_damping_relative << " at " << c1.worst_omega;
  EXPECT_TRUE(c1.stable);
  EXPECT_TRUE(c1.zero_at_origin) << c1.max_k0_relative;
  EXPECT_DOUBLE_EQ(rep.min_damping_as_fitted, c0.min_damping_relative);
  EXPECT_GE(rep.min_damping_final, -kPassivityTolerance);
  EXPECT_GE(rep.passivity_terms, 1);
  EXPECT_LE(rep.passivity_terms, 3);
  EXPECT_EQ(after.num_states(), before.num_states() + 2 * rep.passivity_terms);
  EXPECT_LT(rep.passivity_max_added, 0.02) << "about twice the 0.5 % deficit, not more";
  // Only surge and pitch damping change; the coupling and heave are untouched, and away from the
  // band (below 0.25 or above 4 rad/s) the change is a fraction of a percent of the peak.
  const double peak[6] = {1.25e6, 0.0, 3.0e6 / 0.56, 0.0, 5e8, 0.0};
  double max_change = 0.0;
  double max_change_outside = 0.0;
  for (int g = 0; g < 2000; ++g) {
    const double w = 1e-3 * std::pow(1e6, g / 1999.0);
    const CMat6 k0 = before.FrequencyResponse(w);
    const CMat6 k1 = after.FrequencyResponse(w);
    EXPECT_EQ(k1(0, 4), k0(0, 4));
    EXPECT_EQ(k1(2, 2), k0(2, 2));
    for (int i : {0, 4}) {
      const double change = std::abs(k1(i, i) - k0(i, i)) / peak[i];
      max_change = std::max(max_change, change);
      if (w < 0.25 || w > 4.0) max_change_outside = std::max(max_change_outside, change);
      EXPECT_GE(k1(i, i).real(), k0(i, i).real()) << "damping only added";
    }
  }
  std::printf("%d terms, max added %.4f, max |dK_ii| %.4f, outside 0.25..4 rad/s %.4f\n",
              rep.passivity_terms, rep.passivity_max_added, max_change, max_change_outside);
  EXPECT_LT(max_change, 0.03);
  EXPECT_LT(max_change_outside, 0.005);
  // Allowed less than it needs, the system stays as it was.
  RadiationSystem capped = before;
  RadiationFitReport rep_capped;
  EnforceCoupledPassivity(12, 0.001, &capped, &rep_capped);
  EXPECT_TRUE(rep_capped.passivity_rejected);
  EXPECT_EQ(rep_capped.passivity_terms, 0);
  EXPECT_EQ(capped.num_states(), before.num_states());
}

// Sway and roll with their damping peaking at 1 rad/s, and a sway-roll coupling whose own
// resonance lies below the data (w_c, known from 1 rad/s up: as a fit's extrapolation there):
// below the data the coupling exceeds sqrt(B22 B44); heave on its own.
RadiationSystem CouplingBelowTheData(double w_c, double zeta_c, double c_rel) {
  RadiationSystem sys;
  const double c = -c_rel * std::sqrt(1.0e6 * 4.0e8);
  sys.pairs.push_back({1, 1, {{SecondOrder(1.0e6, 1.0, 0.4)}}});
  sys.pairs.push_back({3, 3, {{SecondOrder(4.0e8, 1.0, 0.4)}}});
  sys.pairs.push_back({1, 3, {{SecondOrder(c, w_c, zeta_c)}}});
  sys.pairs.push_back({3, 1, {{SecondOrder(c, w_c, zeta_c)}}});
  sys.pairs.push_back({2, 2, {{SecondOrder(3.0e6, 0.8, 0.35)}}});
  return sys;
}

// What the pairs (i <= j) were "fitted" to: their exact response from w_lo to 3 rad/s.
std::vector<RadiationPairData> DataOf(const RadiationSystem& sys, double w_lo,
                                      RadiationFitReport* rep) {
  std::vector<RadiationPairData> data;
  for (const RadiationPair& p : sys.pairs) {
    if (p.row > p.col) continue;
    RadiationPairData d;
    d.row = p.row;
    d.col = p.col;
    for (int k = 0; w_lo + 0.05 * k <= 3.0 + 1e-9; ++k) {
      d.omega.push_back(w_lo + 0.05 * k);
      d.k.push_back(p.k.Evaluate({0.0, d.omega.back()}));
    }
    data.push_back(d);
    RadiationPairReport r;
    r.row = p.row;
    r.col = p.col;
    r.fitted = true;
    rep->pairs.push_back(r);
  }
  return data;
}

TEST(RadiationModel, CoupledPassivityByResiduesBelowTheData) {
  const RadiationSystem before = CouplingBelowTheData(0.4, 0.3, 0.05);
  const RadiationChecks c0 = CheckRadiationSystem(before, 1e-5, 1e5, 20000);
  ASSERT_FALSE(c0.passive) << "test premise";
  EXPECT_NEAR(c0.min_damping_relative, -0.05, 0.01);
  EXPECT_LT(c0.worst_omega, 1.0) << "below the data";
  {
    RadiationSystem bp = before;
    RadiationFitReport r;
    EnforceCoupledPassivity(12, 0.02, &bp, &r);
    EXPECT_TRUE(r.passivity_rejected)
        << "test premise: band-pass damping would need " << r.passivity_max_added << " of the peak";
  }
  RadiationSystem after = before;
  RadiationFitReport rep;
  const std::vector<RadiationPairData> data = DataOf(before, 1.0, &rep);
  EnforceCoupledPassivityByResidues(data, {}, &after, &rep);
  std::printf("%s", rep.Summary().c_str());
  ASSERT_TRUE(rep.residues_perturbed) << rep.residue_message;
  const RadiationChecks c1 = CheckRadiationSystem(after, 1e-5, 1e5, 20000);
  EXPECT_TRUE(c1.passive) << c1.min_damping_relative << " at " << c1.worst_omega;
  EXPECT_GE(rep.min_damping_final, -kPassivityTolerance);
  EXPECT_NEAR(rep.residue_min_damping_as_fitted, c0.min_damping_relative, 1e-6);  // its own grid
  EXPECT_TRUE(c1.stable);
  EXPECT_TRUE(c1.zero_at_origin) << c1.max_k0_relative;
  // Sway, roll and their coupling, each with two extra pole pairs; heave (no deficit, no
  // coupling) untouched; the coupling still the same for (2, 4) and (4, 2).
  EXPECT_EQ(rep.perturbed_pairs, 3);
  EXPECT_EQ(rep.extra_pole_pairs, 6);
  EXPECT_EQ(after.num_states(), before.num_states() + 2 * (6 + 2));  // the coupling's twice
  for (int g = 0; g < 200; ++g) {
    const double w = 1e-3 * std::pow(1e6, g / 199.0);
    const CMat6 k0 = before.FrequencyResponse(w);
    const CMat6 k1 = after.FrequencyResponse(w);
    EXPECT_EQ(k1(2, 2), k0(2, 2));
    EXPECT_EQ(k1(1, 3), k1(3, 1));
  }
  // The fit to the data: essentially unchanged (the limit is 0.005).
  EXPECT_LT(rep.residue_max_error_increase, 0.005);
  EXPECT_LT(rep.residue_max_change_at_data, 0.005);
  for (const RadiationPairReport& p : rep.pairs) {
    if (p.row == 2) {
      EXPECT_EQ(p.extra_pole_pairs, 0);
      continue;
    }
    EXPECT_EQ(p.extra_pole_pairs, 2);
    EXPECT_LT(p.error_final, 0.005) << "K" << p.row + 1 << p.col + 1;
  }
}

TEST(RadiationModel, CoupledPassivityByResiduesRefusesALargeChange) {
  // The coupling's resonance close to the data and far too strong: a passive fit would have to
  // move the fit to the data by 8 %; refused, the system stays as it was.
  const RadiationSystem before = CouplingBelowTheData(0.6, 0.3, 0.3);
  ASSERT_FALSE(CheckRadiationSystem(before).passive) << "test premise";
  RadiationSystem after = before;
  RadiationFitReport rep;
  const std::vector<RadiationPairData> data = DataOf(before, 0.8, &rep);
  EnforceCoupledPassivityByResidues(data, {}, &after, &rep);
  EXPECT_FALSE(rep.residues_perturbed);
  EXPECT_TRUE(rep.residue_perturbation_rejected);
  EXPECT_NE(rep.residue_message, "");
  EXPECT_GT(rep.residue_max_error_increase, 0.005);
  EXPECT_EQ(after.num_states(), before.num_states());
  EXPECT_EQ(after.FrequencyResponse(0.5), before.FrequencyResponse(0.5));
  for (const RadiationPairReport& p : rep.pairs) {
    EXPECT_EQ(p.error_final, p.error);
    EXPECT_EQ(p.extra_pole_pairs, 0);
  }
}

TEST(RadiationModel, CoupledPassivityEnforcementLeavesAPassiveSystemAlone) {
  RadiationFitReport fit;
  RadiationSystem sys = FitAnalytic(&fit);
  EXPECT_EQ(fit.passivity_terms, 0) << fit.Summary();
  const int states = sys.num_states();
  RadiationFitReport rep;
  EnforceCoupledPassivity(12, 0.02, &sys, &rep);
  EXPECT_EQ(rep.passivity_terms, 0);
  EXPECT_EQ(sys.num_states(), states);
  EXPECT_EQ(rep.passivity_max_added, 0.0);
  // Nor does the residue perturbation touch it.
  RadiationFitReport rep2;
  std::vector<RadiationPairData> data;
  for (const RadiationPair& p : sys.pairs) {
    if (p.row <= p.col) data.push_back({p.row, p.col, {0.5, 1.0, 2.0}, {0.0, 0.0, 0.0}, {}});
  }
  EnforceCoupledPassivityByResidues(data, {}, &sys, &rep2);
  EXPECT_FALSE(rep2.residues_perturbed);
  EXPECT_FALSE(rep2.residue_perturbation_rejected);
  EXPECT_EQ(sys.num_states(), states);
}

}  // namespace
}  // namespace liftsim
