// ShipX/VERES readers and LoadVeres against the 82.8 m supply vessel (scenarios/data/hydro):
// the conventions established in veres.h and docs/hydro.md, checked against the vessel's
// hydrostatics (supply.hyd), the long-wave limits of the motions, and VERES's own motion RAOs
// (supply.re1) against RAOs solved from supply.re7 + supply.re8.

#include "liftsim/scenarios/hydro/veres.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "liftsim/scenarios/hydro/rao.h"
#include "test_files.h"

namespace liftsim::scenarios::hydro {
namespace {

using testing::SupplyStem;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
using Mat6c = Eigen::Matrix<std::complex<double>, 6, 6>;
using Vec6c = Eigen::Matrix<std::complex<double>, 6, 1>;

VeresLoad Load(bool tanks = false) {
  VeresOptions options;
  options.include_additional_matrices = tanks;
  auto load = LoadVeres(SupplyStem(), options);
  EXPECT_TRUE(load.ok()) << load.error().ToString();
  return *load;
}

TEST(VeresSupply, ReadsTheHeaderAndGrid) {
  auto re7 = ReadVeresRe7(SupplyStem() + ".re7");
  ASSERT_TRUE(re7.ok()) << re7.error().ToString();
  const VeresHeader& h = re7->header;
  EXPECT_EQ(h.version, 2);
  EXPECT_DOUBLE_EQ(h.water_density_kgpm3, 1025.0);
  EXPECT_NEAR(h.gravity_mps2, 9.81, 1e-6);
  EXPECT_NEAR(h.lpp_m, 82.8, 1e-4);
  EXPECT_NEAR(h.lcg_m, 5.3859196, 1e-7);
  EXPECT_EQ(h.num_speeds, 1);
  EXPECT_EQ(h.num_headings, 19);
  EXPECT_EQ(h.num_frequencies, 36);
  ASSERT_EQ(re7->heading_deg.size(), 19u);
  EXPECT_DOUBLE_EQ(re7->heading_deg.back(), 180.0);
  EXPECT_NEAR(re7->omega_radps.front(), 0.1047198, 1e-9);
  EXPECT_NEAR(re7->omega_radps.back(), 3.141593, 1e-9);
  EXPECT_NEAR(re7->speeds[0].x_motion_m, 5.38592, 1e-9);
  EXPECT_NEAR(re7->speeds[0].z_motion_m, 6.0, 1e-9);
  // supply.re7 line 12 and the first block (lines 20.., heading 0, 0.1047 rad/s).
  EXPECT_DOUBLE_EQ(re7->mass(0, 0), 0.63622085e7);
  EXPECT_DOUBLE_EQ(re7->mass(0, 4), 0.82708705e7);
  const auto& b = re7->at(0, 0, 0);
  EXPECT_DOUBLE_EQ(b.added_mass(2, 2), 0.19462218e8);
  EXPECT_DOUBLE_EQ(b.added_mass_additional(3, 3), 0.44201472e10);
  EXPECT_DOUBLE_EQ(b.damping(2, 2), 0.14566249e7);
  EXPECT_DOUBLE_EQ(b.restoring(2, 2), 0.13910359e8);
  EXPECT_DOUBLE_EQ(b.roll.linear, 0.83058977e5);
  EXPECT_DOUBLE_EQ(b.roll.quadratic, 0.22006764e8);
  EXPECT_DOUBLE_EQ(b.roll.linearized, 0.35464816e-1);
  auto re1 = ReadVeresTransferFunctions(SupplyStem() + ".re1");
  ASSERT_TRUE(re1.ok()) << re1.error().ToString();
  EXPECT_DOUBLE_EQ(re1->at(0, 0, 0)[0].imag(), -0.99354881);
  auto hyd = ReadVeresHyd(SupplyStem() + ".hyd");
  ASSERT_TRUE(hyd.ok()) << hyd.error().ToString();
  EXPECT_DOUBLE_EQ(hyd->displacement_t, 6362.21);  // the applied (starred) value
  EXPECT_DOUBLE_EQ(hyd->lcg_m, 36.014);
  EXPECT_DOUBLE_EQ(hyd->gm_transverse_m, 2.144);
  EXPECT_DOUBLE_EQ(hyd->waterplane_coefficient, 0.870);  // calculated
}

// Restoring and mass against supply.hyd (within 2 %): C33 = rho g Awp with Awp = Cw Lpp B,
// C44 = rho g V GMt = Delta g GMt, C55 = Delta g GMl at VERES's origin R (x = LCG); the mass
// matrix m = Delta, M44 = m (r44^2 + z_G^2) about the waterline point above the CoG.
TEST(VeresSupply, RestoringAndMassMatchTheHydrostatics) {
  auto re7 = ReadVeresRe7(SupplyStem() + ".re7");
  auto hyd = ReadVeresHyd(SupplyStem() + ".hyd");
  ASSERT_TRUE(re7.ok() && hyd.ok());
  const double rho = 1025.0;
  const double g = 9.81;
  const double delta = hyd->displacement_t * 1000.0;
  const Mat6& c = re7->at(0, 0, 0).restoring;
  const double awp = hyd->waterplane_coefficient * hyd->lpp_m * hyd->breadth_m;
  EXPECT_NEAR(c(2, 2), rho * g * awp, 0.02 * rho * g * awp);
  EXPECT_NEAR(c(3, 3), delta * g * hyd->gm_transverse_m, 0.02 * delta * g * hyd->gm_transverse_m);
  EXPECT_NEAR(c(4, 4), delta * g * hyd->gm_longitudinal_m,
              0.02 * delta * g * hyd->gm_longitudinal_m);
  const double zg = hyd->vcg_m - hyd->draught_m;
  EXPECT_NEAR(re7->mass(0, 0), delta, 0.001 * delta);
  EXPECT_NEAR(re7->mass(0, 4), delta * zg, 0.001 * delta * zg);
  EXPECT_NEAR(re7->mass(3, 3), delta * (hyd->r44_m * hyd->r44_m + zg * zg),
              0.002 * re7->mass(3, 3));
  EXPECT_NEAR(re7->mass(4, 4), delta * (hyd->r55_m * hyd->r55_m + zg * zg),
              0.002 * re7->mass(4, 4));
  EXPECT_NEAR(re7->mass(5, 5), delta * hyd->r66_m * hyd->r66_m, 0.002 * re7->mass(5, 5));
  // VERES's origin R is the CoG's longitudinal position: 41.4 - LCG(AP) = the header's 5.386 m.
  EXPECT_NEAR(hyd->lpp_m / 2 - hyd->lcg_m, re7->speeds[0].x_motion_m, 0.001);

  // Converted to V (midship, waterline, x forward): the same C33 and C44, and the mass matrix
  // with the CoG 5.386 m aft of midship and 1.3 m above the waterline.
  const VeresLoad load = Load();
  const HydroDatabase& db = load.database;
  EXPECT_NEAR(load.p_VR_m.x(), -5.38592, 1e-6);
  EXPECT_NEAR(load.p_VR_m.z(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(db.restoring(2, 2), c(2, 2));
  EXPECT_DOUBLE_EQ(db.restoring(3, 3), c(3, 3));
  const double m = re7->mass(0, 0);
  EXPECT_NEAR(db.mass(1, 5), m * -5.38592, 1e-6 * m);  // m x_G
  EXPECT_NEAR(db.mass(0, 4), m * zg, 1e-3 * m);        // m z_G
  // The waterplane centroid (LCF) is aft of the CoG: x_F = -C35 / C33 at V's origin.
  const double x_f = -db.restoring(2, 4) / db.restoring(2, 2);
  EXPECT_LT(x_f, -5.38592);
  EXPECT_GT(x_f, -41.4);
}

// Long waves (0.105 rad/s, the lowest frequency, k L = 0.09): the hull follows the surface.
// In V with e^{+iwt} and the wave referred to V's origin: heave -> 1, surge -> -i cos(beta),
// sway -> -i sin(beta) (the particle orbit), pitch -> i k cos(beta), roll -> -i k sin(beta)
// (the wave slope). Pitch is 2.8 % above the slope (dynamic amplification (w / w5)^2 ~ 2 %),
// roll 1.7 %; surge and sway are 0.65 % short of the orbit (strip theory: no surge added mass,
// the pressure decays over the draught, e^{-kT} = 0.993) and up to 1.2 % off at oblique headings.
// These limits fix the axes, the heading convention and the time dependence together: any one of
// them flipped alone changes a sign here.
TEST(VeresSupply, LongWaveLimitsInV) {
  const VeresLoad load = Load();
  const HydroDatabase& db = load.database;
  const double w = db.rao_omega_radps.front();
  const double k = w * w / db.gravity_mps2;
  for (double beta_deg = -180.0; beta_deg <= 180.0; beta_deg += 15.0) {
    const double b = beta_deg * kDeg;
    auto src = InterpolateSourceRao(db, w, b);
    ASSERT_TRUE(src.ok()) << src.error().ToString();
    Mat6 extra = Mat6::Zero();
    extra(3, 3) = load.ViscousRollDamping(0, b);
    auto solved = SolveMotionRao(db, w, b, extra);
    ASSERT_TRUE(solved.ok()) << solved.error().ToString();
    for (const Complex6* x : {&*src, &*solved}) {
      const Complex6& r = *x;
      const char* which = x == &*src ? "re1" : "solved";
      EXPECT_NEAR(std::abs(r[2] - 1.0), 0.0, 1e-3) << which << " heave at " << beta_deg;
      EXPECT_NEAR(std::abs(r[0] - std::complex<double>(0, -std::cos(b))), 0.0, 0.02)
          << which << " surge at " << beta_deg;
      EXPECT_NEAR(std::abs(r[1] - std::complex<double>(0, -std::sin(b))), 0.0, 0.02)
          << which << " sway at " << beta_deg;
      EXPECT_NEAR(std::abs(r[4] / k - std::complex<double>(0, std::cos(b))), 0.0, 0.04)
          << which << " pitch at " << beta_deg;
    }
    // Roll without the roll tanks (the default database): the wave slope.
    EXPECT_NEAR(std::abs((*solved)[3] / k - std::complex<double>(0, -std::sin(b))), 0.0, 0.03)
        << "solved roll at " << beta_deg;
  }
}

// The wave phase is referred to VERES's origin R (5.386 m aft of midship), not to midship or AP:
// after the shift to V's origin the long-wave heave has (almost) no phase, while a wrong reference
// would leave k x_R = 0.024 rad at 0.209 rad/s (k x_AP = 0.18 rad).
TEST(VeresSupply, WavePhaseIsReferredToTheMotionOrigin) {
  const HydroDatabase db = Load().database;
  const double w = db.rao_omega_radps[1];
  const double k = w * w / db.gravity_mps2;
  for (double beta_deg : {-180.0, -135.0, 135.0, 180.0, 0.0, 45.0}) {
    auto src = InterpolateSourceRao(db, w, beta_deg * kDeg);
    ASSERT_TRUE(src.ok());
    EXPECT_LT(std::abs(std::arg((*src)[2])), 0.2 * k * 5.38592) << beta_deg;
  }
}

// The time dependence is e^{+iwt}: RAOs solved with +i w B reproduce supply.re1, with -i w B
// (e^{-iwt}) they do not. Raw VERES axes, heave and pitch at the resonances.
TEST(VeresSupply, TimeDependenceIsPlusIOmegaT) {
  auto re7 = ReadVeresRe7(SupplyStem() + ".re7");
  auto re8 = ReadVeresTransferFunctions(SupplyStem() + ".re8");
  auto re1 = ReadVeresTransferFunctions(SupplyStem() + ".re1");
  ASSERT_TRUE(re7.ok() && re8.ok() && re1.ok());
  double worst_plus = 0.0;
  double worst_minus = 0.0;
  for (int iw = 0; iw < 36; ++iw) {
    const auto& b = re7->at(0, 0, iw);
    const double w = re7->omega_radps[static_cast<std::size_t>(iw)];
    Vec6c f;
    for (int d = 0; d < 6; ++d)
      f(d) = re8->at(0, 0, iw)[d];
    for (int sign : {+1, -1}) {
      const Mat6c z =
          (-w * w * (re7->mass + b.added_mass) + b.restoring).cast<std::complex<double>>() +
          std::complex<double>(0.0, sign * w) * b.damping.cast<std::complex<double>>();
      const Vec6c x = z.fullPivLu().solve(f);
      const double e = std::abs(x(2) - re1->at(0, 0, iw)[2]);
      (sign > 0 ? worst_plus : worst_minus) = std::max(sign > 0 ? worst_plus : worst_minus, e);
    }
  }
  EXPECT_LT(worst_plus, 1e-3);
  EXPECT_GT(worst_minus, 0.3);
}

struct Agreement {
  double peak = 0.0;            // largest |re1| over all frequencies and headings
  double worst_relative = 0.0;  // |solved - re1| / |re1|, where |re1| >= 1 % of the peak
  double worst_at_omega = 0.0;
  double worst_at_beta_deg = 0.0;
  double worst_of_peak = 0.0;  // |solved - re1| / peak, everywhere
};

// Solved vs .re1 at every frequency and the headings -180..180 deg (10 deg steps), per DOF.
std::array<Agreement, 6> Compare(const VeresLoad& load, bool viscous) {
  const HydroDatabase& db = load.database;
  struct Point {
    double w, beta_deg;
    Complex6 src, solved;
  };
  std::vector<Point> points;
  std::array<Agreement, 6> out{};
  for (double beta_deg = -180.0; beta_deg <= 180.0; beta_deg += 10.0) {
    const double b = beta_deg * kDeg;
    for (std::size_t iw = 0; iw < db.omega_radps.size(); ++iw) {
      const double w = db.omega_radps[iw];
      Mat6 extra = Mat6::Zero();
      if (viscous) extra(3, 3) = load.ViscousRollDamping(static_cast<int>(iw), b);
      auto s = InterpolateSourceRao(db, w, b);
      auto x = SolveMotionRao(db, w, b, extra);
      EXPECT_TRUE(s.ok() && x.ok());
      points.push_back({w, beta_deg, *s, *x});
      for (int d = 0; d < 6; ++d)
        out[d].peak = std::max(out[d].peak, std::abs((*s)[d]));
    }
  }
  for (const Point& p : points) {
    for (int d = 0; d < 6; ++d) {
      const double diff = std::abs(p.solved[d] - p.src[d]);
      out[d].worst_of_peak = std::max(out[d].worst_of_peak, diff / out[d].peak);
      if (std::abs(p.src[d]) < 0.01 * out[d].peak) continue;
      const double rel = diff / std::abs(p.src[d]);
      if (rel > out[d].worst_relative) {
        out[d].worst_relative = rel;
        out[d].worst_at_omega = p.w;
        out[d].worst_at_beta_deg = p.beta_deg;
      }
    }
  }
  return out;
}

void Print(const char* title, const std::array<Agreement, 6>& a) {
  const char* names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  std::printf("%s\n", title);
  for (int d = 0; d < 6; ++d) {
    std::printf(
        "  %-5s peak %.4g; worst %.3g of the value (at %.3f rad/s, %g deg), %.3g of the peak\n",
        names[d], a[d].peak, a[d].worst_relative, a[d].worst_at_omega, a[d].worst_at_beta_deg,
        a[d].worst_of_peak);
  }
}

// The validation: supply.re1 against RAOs solved from supply.re7 + supply.re8 with everything
// VERES used: the potential A, B, C, the roll tanks' additional matrices (the .out: NTANK = 2,
// passive free-surface tanks) and the viscous roll damping Bv1 + Bv2L (IVISC = 1, linearised at
// VERES's design wave amplitude of 5 m) from the .re7's roll lines. Every DOF, every period,
// headings -180..180 deg: within 1 % of the value wherever the value is at least 1 % of the
// DOF's peak, and within 0.1 % of the peak everywhere. Measured (printed by the test): heave and
// pitch agree to 1e-5 of the value, roll to 9e-4.
TEST(VeresSupply, SolvedRaosReproduceTheRe1) {
  const auto a = Compare(Load(/*tanks=*/true), /*viscous=*/true);
  Print("re1 vs solved (A+A_tank, B+B_tank+Bv1+Bv2L, C):", a);
  for (int d = 0; d < 6; ++d) {
    EXPECT_LT(a[d].worst_relative, 0.01) << "DOF " << d + 1;
    EXPECT_LT(a[d].worst_of_peak, 0.001) << "DOF " << d + 1;
  }
}

// Where the data disagrees with itself unless one knows what VERES added: roll. Heave and pitch
// need nothing beyond A, B, C; roll near its resonance (~0.5 rad/s) is set by damping that is not
// potential damping: without the viscous roll damping the solved roll peaks ~20x higher; without
// the tanks it is still far off (the tanks move the peak and add damping). The default database
// (tanks kept apart) agrees for heave and pitch only.
TEST(VeresSupply, RollNeedsTheViscousDampingAndTheTanks) {
  const VeresLoad plain = Load(/*tanks=*/false);
  const auto potential = Compare(plain, /*viscous=*/false);
  Print("re1 vs solved (potential A, B, C only):", potential);
  const auto viscous = Compare(plain, /*viscous=*/true);
  Print("re1 vs solved (potential + Bv1 + Bv2L, no tanks):", viscous);
  for (const auto* a : {&potential, &viscous}) {
    EXPECT_LT((*a)[2].worst_relative, 1e-3);
    EXPECT_LT((*a)[4].worst_relative, 1e-3);
  }
  EXPECT_GT(potential[3].worst_of_peak, 5.0);
  EXPECT_GT(viscous[3].worst_of_peak, 0.3);
}

// Port-starboard mirroring: heave, surge and pitch are symmetric in beta, sway, roll and yaw
// antisymmetric; VERES's 19 headings become 37 (-180..180 deg).
TEST(VeresSupply, MirroredHeadings) {
  const HydroDatabase db = Load().database;
  ASSERT_EQ(db.excitation_heading_rad.size(), 37u);
  EXPECT_NEAR(db.excitation_heading_rad.front(), -kPi, 1e-12);
  EXPECT_NEAR(db.excitation_heading_rad.back(), kPi, 1e-12);
  const double w = 0.5;
  for (double beta_deg : {30.0, 90.0, 150.0}) {
    auto p = InterpolateExcitation(db, w, beta_deg * kDeg);
    auto m = InterpolateExcitation(db, w, -beta_deg * kDeg);
    ASSERT_TRUE(p.ok() && m.ok());
    for (int d : {0, 2, 4})
      EXPECT_NEAR(std::abs((*p)[d] - (*m)[d]), 0.0, 1e-9 * std::abs((*p)[d]));
    for (int d : {1, 3, 5})
      EXPECT_NEAR(std::abs((*p)[d] + (*m)[d]), 0.0, 1e-9 * std::abs((*p)[d]));
  }
  VeresOptions one_side;
  one_side.mirror_port_starboard = false;
  auto load = LoadVeres(SupplyStem(), one_side);
  ASSERT_TRUE(load.ok());
  EXPECT_EQ(load->database.excitation_heading_rad.size(), 19u);
  EXPECT_FALSE(InterpolateExcitation(load->database, w, 45 * kDeg).ok());
  EXPECT_TRUE(InterpolateExcitation(load->database, w, -45 * kDeg).ok());
}

TEST(VeresSupply, HeadingConversion) {
  EXPECT_DOUBLE_EQ(VeresHeadingToV(0.0), -kPi);       // head sea
  EXPECT_DOUBLE_EQ(VeresHeadingToV(90.0), -kPi / 2);  // waves travelling to starboard
  EXPECT_DOUBLE_EQ(VeresHeadingToV(180.0), 0.0);      // following sea
  // The viscous roll damping of a V heading is VERES's at h = beta - 180 deg, mirrored.
  const VeresLoad load = Load();
  auto re7 = ReadVeresRe7(SupplyStem() + ".re7");
  ASSERT_TRUE(re7.ok());
  const int iw = 13;                          // 0.4833 rad/s
  const auto& beam = re7->at(0, 9, iw).roll;  // h = 90 deg
  EXPECT_DOUBLE_EQ(load.ViscousRollDamping(iw, -kPi / 2), beam.linear + beam.linearized);
  EXPECT_DOUBLE_EQ(load.ViscousRollDamping(iw, kPi / 2), beam.linear + beam.linearized);
  const auto& head = re7->at(0, 0, iw).roll;
  EXPECT_DOUBLE_EQ(load.ViscousRollDamping(iw, kPi), head.linear + head.linearized);
  const auto& h30 = re7->at(0, 3, iw).roll;  // h = 30 deg <-> beta = -150 or +150 deg
  EXPECT_NEAR(load.ViscousRollDamping(iw, 150 * kDeg), h30.linear + h30.linearized, 1e-6);
  EXPECT_TRUE(std::isnan(load.ViscousRollDamping(99, 0.0)));
}

}  // namespace
}  // namespace liftsim::scenarios::hydro
