// WAMIT readers and LoadWamit against the ITI Energy barge database (scenarios/data/hydro) and
// small files written here from the WAMIT manual's formats.

#include "liftsim/scenarios/hydro/wamit.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "liftsim/scenarios/hydro/rao.h"
#include "test_files.h"

namespace liftsim::scenarios::hydro {
namespace {

using testing::BargeStem;
using testing::ScratchDir;
using testing::WriteText;

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

// The barge's mass properties (FASTv7_NRELOffshrBsline5MW_Platform_ITIBarge4.dat): platform
// only, without the turbine.
MassProperties BargeMass() {
  MassProperties m;
  m.mass_kg = 5.452e6;
  m.p_VG_m = Vec3(0.0, 0.0, -0.281768);
  m.inertia_G_kgm2 = Vec3(726.9e6, 726.9e6, 1453.9e6).asDiagonal();
  return m;
}

WamitLoad LoadBarge(bool with_mass = true) {
  WamitOptions options;
  if (with_mass) options.mass = BargeMass();
  auto load = LoadWamit(BargeStem(), options);
  EXPECT_TRUE(load.ok()) << load.error().ToString();
  return *load;
}

// The grid point within 1e-5 (relative) of `value` (the periods are printed to 6 digits).
std::size_t IndexOf(const std::vector<double>& grid, double value) {
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (std::abs(grid[i] - value) < 1e-5 * std::max(1.0, std::abs(value))) return i;
  }
  ADD_FAILURE() << "no grid value " << value;
  return 0;
}

TEST(WamitBarge, GridsAreSortedAndComplete) {
  const WamitLoad load = LoadBarge();
  const HydroDatabase& db = load.database;
  ASSERT_EQ(db.omega_radps.size(), 100u);
  EXPECT_NEAR(db.omega_radps.front(), 0.05, 1e-6);
  EXPECT_NEAR(db.omega_radps.back(), 5.0, 1e-4);  // 2 pi / 1.25664 s
  for (std::size_t i = 1; i < db.omega_radps.size(); ++i) {
    EXPECT_GT(db.omega_radps[i], db.omega_radps[i - 1]);
  }
  ASSERT_EQ(db.excitation_omega_radps.size(), 100u);
  ASSERT_EQ(db.excitation_heading_rad.size(), 37u);
  EXPECT_NEAR(db.excitation_heading_rad.front(), -kPi, 1e-12);
  EXPECT_NEAR(db.excitation_heading_rad.back(), kPi, 1e-12);
  EXPECT_EQ(db.excitation.size(), 100u * 37u);
  EXPECT_TRUE(db.has_added_mass_zero);
  EXPECT_TRUE(db.has_added_mass_infinite);
  ASSERT_TRUE(load.state_space.has_value());
  EXPECT_EQ(load.files.size(), 4u);  // .1 .3 .hst .ss (no .4 or .frc in this set)
}

// Dimensional A and B against the raw lines of barge.1 (ULEN = 1):
// A = Abar rho, B = Bbar rho w, w = 2 pi / PER.
TEST(WamitBarge, AddedMassAndDampingMatchTheRawLines) {
  const HydroDatabase db = LoadBarge().database;
  struct Line {
    double per, abar, bbar;
    int i, j;
  };
  const Line lines[] = {
      {125.664, 2.920453e4, 3.226425e2, 2, 2},   // barge.1 line 25
      {6.28319, 1.496046e4, 5.129131e3, 2, 2},   // line 215
      {1.25664, 1.271407e4, 1.630128e-1, 2, 2},  // line 1015
      {6.28319, 1.443000e3, 2.063166e4, 0, 4},   // line 212 (surge-pitch, k = 4)
  };
  for (const Line& l : lines) {
    const double w = 2.0 * kPi / l.per;
    const std::size_t k = IndexOf(db.omega_radps, w);
    EXPECT_NEAR(db.added_mass[k](l.i, l.j), l.abar * kRho, 1e-9 * l.abar * kRho) << l.per;
    EXPECT_NEAR(db.damping[k](l.i, l.j), l.bbar * kRho * w, 1e-9 * l.bbar * kRho * w) << l.per;
  }
  // Pairs WAMIT did not list are zero (the barge's x-z and y-z planes of symmetry).
  EXPECT_EQ(db.added_mass[10](0, 2), 0.0);
  EXPECT_EQ(db.damping[10](2, 4), 0.0);
}

TEST(WamitBarge, ZeroAndInfiniteFrequencyLimits) {
  const HydroDatabase db = LoadBarge().database;
  // barge.1 lines 5 (PER = -1, 3 3) and 15 (PER = 0, 3 3), 7 and 17 (4 4).
  EXPECT_DOUBLE_EQ(db.added_mass_zero(2, 2), 2.880441e4 * kRho);
  EXPECT_DOUBLE_EQ(db.added_mass_infinite(2, 2), 1.817598e4 * kRho);
  EXPECT_DOUBLE_EQ(db.added_mass_zero(3, 3), 1.413279e6 * kRho);
  EXPECT_DOUBLE_EQ(db.added_mass_infinite(3, 3), 1.229522e6 * kRho);
  EXPECT_DOUBLE_EQ(db.added_mass_zero(3, 1), -1.295660e4 * kRho);
  // The lowest tabulated frequency (0.05 rad/s) is close to the zero-frequency limit.
  EXPECT_NEAR(db.added_mass.front()(2, 2), db.added_mass_zero(2, 2),
              0.02 * db.added_mass_zero(2, 2));
  EXPECT_NEAR(db.added_mass.front()(3, 3), db.added_mass_zero(3, 3),
              0.01 * db.added_mass_zero(3, 3));
}

// C33 = rho g Awp. The barge is 40 m x 40 m with a 10 m x 10 m moonpool, but barge.hst has
// Cbar33 = 1600 = 40 x 40: the hand-written .hst does not subtract the moonpool (1500 m^2 would
// be 6.7 % lower), while the displaced volume 6000 m^3 (PtfmVol0) does. C44 = rho g (Iwp + V z_B)
// matches the full square too (40^4 / 12 - 6000 * 2 = 201333; with the moonpool 200500).
TEST(WamitBarge, RestoringIsTheFullSquareWaterplanePlusGravity) {
  const WamitLoad load = LoadBarge();
  const Mat6& hst = load.hydrostatic_restoring;
  EXPECT_NEAR(hst(2, 2), kRho * kG * 1600.0, 0.01 * kRho * kG * 1600.0);
  EXPECT_GT(std::abs(hst(2, 2) - kRho * kG * 1500.0), 0.05 * kRho * kG * 1500.0);
  const double c44 = kRho * kG * (std::pow(40.0, 4) / 12.0 + 6000.0 * -2.0);
  EXPECT_NEAR(hst(3, 3), c44, 0.001 * c44);
  EXPECT_NEAR(hst(4, 4), c44, 0.001 * c44);
  // The loader adds -m g z_G (the .hst excludes it) to roll and pitch.
  const HydroDatabase& db = load.database;
  ASSERT_TRUE(db.has_restoring);
  const double gravity = -5.452e6 * kG * -0.281768;
  EXPECT_NEAR(db.restoring(3, 3), hst(3, 3) + gravity, 1e-6 * hst(3, 3));
  EXPECT_NEAR(db.restoring(4, 4), hst(4, 4) + gravity, 1e-6 * hst(4, 4));
  EXPECT_DOUBLE_EQ(db.restoring(2, 2), hst(2, 2));
  // Without mass properties the restoring is left out rather than given without gravity.
  const WamitLoad bare = LoadBarge(/*with_mass=*/false);
  EXPECT_FALSE(bare.database.has_restoring);
  EXPECT_FALSE(bare.database.has_mass);
  EXPECT_DOUBLE_EQ(bare.hydrostatic_restoring(2, 2), hst(2, 2));
}

TEST(WamitBarge, MassMatrixFromTheOptions) {
  const HydroDatabase db = LoadBarge().database;
  ASSERT_TRUE(db.has_mass);
  const double m = 5.452e6;
  const double zg = -0.281768;
  EXPECT_DOUBLE_EQ(db.mass(0, 0), m);
  EXPECT_DOUBLE_EQ(db.mass(0, 4), m * zg);   // m z_G
  EXPECT_DOUBLE_EQ(db.mass(1, 3), -m * zg);  // -m z_G
  EXPECT_NEAR(db.mass(3, 3), 726.9e6 + m * zg * zg, 1e-3);
  EXPECT_NEAR(db.mass(5, 5), 1453.9e6, 1e-3);
}

// The barge is square and symmetric about x = 0 and y = 0: a 90 deg turn maps waves from
// beta = 0 onto beta = 90 deg (X2(90) = X1(0), X4(90) = -X5(0), X3 equal), and the mirror x -> -x
// maps beta = 0 onto 180 deg (X1 and X5 change sign).
TEST(WamitBarge, ExcitationSymmetryOfTheSquareBarge) {
  const HydroDatabase db = LoadBarge().database;
  const auto nh = db.excitation_heading_rad.size();
  const std::size_t h0 = IndexOf(db.excitation_heading_rad, 0.0);
  const std::size_t h90 = IndexOf(db.excitation_heading_rad, kPi / 2);
  const std::size_t h180 = IndexOf(db.excitation_heading_rad, kPi);
  std::array<double, 6> max{};
  for (const auto& x : db.excitation) {
    for (int d = 0; d < 6; ++d)
      max[d] = std::max(max[d], std::abs(x[d]));
  }
  for (std::size_t k = 0; k < db.excitation_omega_radps.size(); ++k) {
    const Complex6& x0 = db.excitation[k * nh + h0];
    const Complex6& x90 = db.excitation[k * nh + h90];
    const Complex6& x180 = db.excitation[k * nh + h180];
    const double w = db.excitation_omega_radps[k];
    EXPECT_LT(std::abs(x0[0] - x90[1]), 1e-4 * max[0]) << w;
    EXPECT_LT(std::abs(x0[2] - x90[2]), 1e-4 * max[2]) << w;
    EXPECT_LT(std::abs(x0[4] + x90[3]), 1e-4 * max[4]) << w;
    EXPECT_LT(std::abs(x0[0] + x180[0]), 1e-6 * max[0]) << w;
    EXPECT_LT(std::abs(x0[4] + x180[4]), 1e-6 * max[4]) << w;
    EXPECT_LT(std::abs(x0[1]), 1e-6 * max[1]) << w;
    EXPECT_LT(std::abs(x90[0]), 1e-6 * max[0]) << w;
  }
  // Raw value: barge.3 line 1 (PER 125.664, BETA -180, mode 1): Re -6.338097e-08, Im -1.983066.
  const std::size_t hm180 = IndexOf(db.excitation_heading_rad, -kPi);
  const std::complex<double> x1 = db.excitation[0 * nh + hm180][0];
  EXPECT_NEAR(x1.imag(), -1.983066 * kRho * kG, 1e-9 * 1.983066 * kRho * kG);
}

// Long waves: heave follows the surface (RAO -> 1) whatever the heading.
TEST(WamitBarge, HeaveRaoTendsToOneInLongWaves) {
  const HydroDatabase db = LoadBarge().database;
  for (double beta_deg : {-180.0, -90.0, 0.0, 45.0, 90.0, 180.0}) {
    auto xi = SolveMotionRao(db, 0.05, beta_deg * kPi / 180.0);
    ASSERT_TRUE(xi.ok()) << xi.error().ToString();
    EXPECT_NEAR(std::abs((*xi)[2]), 1.0, 0.005) << beta_deg;
    EXPECT_NEAR(std::arg((*xi)[2]), 0.0, 0.005) << beta_deg;
  }
}

// The 30-state FDI fit in barge.ss against B(w) from barge.1. For HydroDyn's files
// C (i w I - A)^-1 B approximates -K(iw) = -(B(w) + i w (A(w) - A_inf)): the file's output C x is
// the memory force itself. Tolerance (loose, the fit is of modest order): where B_ii(w) is at least
// 20 % of its peak, |-Re H_ii - B_ii| <= 15 % of the peak, and the RMS of that error <= 8 %.
// Measured: surge/sway 6.5 % worst (3.4 % RMS), heave 12.1 % (6.6 %), roll/pitch 8.8 % (4.9 %),
// yaw 11.5 % (5.8 %).
TEST(WamitBarge, StateSpaceModelMatchesTheDamping) {
  const WamitLoad load = LoadBarge();
  const HydroDatabase& db = load.database;
  ASSERT_TRUE(load.state_space.has_value());
  const StateSpaceRadiation& ss = *load.state_space;
  EXPECT_EQ(ss.num_states(), 30);
  EXPECT_EQ(ss.states_per_dof, (std::array<int, 6>{6, 6, 2, 6, 6, 4}));
  // Stable, and zero at s = 0 is structural for this realisation (checked below at low w).
  Eigen::EigenSolver<Eigen::MatrixXd> eig(ss.a);
  for (int i = 0; i < ss.num_states(); ++i)
    EXPECT_LT(eig.eigenvalues()(i).real(), 0.0);
  for (int d = 0; d < 6; ++d) {
    double peak = 0.0;
    for (const Mat6& b : db.damping)
      peak = std::max(peak, b(d, d));
    double sum = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < db.omega_radps.size(); ++k) {
      const double b = db.damping[k](d, d);
      if (b < 0.2 * peak) continue;
      const auto h = StateSpaceFrequencyResponse(ss, db.omega_radps[k]);
      const double e = std::abs(-h(d, d).real() - b) / peak;
      EXPECT_LE(e, 0.15) << "DOF " << d + 1 << " at " << db.omega_radps[k] << " rad/s";
      sum += e * e;
      ++n;
    }
    ASSERT_GT(n, 10);
    EXPECT_LE(std::sqrt(sum / n), 0.08) << "DOF " << d + 1;
  }
  // The imaginary part follows -w (A(w) - A_inf) where heave damping peaks (0.5 rad/s).
  const std::size_t k = IndexOf(db.omega_radps, 0.5);
  const auto h = StateSpaceFrequencyResponse(ss, 0.5);
  const double ref = 0.5 * (db.added_mass[k](2, 2) - db.added_mass_infinite(2, 2));
  EXPECT_NEAR(-h(2, 2).imag(), ref, 0.2 * std::abs(ref));
  // Zero at s = 0 (no static memory force).
  const auto h0 = StateSpaceFrequencyResponse(ss, 1e-9);
  EXPECT_LT(std::abs(h0(2, 2)), 1e-3 * 6.4e6);
}

// ----------------------------------------------------------------------- small files, ULEN != 1

TEST(WamitFormats, UlenScalesEveryQuantity) {
  const std::string dir = ScratchDir();
  const double L = 2.0;
  WamitScaling s;
  s.ulen_m = L;
  WriteText(dir + "/t.1",
            "  -1.0  3  3  1.0\n"
            "   0.0  3  3  0.5\n"
            "  10.0  3  3  2.0  3.0\n"
            "  10.0  3  5  4.0  5.0\n"
            "  10.0  5  5  6.0  7.0\n"
            "   5.0  3  3  2.5  3.5\n"
            "   5.0  3  5  4.5  5.5\n"
            "   5.0  5  5  6.5  7.5\n");
  auto r = ReadWamit1(dir + "/t.1", s);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->omega_radps.size(), 2u);
  const double w10 = 2 * kPi / 10.0;
  EXPECT_DOUBLE_EQ(r->omega_radps[0], w10);
  EXPECT_DOUBLE_EQ(r->added_mass[0](2, 2), 2.0 * kRho * std::pow(L, 3));
  EXPECT_DOUBLE_EQ(r->added_mass[0](2, 4), 4.0 * kRho * std::pow(L, 4));
  EXPECT_DOUBLE_EQ(r->added_mass[0](4, 4), 6.0 * kRho * std::pow(L, 5));
  EXPECT_DOUBLE_EQ(r->damping[0](2, 2), 3.0 * kRho * std::pow(L, 3) * w10);
  EXPECT_DOUBLE_EQ(r->damping[0](4, 4), 7.0 * kRho * std::pow(L, 5) * w10);
  EXPECT_DOUBLE_EQ(r->added_mass_zero(2, 2), 1.0 * kRho * std::pow(L, 3));
  EXPECT_DOUBLE_EQ(r->added_mass_infinite(2, 2), 0.5 * kRho * std::pow(L, 3));
  EXPECT_EQ(r->pairs.size(), 3u);

  // .3: X = Xbar rho g L^m, m = 2 (forces), 3 (moments).
  WriteText(dir + "/t.3",
            "  10.0  0.0  3  1.0  0.0  1.0  0.0\n"
            "  10.0  0.0  5  2.0  90.0  0.0  2.0\n"
            "  10.0  90.0  3  1.0  0.0  1.0  0.0\n"
            "  10.0  90.0  5  2.0  90.0  0.0  2.0\n");
  auto x = ReadWamit3(dir + "/t.3", s);
  ASSERT_TRUE(x.ok()) << x.error().ToString();
  EXPECT_DOUBLE_EQ(x->values[0][2].real(), kRho * kG * L * L);
  EXPECT_DOUBLE_EQ(x->values[0][4].imag(), 2.0 * kRho * kG * L * L * L);
  EXPECT_TRUE(x->modes_present[2]);
  EXPECT_FALSE(x->modes_present[0]);

  // .hst: C = Cbar rho g L^k, k = 2 (33), 3 (35), 4 (55).
  WriteText(dir + "/t.hst", testing::FullHst("3 3 1.0\n3 5 2.0\n5 3 2.0\n5 5 3.0\n"));
  auto c = ReadWamitHst(dir + "/t.hst", s);
  ASSERT_TRUE(c.ok()) << c.error().ToString();
  EXPECT_DOUBLE_EQ((*c)(2, 2), kRho * kG * L * L);
  EXPECT_DOUBLE_EQ((*c)(2, 4), 2.0 * kRho * kG * L * L * L);
  EXPECT_DOUBLE_EQ((*c)(4, 4), 3.0 * kRho * kG * std::pow(L, 4));
}

// .4, written from the manual's format (same columns as .3): translations per metre of wave
// amplitude as they are, rotations divided by ULEN; headings and periods sorted.
TEST(WamitFormats, MotionRaoFile) {
  const std::string dir = ScratchDir();
  WriteText(dir + "/t.4",
            "  8.0   90.0  1  0.0  0.0  0.0  0.0\r\n"
            "  8.0   90.0  3  0.9  -10.0  0.8863269777  -0.1562833599\r\n"
            "  8.0   90.0  4  0.2  90.0  0.0  0.2\r\n"
            "  8.0  -90.0  1  0.0  0.0  0.0  0.0\r\n"
            "  8.0  -90.0  3  0.9  -10.0  0.8863269777  -0.1562833599\r\n"
            "  8.0  -90.0  4  0.2  -90.0  0.0  -0.2\r\n"
            " 16.0   90.0  1  0.0  0.0  0.0  0.0\r\n"
            " 16.0   90.0  3  1.0  0.0  1.0  0.0\r\n"
            " 16.0   90.0  4  0.1  90.0  0.0  0.1\r\n"
            " 16.0  -90.0  1  0.0  0.0  0.0  0.0\r\n"
            " 16.0  -90.0  3  1.0  0.0  1.0  0.0\r\n"
            " 16.0  -90.0  4  0.1  -90.0  0.0  -0.1\r\n");
  WamitScaling s;
  s.ulen_m = 10.0;
  auto r = ReadWamit4(dir + "/t.4", s);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  ASSERT_EQ(r->omega_radps.size(), 2u);
  EXPECT_DOUBLE_EQ(r->omega_radps[0], 2 * kPi / 16.0);  // ascending frequency
  ASSERT_EQ(r->heading_rad.size(), 2u);
  EXPECT_DOUBLE_EQ(r->heading_rad[0], -kPi / 2);  // ascending heading
  // [omega 0 = 16 s][heading 1 = +90]: heave 1, roll 0.1 / ULEN rad/m.
  const Complex6& v = r->values[0 * 2 + 1];
  EXPECT_DOUBLE_EQ(v[2].real(), 1.0);
  EXPECT_DOUBLE_EQ(v[3].imag(), 0.1 / 10.0);
  EXPECT_TRUE(r->modes_present[0]);
  EXPECT_FALSE(r->modes_present[4]);
  // LoadWamit puts a .4 into motion_rao, for validation.
  WriteText(dir + "/t.1", "  8.0  3  3  1.0  1.0\n 16.0  3  3  1.0  1.0\n");
  auto load = LoadWamit(dir + "/t", {});
  ASSERT_TRUE(load.ok()) << load.error().ToString();
  EXPECT_EQ(load->database.motion_rao.size(), 4u);
  EXPECT_DOUBLE_EQ(load->database.motion_rao[1][2].real(), 1.0);
}

TEST(WamitFormats, FrcFormTwoGivesTheMassMatrix) {
  const std::string dir = ScratchDir();
  WriteText(dir + "/b.frc",
            "test body, alternative form 2\n"
            " 1 1 1 0 0 0 0 0 0     IOPTN(1-9)\n"
            " 1025.0                RHO\n"
            " 0.0 0.0 -0.5          XCG YCG ZCG\n"
            " 1                     IMASS\n"
            " 1.0e6 0 0 0 -5.0e5 0\n"
            " 0 1.0e6 0 5.0e5 0 0\n"
            " 0 0 1.0e6 0 0 0\n"
            " 0 5.0e5 0 2.0e8 0 0\n"
            " -5.0e5 0 0 0 3.0e8 0\n"
            " 0 0 0 0 0 4.0e8\n"
            " 0                     IDAMP\n"
            " 0                     ISTIF\n"
            " 2                     NBETAH\n"
            " 0.0 90.0\n"
            " 1                     NFIELD\n"
            " 10.0 0.0 0.0\n");
  auto frc = ReadWamitFrc(dir + "/b.frc");
  ASSERT_TRUE(frc.ok()) << frc.error().ToString();
  EXPECT_EQ(frc->form, 2);
  EXPECT_TRUE(frc->has_mass_matrix);
  EXPECT_DOUBLE_EQ(frc->mass_matrix(4, 4), 3.0e8);
  EXPECT_DOUBLE_EQ(frc->p_G_m.z(), -0.5);
  EXPECT_FALSE(frc->has_external_damping);
  // With a .1 and .hst next to it, LoadWamit takes the mass and the CoG from the .frc.
  WriteText(dir + "/b.1", "  8.0  3  3  1.0  1.0\n");
  WriteText(dir + "/b.hst", testing::FullHst("3 3 100.0\n4 4 10.0\n5 5 10.0\n"));
  auto load = LoadWamit(dir + "/b", {});
  ASSERT_TRUE(load.ok()) << load.error().ToString();
  EXPECT_TRUE(load->database.has_mass);
  EXPECT_DOUBLE_EQ(load->database.mass(3, 3), 2.0e8);
  ASSERT_TRUE(load->database.has_restoring);
  EXPECT_NEAR(load->database.restoring(3, 3), 10.0 * kRho * kG + 1.0e6 * kG * 0.5, 1e-6);
}

TEST(WamitFormats, FrcFormOneNeedsTheMassFromTheOptions) {
  const std::string dir = ScratchDir();
  WriteText(dir + "/c.frc",
            "test body, alternative form 1\n"
            " 1 0 1 0 0 0 0 0 0     IOPTN(1-9)\n"
            " -1.0                  VCG\n"
            " 10.0 0.0 0.0\n"
            " 0.0 20.0 0.0\n"
            " 0.0 0.0 -5.0          XPRDCT\n"
            " 0                     NBETAH\n"
            " 0                     NFIELD\n");
  auto frc = ReadWamitFrc(dir + "/c.frc");
  ASSERT_TRUE(frc.ok()) << frc.error().ToString();
  EXPECT_EQ(frc->form, 1);
  EXPECT_DOUBLE_EQ(frc->vcg_m, -1.0);
  const Mat6 m = MassMatrixFromFrcForm1(*frc, 2.0e6, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(m(3, 3), 2.0e6 * 100.0);
  EXPECT_DOUBLE_EQ(m(4, 4), 2.0e6 * 400.0);
  EXPECT_DOUBLE_EQ(m(5, 5), -2.0e6 * 25.0);  // r |r| keeps the sign WAMIT allows for products
  EXPECT_DOUBLE_EQ(m(0, 4), 2.0e6 * -1.0);   // m z_G
  WriteText(dir + "/c.1", "  8.0  3  3  1.0  1.0\n");
  auto without = LoadWamit(dir + "/c", {});
  ASSERT_TRUE(without.ok());
  EXPECT_FALSE(without->database.has_mass);
  WamitOptions options;
  options.frc_mass_kg = 2.0e6;
  auto with = LoadWamit(dir + "/c", options);
  ASSERT_TRUE(with.ok());
  EXPECT_TRUE(with->database.has_mass);
  EXPECT_DOUBLE_EQ(with->database.mass(4, 4), 2.0e6 * 400.0);
}

TEST(WamitFormats, HeaderLineAndBlankLinesAreAccepted) {
  const std::string dir = ScratchDir();
  WriteText(dir + "/h.1", " WAMIT header line (NUMHDR = 1)\n\n  8.0  3  3  1.0  1.0\n\n");
  auto r = ReadWamit1(dir + "/h.1", {});
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->omega_radps.size(), 1u);
}

}  // namespace
}  // namespace liftsim::scenarios::hydro
