// Acceptance "State-space vs convolution radiation" (issue 3): free-decay and forced-motion
// records of the identified state-space radiation model agree with the direct convolution of the
// retardation function within 1 % RMS; the fit is stable, strictly proper, zero at s = 0 and its
// damping is non-negative. First on an analytic database, then on the ITI barge (WAMIT), whose fit
// is also compared in frequency response with the database's own barge.ss (OpenFAST HydroDyn),
// then on the supply vessel (VERES), whose added masses at the low-frequency end contradict its
// damping (the fit uses the causal counterpart of its damping there).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "liftsim/rt_core/radiation/convolution.h"
#include "liftsim/rt_core/radiation/radiation_model.h"
#include "liftsim/scenarios/hydro/database_loader.h"
#include "liftsim/scenarios/hydro/wamit.h"

namespace liftsim {
namespace {

using Cd = std::complex<double>;

// --- The analytic database: K(s) = sum b s / (s^2 + 2 zeta w0 s + w0^2) per pair. ---
struct Term {
  double b, w0, zeta;
  Cd K(double w) const {
    const Cd s(0.0, w);
    return b * s / (s * s + 2.0 * zeta * w0 * s + w0 * w0);
  }
};

HydroDatabase AnalyticDatabase() {
  HydroDatabase db;
  db.source = "analytic";
  db.has_added_mass_infinite = true;
  Mat6 a_inf = Mat6::Zero();
  a_inf.diagonal() << 1.0e6, 1.5e6, 3.0e6, 4.0e8, 5.0e8, 6.0e8;
  db.added_mass_infinite = a_inf;
  const std::vector<std::tuple<int, int, std::vector<Term>>> pairs = {
      {1, 1, {{1.0e6, 1.0, 0.4}}},
      {2, 2, {{2.0e6, 0.8, 0.35}, {0.6e6, 2.0, 0.5}}},
      {3, 3, {{3.0e8, 0.9, 0.25}}},
      {1, 3, {{-2.0e6, 0.95, 0.3}}},
      {3, 1, {{-2.0e6, 0.95, 0.3}}}};
  for (double w = 0.02; w <= 8.0 + 1e-9; w += 0.02) {
    db.omega_radps.push_back(w);
    Mat6 a = a_inf;
    Mat6 b = Mat6::Zero();
    for (const auto& [i, j, terms] : pairs) {
      Cd k = 0.0;
      for (const Term& t : terms)
        k += t.K(w);
      b(i, j) = k.real();
      a(i, j) += k.imag() / w;
    }
    db.added_mass.push_back(a);
    db.damping.push_back(b);
  }
  return db;
}

// --- A linear 6-DOF body: (M + A_inf) nu' + mu + C eta = F(t), semi-implicit Euler. ---
struct Record {
  std::vector<Vec6> eta;
  std::vector<Vec6> mu;
};

using MemoryFn = std::function<Vec6(const Vec6& nu_prev, const Vec6& nu)>;

// `memory(nu_prev, nu)` advances the radiation model to the step of nu and returns mu there.
Record Simulate(const Mat6& mass, const Mat6& c, const Vec6& eta0, double dt, int steps,
                const MemoryFn& memory, const std::function<Vec6(double)>* forced_nu = nullptr) {
  Record r;
  const Mat6 inv = mass.inverse();
  Vec6 eta = eta0;
  Vec6 nu = forced_nu ? (*forced_nu)(0.0) : Vec6::Zero();
  Vec6 mu = memory(nu, nu);
  for (int n = 0; n < steps; ++n) {
    r.eta.push_back(eta);
    r.mu.push_back(mu);
    const Vec6 nu_prev = nu;
    if (forced_nu) {
      nu = (*forced_nu)((n + 1) * dt);
    } else {
      nu += dt * inv * (-c * eta - mu);
    }
    eta += dt * nu;
    mu = memory(nu_prev, nu);
  }
  return r;
}

// RMS(a_i - b_i) / RMS(b_i) of component i.
double RmsDiff(const std::vector<Vec6>& a, const std::vector<Vec6>& b, int i) {
  double num = 0.0;
  double den = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    num += std::pow(a[n](i) - b[n](i), 2);
    den += b[n](i) * b[n](i);
  }
  return std::sqrt(num / den);
}

struct Formulations {
  RadiationModel ss;
  std::vector<RetardationKernel> kernels;
  double dt;
  MemoryFn SsMemory() {
    auto state = std::make_shared<RadiationState>();
    return [this, state](const Vec6& nu_prev, const Vec6& nu) {
      static const Vec6 kZero = Vec6::Zero();
      (void)kZero;
      if (&nu_prev != &nu) AdvanceRadiation(ss, nu_prev, nu, state.get());
      return RadiationMemory(ss, *state);
    };
  }
  MemoryFn ConvMemory() {
    auto conv = std::make_shared<ConvolutionRadiation>(kernels, dt);
    return [conv](const Vec6&, const Vec6& nu) {
      conv->Push(nu);
      return conv->Memory();
    };
  }
};

Formulations Build(const HydroDatabase& db, const RadiationSystem& sys, double dt, double memory_s,
                   const RetardationOptions& tail) {
  Formulations f;
  f.dt = dt;
  EXPECT_EQ(DiscretiseRadiation(sys, dt, RadiationHold::kFirstOrder, &f.ss), "");
  f.kernels = RetardationKernels(db, dt, memory_s, tail);
  return f;
}

void ExpectChecks(const RadiationSystem& sys, bool mimo_passive = true) {
  const RadiationChecks c = CheckRadiationSystem(sys);
  EXPECT_TRUE(c.stable) << c.max_pole_real;
  EXPECT_TRUE(c.strictly_proper);
  EXPECT_TRUE(c.zero_at_origin) << c.max_k0_relative;
  std::printf(
      "checks: max Re(pole) %.4g, max |K(0)|/max|K| %.3g, min eig Re K (scaled) %.3g at "
      "%.3g rad/s\n",
      c.max_pole_real, c.max_k0_relative, c.min_damping_relative, c.worst_omega);
  for (const RadiationPair& p : sys.pairs) {
    if (p.row != p.col) continue;
    double min_re = 1e300;
    double max_re = 0.0;
    for (int g = 0; g < 4000; ++g) {
      const double re = p.k.Evaluate({0.0, 1e-3 * std::pow(1e7, g / 3999.0)}).real();
      min_re = std::min(min_re, re);
      max_re = std::max(max_re, re);
    }
    EXPECT_GE(min_re, -1e-12 * max_re) << "K" << p.row + 1 << p.col + 1;
  }
  if (mimo_passive) {
    EXPECT_TRUE(c.passive) << c.min_damping_relative;
  }
}

TEST(RadiationSsVsConvolution, AnalyticFreeDecayAndForcedMotion) {
  const HydroDatabase db = AnalyticDatabase();
  RadiationFitOptions o;
  RadiationSystem sys;
  RadiationFitReport rep;
  ASSERT_EQ(FitRadiationSystem(db, o, &sys, &rep), "");
  std::printf("%s", rep.Summary().c_str());
  ExpectChecks(sys);
  RetardationOptions tail;
  tail.tail.exponent = 2.0;  // the analytic damping decays as w^-2
  tail.tail.end_factor = 200.0;
  const double dt = 0.02;
  Formulations f = Build(db, sys, dt, 60.0, tail);
  Mat6 m = Mat6::Zero();
  m.diagonal() << 5e6, 5e6, 5e6, 8e8, 8e8, 8e8;
  m += db.added_mass_infinite;
  Mat6 c = Mat6::Zero();
  c(2, 2) = 0.64 * m(2, 2);  // heave natural frequency 0.8 rad/s
  c(3, 3) = 0.5 * m(3, 3);
  c(1, 1) = 0.05 * m(1, 1);  // a soft mooring in sway
  Vec6 eta0 = Vec6::Zero();
  eta0(2) = 1.0;
  eta0(3) = 0.1;
  const int steps = static_cast<int>(60.0 / dt);
  const Record ss = Simulate(m, c, eta0, dt, steps, f.SsMemory());
  const Record cv = Simulate(m, c, eta0, dt, steps, f.ConvMemory());
  for (int i : {1, 2, 3}) {
    const double e = RmsDiff(ss.eta, cv.eta, i);
    std::printf("analytic free decay DOF %d: RMS difference %.4f %%\n", i + 1, 100 * e);
    EXPECT_LT(e, 0.01) << "DOF " << i + 1;
  }
  // Forced motion: a multi-sine in sway, heave and roll.
  const std::function<Vec6(double)> nu = [](double t) {
    Vec6 v = Vec6::Zero();
    v(1) = 0.3 * std::sin(0.7 * t) + 0.2 * std::sin(1.9 * t + 1.0);
    v(2) = 0.5 * std::sin(0.6 * t) + 0.3 * std::sin(1.3 * t + 0.5) + 0.1 * std::sin(2.7 * t);
    v(3) = 0.05 * std::sin(0.9 * t + 0.3) + 0.02 * std::sin(2.1 * t);
    return v;
  };
  const Record fs = Simulate(m, c, Vec6::Zero(), dt, steps, f.SsMemory(), &nu);
  const Record fc = Simulate(m, c, Vec6::Zero(), dt, steps, f.ConvMemory(), &nu);
  for (int i : {1, 2, 3}) {
    const double e = RmsDiff(fs.mu, fc.mu, i);
    std::printf("analytic forced motion mu_%d: RMS difference %.4f %%\n", i + 1, 100 * e);
    EXPECT_LT(e, 0.01) << "DOF " << i + 1;
  }
}

// --- The ITI barge (WAMIT), when the project's copy of the data is there. ---
std::string BargeStem() {
  return std::string(LIFTSIM_SCENARIO_DIR) + "/data/hydro/iti_barge/barge";
}

scenarios::hydro::Result<scenarios::hydro::WamitLoad> LoadBarge() {
  scenarios::hydro::WamitOptions o;
  scenarios::hydro::MassProperties mp;
  mp.mass_kg = 5.452e6;
  mp.p_VG_m = Vec3(0.0, 0.0, -0.281768);
  mp.inertia_G_kgm2 = Vec3(726.9e6, 726.9e6, 1453.9e6).asDiagonal();
  o.mass = mp;
  return scenarios::hydro::LoadWamit(BargeStem(), o);
}

// The 3 % default gives 1-2 % RMS differences in the time records; 1 % gives < 1 %.
constexpr double kBargeTargetError = 0.01;

class Barge : public ::testing::Test {
 protected:
  void SetUp() override {
    // The project ships the barge database (scenarios/data/hydro): missing data is a failure.
    ASSERT_TRUE(std::filesystem::exists(BargeStem() + ".1")) << "no " << BargeStem();
    auto load = LoadBarge();
    ASSERT_TRUE(load.ok()) << load.error().ToString();
    load_ = std::move(load.value());
    RadiationFitOptions o;
    o.rational.target_error = kBargeTargetError;
    ASSERT_EQ(FitRadiationSystem(load_.database, o, &sys_, &rep_), "");
  }
  scenarios::hydro::WamitLoad load_;
  RadiationSystem sys_;
  RadiationFitReport rep_;
};

TEST_F(Barge, FitChecks) {
  std::printf("%s", rep_.Summary().c_str());
  EXPECT_LE(rep_.num_states, kMaxRadiationStates);
  for (const RadiationPairReport& p : rep_.pairs) {
    if (p.fitted) {
      EXPECT_LT(p.error, 0.05) << "K" << p.row + 1 << p.col + 1;
    }
  }
  // The surge-pitch and sway-roll damping matrices of the barge are nearly singular: as fitted
  // they are slightly indefinite; the fit adds band-pass damping where it is missing until the
  // whole 6x6 damping matrix is semi-definite at every frequency (docs/radiation.md).
  EXPECT_LT(rep_.min_damping_as_fitted, -1e-3) << "test premise: the couplings as fitted";
  EXPECT_GT(rep_.passivity_terms, 0);
  ExpectChecks(sys_, true);
  EXPECT_LT(rep_.passivity_max_added, 0.02);  // a small correction, not a new model
  EXPECT_LE(rep_.passivity_terms, 12);
}

// The 82.8 m supply vessel (ShipX/VERES strip theory), fitted as the vessel validation does
// (0.5 %, below 2 rad/s). At the low-frequency end its added masses contradict its damping: the
// database's Im K = w (A - A_inf) differs from the causal Im K of its B (Ogilvie; the retardation
// function the convolution uses) by 27 % of max |K33| at 0.105 rad/s, 9 % at 0.209, still 2.2 %
// at 0.33 rad/s, and by less than 0.7 % from 0.45 to 1.4 rad/s; at 0.105 rad/s all nine added
// masses are 0.52..0.83 of those at 0.209 rad/s (LowFrequencyAddedMassContradictsDamping). The fit
// uses the causal Im K of B there (low_frequency_consistency) and B's ramp below the data
// (low_frequency_points); so fitted, its 6x6 damping needs only two small band-pass terms. With
// the database's low-frequency A as it is, the fits follow it with damping bumps below the data,
// the 6x6 damping as fitted is indefinite (-3 % near 0.08 rad/s), the band-pass correction would
// need more than twice the roll peak and is refused, and the residues of the DOFs concerned are
// corrected instead (EnforceCoupledPassivityByResidues): checked in
// ResiduePassivityWithTheDatabasesLowFrequencyA. docs/radiation.md.
class SupplyVessel : public ::testing::Test {
 protected:
  static std::string Stem() {
    return std::string(LIFTSIM_SCENARIO_DIR) + "/data/hydro/supply_osv/supply";
  }
  static RadiationFitOptions Options() {
    RadiationFitOptions o;
    o.rational.target_error = 0.005;
    o.omega_max_radps = 2.0;
    return o;
  }
  // The database's A at the low-frequency end as it is (the fit before the causality check).
  static RadiationFitOptions RawOptions() {
    RadiationFitOptions o = Options();
    o.low_frequency_consistency = 0.0;
    o.low_frequency_points.clear();
    return o;
  }
  void SetUp() override {
    ASSERT_TRUE(std::filesystem::exists(Stem() + ".re7")) << "no " << Stem();
    auto load = scenarios::hydro::LoadHydroDatabase(Stem());
    ASSERT_TRUE(load.ok()) << load.error().ToString();
    db_ = load.value().database;
    ASSERT_EQ(FitRadiationSystem(db_, Options(), &sys_, &rep_), "");
  }
  // The normalised error of pair (i, j) of `sys` against the database over the pair's fit window
  // (symmetrised, as fitted; recomputed here, not taken from the report): B at every frequency of
  // the window, A from omega_fit_min_im (above the frequencies where it contradicts B) or, with
  // `all_a`, everywhere.
  double PairError(const RadiationSystem& sys, const RadiationFitReport& rep,
                   const RadiationPairReport& p, bool all_a = false) const {
    double num = 0.0;
    double den = 0.0;
    for (std::size_t k = 0; k < db_.omega_radps.size(); ++k) {
      const double w = db_.omega_radps[k];
      if (w < p.omega_fit_min || w > p.omega_fit_max) continue;
      const double b = 0.5 * (db_.damping[k](p.row, p.col) + db_.damping[k](p.col, p.row));
      const double a = 0.5 * (db_.added_mass[k](p.row, p.col) + db_.added_mass[k](p.col, p.row));
      const Cd data(b, w * (a - rep.a_inf(p.row, p.col)));
      const Cd e = sys.FrequencyResponse(w)(p.row, p.col) - data;
      const bool use_a = all_a || w >= p.omega_fit_min_im;
      num += e.real() * e.real() + (use_a ? e.imag() * e.imag() : 0.0);
      den += b * b + (use_a ? data.imag() * data.imag() : 0.0);
    }
    return std::sqrt(num / den);
  }
  HydroDatabase db_;
  RadiationSystem sys_;
  RadiationFitReport rep_;
};

// The premise of the causality check, from the data: |Im K_data - Im K_causal(B)| / max |K| per
// pair at the lowest frequencies and over the resonances.
TEST_F(SupplyVessel, LowFrequencyAddedMassContradictsDamping) {
  const int kPairs[][2] = {{2, 2}, {4, 4}, {2, 4}, {1, 1}, {3, 3}, {5, 5}};
  const double w1 = db_.omega_radps[0];
  const double w2 = db_.omega_radps[1];
  for (const auto& [i, j] : kPairs) {
    const PairSeries s = ExtractPair(db_, i, j);
    const std::vector<double> k = RetardationSamples(s.omega, s.b, 0.02, 4001);
    double max_k = 0.0;
    double mid = 0.0;  // 0.45..1.4 rad/s
    std::vector<double> r(s.omega.size());
    for (std::size_t q = 0; q < s.omega.size(); ++q) {
      const double w = s.omega[q];
      if (w > 2.0) break;
      const Cd data(s.b[q], w * (s.a[q] - rep_.a_inf(i, j)));
      max_k = std::max(max_k, std::abs(data));
      r[q] = std::abs(data.imag() + SineTransform(k, 0.02, w));
    }
    for (std::size_t q = 0; q < s.omega.size(); ++q) {
      r[q] /= max_k;
      if (s.omega[q] >= 0.45 && s.omega[q] <= 1.4) mid = std::max(mid, r[q]);
    }
    std::printf(
        "K%d%d: |Im K data - causal(B)| / max|K|: %.3f at %.3f, %.3f at %.3f, %.3f at %.3f rad/s, "
        "at most %.4f over 0.45..1.4 rad/s; A(%.3f) / A(%.3f) = %.3f\n",
        i + 1, j + 1, r[0], w1, r[1], w2, r[3], s.omega[3], mid, w1, w2, s.a[0] / s.a[1]);
    EXPECT_GT(r[0], 0.05) << "K" << i + 1 << j + 1;  // the lowest frequency, every pair
    EXPECT_LT(mid, 0.01) << "K" << i + 1 << j + 1;   // consistent over the resonances
    EXPECT_LT(s.a[0] / s.a[1], 0.85) << "K" << i + 1 << j + 1;
    if (i == 2 || i == 4) {  // heave and pitch: the low end as a whole
      EXPECT_GT(r[0], 0.2);
      EXPECT_GT(r[1], 0.05);
    }
  }
  // The fit: the causal Im K of B at the inconsistent low end of every pair; the ramp points
  // below the data where B(w1) is not negligible (heave, pitch: 18-21 % of their peaks).
  for (const RadiationPairReport& p : rep_.pairs) {
    if (!p.fitted) continue;
    const bool heave_pitch = (p.row == 2 || p.row == 4) && (p.col == 2 || p.col == 4);
    EXPECT_GE(p.low_frequency_replaced, heave_pitch ? 4 : 1) << "K" << p.row + 1 << p.col + 1;
    EXPECT_GT(p.omega_fit_min_im, heave_pitch ? 0.3 : w1) << "K" << p.row + 1 << p.col + 1;
    EXPECT_EQ(p.low_frequency_points, heave_pitch ? 3 : 0) << "K" << p.row + 1 << p.col + 1;
  }
}

TEST_F(SupplyVessel, FitChecks) {
  std::printf("%s", rep_.Summary().c_str());
  EXPECT_LE(rep_.num_states, kMaxRadiationStates);
  // Fitted to causal data at the low end, the 6x6 damping is almost semi-definite as fitted; the
  // band-pass correction is small.
  EXPECT_FALSE(rep_.passivity_rejected);
  EXPECT_LT(rep_.passivity_max_added, 0.02);
  EXPECT_FALSE(rep_.residues_perturbed);
  ExpectChecks(sys_, true);
  // Coupled passivity on a dense grid five decades beyond the data on both sides.
  const double w_lo = db_.omega_radps.front();
  const double w_hi = db_.omega_radps.back();
  const RadiationChecks wide = CheckRadiationSystem(sys_, w_lo * 1e-5, w_hi * 1e5, 50000);
  std::printf("coupled passivity %.3g..%.3g rad/s: min scaled eigenvalue %.3g at %.3g rad/s\n",
              w_lo * 1e-5, w_hi * 1e5, wide.min_damping_relative, wide.worst_omega);
  EXPECT_TRUE(wide.passive);
  EXPECT_GE(wide.min_damping_relative, -kPassivityTolerance) << "at " << wide.worst_omega;
  EXPECT_TRUE(wide.stable);
  EXPECT_TRUE(wide.zero_at_origin) << wide.max_k0_relative;
  // The fit to the data it uses (B in the window, A above its inconsistent low end) within the
  // 1 % target.
  for (const RadiationPairReport& p : rep_.pairs) {
    if (!p.fitted) continue;
    const double e = PairError(sys_, rep_, p);
    std::printf("K%d%d error against the data: %.4f (A from %.3f rad/s), %.4f with every A\n",
                p.row + 1, p.col + 1, e, p.omega_fit_min_im, PairError(sys_, rep_, p, true));
    EXPECT_NEAR(e, p.error_final, 1e-9) << "K" << p.row + 1 << p.col + 1;
    EXPECT_LT(e, 0.01) << "K" << p.row + 1 << p.col + 1;
  }
}

// The fit with the database's low-frequency A as it is: indefinite as fitted, the band-pass
// correction refused, corrected by residue perturbation: passive at every frequency, the fit to
// the data essentially as it was.
TEST_F(SupplyVessel, ResiduePassivityWithTheDatabasesLowFrequencyA) {
  RadiationSystem sys;
  RadiationFitReport rep;
  ASSERT_EQ(FitRadiationSystem(db_, RawOptions(), &sys, &rep), "");
  RadiationFitOptions plain = RawOptions();
  plain.perturb_residues_for_passivity = false;
  RadiationSystem as_fitted;
  RadiationFitReport rep_as_fitted;
  ASSERT_EQ(FitRadiationSystem(db_, plain, &as_fitted, &rep_as_fitted), "");
  std::printf("%s", rep.Summary().c_str());
  EXPECT_LE(rep.num_states, kMaxRadiationStates);
  // Test premise: indefinite as fitted, the band-pass correction refused.
  EXPECT_LT(rep.min_damping_as_fitted, -0.01);
  EXPECT_TRUE(rep.passivity_rejected);
  EXPECT_FALSE(CheckRadiationSystem(as_fitted).passive);
  EXPECT_TRUE(rep.residues_perturbed) << rep.residue_message;
  ExpectChecks(sys, true);
  // Coupled passivity on a dense grid five decades beyond the data on both sides.
  const double w_lo = db_.omega_radps.front();
  const double w_hi = db_.omega_radps.back();
  const RadiationChecks wide = CheckRadiationSystem(sys, w_lo * 1e-5, w_hi * 1e5, 50000);
  const RadiationChecks wide0 = CheckRadiationSystem(as_fitted, w_lo * 1e-5, w_hi * 1e5, 50000);
  std::printf(
      "coupled passivity %.3g..%.3g rad/s: min scaled eigenvalue %.3g at %.3g rad/s "
      "(as fitted %.3g at %.3g)\n",
      w_lo * 1e-5, w_hi * 1e5, wide.min_damping_relative, wide.worst_omega,
      wide0.min_damping_relative, wide0.worst_omega);
  EXPECT_TRUE(wide.passive);
  EXPECT_GE(wide.min_damping_relative, -kPassivityTolerance) << "at " << wide.worst_omega;
  EXPECT_TRUE(wide.stable);
  EXPECT_TRUE(wide.zero_at_origin) << wide.max_k0_relative;
  // The fit to the data inside its range: essentially as it was (every pair within the 1 %
  // target, none more than 0.25 percentage points worse).
  for (const RadiationPairReport& p : rep.pairs) {
    if (!p.fitted) continue;
    EXPECT_EQ(p.omega_fit_min_im, p.omega_fit_min);  // every A used
    const double before = PairError(as_fitted, rep, p);
    const double after = PairError(sys, rep, p);
    std::printf("K%d%d error against the data: %.4f as fitted, %.4f passive\n", p.row + 1,
                p.col + 1, before, after);
    EXPECT_NEAR(after, p.error_final, 1e-9) << "K" << p.row + 1 << p.col + 1;
    EXPECT_LT(after, 0.01) << "K" << p.row + 1 << p.col + 1;
    EXPECT_LT(after - before, 0.0025) << "K" << p.row + 1 << p.col + 1;
  }
  EXPECT_LT(rep.residue_max_error_increase, 0.0025);
  EXPECT_LE(rep.extra_pole_pairs, 2 * rep.perturbed_pairs);
}

// Free decay (the supply vessel's mass and hydrostatics from its .re7) against the direct
// convolution of the retardation functions of the database's B (data to 3.14 rad/s, w^-3 tail,
// 60 s memory): within the barge's 1 %. With the database's low-frequency A as it is (and the
// residue correction) the differences were heave 1.62 %, roll 0.48 %, pitch 1.72 % (printed):
// heave and pitch free decays are sensitive to K(iw) below 0.3 rad/s (the slow return to rest;
// 1.8 of the 1.9 % in heave, split by frequency), where that fit followed the contradicting A
// with damping below its data that B does not have (docs/radiation.md).
TEST_F(SupplyVessel, FreeDecayHeaveRollPitch) {
  ASSERT_TRUE(db_.has_mass && db_.has_restoring);
  RadiationSystem raw;
  RadiationFitReport rep_raw;
  ASSERT_EQ(FitRadiationSystem(db_, RawOptions(), &raw, &rep_raw), "");
  const double dt = 0.05;
  Formulations f = Build(db_, sys_, dt, 60.0, {});
  Formulations g = Build(db_, raw, dt, 60.0, {});
  const Mat6 m = db_.mass + rep_.a_inf;
  const int steps = static_cast<int>(100.0 / dt);
  const std::vector<std::pair<int, double>> cases = {{2, 1.0}, {3, 0.1}, {4, 0.05}};
  for (const auto& [dof, x0] : cases) {
    Vec6 eta0 = Vec6::Zero();
    eta0(dof) = x0;
    const Record ss = Simulate(m, db_.restoring, eta0, dt, steps, f.SsMemory());
    const Record ss_raw = Simulate(m, db_.restoring, eta0, dt, steps, g.SsMemory());
    const Record cv = Simulate(m, db_.restoring, eta0, dt, steps, f.ConvMemory());
    const double e = RmsDiff(ss.eta, cv.eta, dof);
    std::printf(
        "supply free decay DOF %d: RMS difference %.4f %% (with the database's low-frequency A "
        "as it is %.4f %%)\n",
        dof + 1, 100 * e, 100 * RmsDiff(ss_raw.eta, cv.eta, dof));
    EXPECT_LT(e, 0.01) << "DOF " << dof + 1;
  }
}

TEST_F(Barge, FreeDecayHeaveRollPitch) {
  const HydroDatabase& db = load_.database;
  ASSERT_TRUE(db.has_mass && db.has_restoring);
  const double dt = 0.05;
  Formulations f = Build(db, sys_, dt, 60.0, {});
  const Mat6 m = db.mass + db.added_mass_infinite;
  const int steps = static_cast<int>(100.0 / dt);
  const std::vector<std::pair<int, double>> cases = {{2, 1.0}, {3, 0.1}, {4, 0.1}};
  for (const auto& [dof, x0] : cases) {
    Vec6 eta0 = Vec6::Zero();
    eta0(dof) = x0;
    const Record ss = Simulate(m, db.restoring, eta0, dt, steps, f.SsMemory());
    const Record cv = Simulate(m, db.restoring, eta0, dt, steps, f.ConvMemory());
    const double e = RmsDiff(ss.eta, cv.eta, dof);
    std::printf("barge free decay DOF %d: RMS difference %.4f %%\n", dof + 1, 100 * e);
    EXPECT_LT(e, 0.01) << "DOF " << dof + 1;
  }
}

TEST_F(Barge, ForcedSurgeGivesPitchMoment) {
  const HydroDatabase& db = load_.database;
  const double dt = 0.05;
  Formulations f = Build(db, sys_, dt, 60.0, {});
  const std::function<Vec6(double)> nu = [](double t) {
    Vec6 v = Vec6::Zero();
    v(0) = 0.5 * std::sin(0.8 * t) + 0.3 * std::sin(1.2 * t + 0.4) + 0.2 * std::sin(0.5 * t);
    return v;
  };
  const int steps = static_cast<int>(100.0 / dt);
  const Record fs =
      Simulate(Mat6::Identity(), Mat6::Zero(), Vec6::Zero(), dt, steps, f.SsMemory(), &nu);
  const Record fc =
      Simulate(Mat6::Identity(), Mat6::Zero(), Vec6::Zero(), dt, steps, f.ConvMemory(), &nu);
  for (int i : {0, 4}) {
    const double e = RmsDiff(fs.mu, fc.mu, i);
    std::printf("barge forced surge mu_%d: RMS difference %.4f %%\n", i + 1, 100 * e);
    EXPECT_LT(e, 0.01) << "mu_" << i + 1;
  }
}

TEST_F(Barge, FrequencyResponseAgainstBargeSs) {
  std::optional<scenarios::hydro::StateSpaceRadiation> ss = load_.state_space;
  if (!ss) {
    auto r = scenarios::hydro::ReadStateSpaceRadiation(BargeStem() + ".ss");
    ASSERT_TRUE(r.ok()) << "barge.ss of the project data: " << r.error().ToString();
    ss = r.value();
  }
  const HydroDatabase& db = load_.database;
  const std::vector<std::pair<int, int>> pairs = {{2, 2}, {3, 3}, {4, 4}, {0, 0}, {0, 4}, {5, 5}};
  for (const auto& [i, j] : pairs) {
    double e_ours = 0.0;
    double e_ss = 0.0;
    double e_between = 0.0;
    double den = 0.0;
    for (std::size_t k = 0; k < db.omega_radps.size(); ++k) {
      const double w = db.omega_radps[k];
      if (w > 2.0) break;  // below the irregular frequencies, where both fits use the data
      const Cd data(db.damping[k](i, j),
                    w * (db.added_mass[k](i, j) - db.added_mass_infinite(i, j)));
      const Cd ours = sys_.FrequencyResponse(w)(i, j);
      const Cd theirs = -scenarios::hydro::StateSpaceFrequencyResponse(*ss, w)(i, j);
      e_ours += std::norm(ours - data);
      e_ss += std::norm(theirs - data);
      e_between += std::norm(ours - theirs);
      den += std::norm(data);
    }
    e_ours = std::sqrt(e_ours / den);
    e_ss = std::sqrt(e_ss / den);
    e_between = std::sqrt(e_between / den);
    std::printf("K%d%d vs data (0.05..2 rad/s): ours %.4f, barge.ss %.4f, between %.4f\n", i + 1,
                j + 1, e_ours, e_ss, e_between);
    EXPECT_LT(e_ours, 0.05);
    EXPECT_LT(e_between, e_ss + e_ours + 1e-12);
  }
}

}  // namespace
}  // namespace liftsim
