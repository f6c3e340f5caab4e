// SolveMotionRao, the interpolation it uses, and the rigid-body helpers, on synthetic databases
// with known answers.

#include "liftsim/scenarios/hydro/rao.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "liftsim/scenarios/hydro/rigid_body.h"

namespace liftsim::scenarios::hydro {
namespace {

constexpr double kPi = std::numbers::pi;
using C = std::complex<double>;

// Diagonal M, A(w) = a0 + a1 w, B(w) = b0 + b1 w, diagonal C, X(w, beta) = (1 + w) e^{i beta}
// per DOF times d + 1: every DOF decoupled, so xi_d = X_d / (-w^2 (M + A) + i w B + C).
HydroDatabase Synthetic(std::vector<double> headings_deg) {
  HydroDatabase db;
  db.source = "synthetic";
  db.has_mass = true;
  db.mass = Mat6::Identity() * 1000.0;
  db.has_restoring = true;
  db.restoring = Mat6::Identity() * 500.0;
  for (double w : {0.2, 0.6, 1.0}) {
    db.omega_radps.push_back(w);
    db.added_mass.push_back(Mat6::Identity() * (100.0 + 50.0 * w));
    db.damping.push_back(Mat6::Identity() * (10.0 + 20.0 * w));
  }
  db.excitation_omega_radps = db.omega_radps;
  for (double h : headings_deg)
    db.excitation_heading_rad.push_back(h * kPi / 180.0);
  for (double w : db.excitation_omega_radps) {
    for (double h : db.excitation_heading_rad) {
      Complex6 x;
      for (int d = 0; d < 6; ++d)
        x[d] = (d + 1.0) * (1.0 + w) * std::polar(1.0, h);
      db.excitation.push_back(x);
    }
  }
  return db;
}

TEST(SolveMotionRao, DecoupledSystemAtGridPoints) {
  const HydroDatabase db = Synthetic({-180, -90, 0, 90, 180});
  for (double w : {0.2, 0.6, 1.0}) {
    for (double h : {-90.0, 0.0, 90.0}) {
      auto xi = SolveMotionRao(db, w, h * kPi / 180.0);
      ASSERT_TRUE(xi.ok()) << xi.error().ToString();
      for (int d = 0; d < 6; ++d) {
        const C x = (d + 1.0) * (1.0 + w) * std::polar(1.0, h * kPi / 180.0);
        const C z = -w * w * (1000.0 + 100.0 + 50.0 * w) + C(0, w) * (10.0 + 20.0 * w) + 500.0;
        EXPECT_NEAR(std::abs((*xi)[d] - x / z), 0.0, 1e-12 * std::abs(x / z));
      }
    }
  }
}

TEST(SolveMotionRao, ExtraDampingAndLinearInterpolation) {
  const HydroDatabase db = Synthetic({-180, 0, 180});
  Mat6 extra = Mat6::Zero();
  extra(3, 3) = 40.0;
  const double w = 0.4;  // halfway between 0.2 and 0.6: A, B, X are the averages (linear in w)
  auto xi = SolveMotionRao(db, w, 0.0, extra);
  ASSERT_TRUE(xi.ok());
  const C z = -w * w * (1000.0 + 100.0 + 50.0 * w) + C(0, w) * (10.0 + 20.0 * w + 40.0) + 500.0;
  EXPECT_NEAR(std::abs((*xi)[3] - 4.0 * (1.0 + w) / z), 0.0, 1e-12);
  auto rad = InterpolateRadiation(db, w);
  ASSERT_TRUE(rad.ok());
  EXPECT_DOUBLE_EQ(rad->added_mass(0, 0), 120.0);
  EXPECT_DOUBLE_EQ(rad->damping(0, 0), 18.0);
}

TEST(Interpolation, HeadingsLinearAndPeriodic) {
  // Closed circle (-180..180): 170 .. 190 deg wraps through +-180.
  const HydroDatabase closed = Synthetic({-180, -90, 0, 90, 180});
  auto x = InterpolateExcitation(closed, 0.6, 45.0 * kPi / 180.0);
  ASSERT_TRUE(x.ok());
  // Linear between 0 and 90 deg of (1 + w) e^{i beta}: the chord midpoint.
  const C mid = 1.6 * 0.5 * (std::polar(1.0, 0.0) + std::polar(1.0, kPi / 2));
  EXPECT_NEAR(std::abs((*x)[0] - mid), 0.0, 1e-12);
  auto wrapped = InterpolateExcitation(closed, 0.6, 405.0 * kPi / 180.0);
  ASSERT_TRUE(wrapped.ok());
  EXPECT_NEAR(std::abs((*wrapped)[0] - mid), 0.0, 1e-12);
  // 0..270 in 90 deg steps: the gap 270..360 is one step wide, so it is periodic too.
  const HydroDatabase gap = Synthetic({0, 90, 180, 270});
  auto y = InterpolateExcitation(gap, 0.6, 315.0 * kPi / 180.0);
  ASSERT_TRUE(y.ok()) << y.error().ToString();
  const C mid2 = 1.6 * 0.5 * (std::polar(1.0, 1.5 * kPi) + std::polar(1.0, 0.0));
  EXPECT_NEAR(std::abs((*y)[0] - mid2), 0.0, 1e-12);
  // 0..90: a half-open fan; 135 deg is outside.
  const HydroDatabase fan = Synthetic({0, 45, 90});
  auto z = InterpolateExcitation(fan, 0.6, 135.0 * kPi / 180.0);
  ASSERT_FALSE(z.ok());
  EXPECT_NE(z.error().message.find("heading 135 deg is outside"), std::string::npos)
      << z.error().message;
  EXPECT_TRUE(InterpolateExcitation(fan, 0.6, -270.0 * kPi / 180.0).ok());  // = 90 deg
}

TEST(Interpolation, FrequencyOutsideTheDataIsAnError) {
  const HydroDatabase db = Synthetic({-180, 0, 180});
  for (double w : {0.1, 1.2}) {
    auto xi = SolveMotionRao(db, w, 0.0);
    ASSERT_FALSE(xi.ok());
    EXPECT_EQ(xi.error().file, "synthetic");
    EXPECT_NE(xi.error().message.find("outside the added mass and damping data (0.2..1 rad/s)"),
              std::string::npos)
        << xi.error().message;
  }
  EXPECT_TRUE(SolveMotionRao(db, 0.2, 0.0).ok());
  EXPECT_TRUE(SolveMotionRao(db, 1.0, 0.0).ok());
  EXPECT_FALSE(SolveMotionRao(db, -1.0, 0.0).ok());
  HydroDatabase no_mass = db;
  no_mass.has_mass = false;
  EXPECT_FALSE(SolveMotionRao(no_mass, 0.5, 0.0).ok());
  HydroDatabase no_restoring = db;
  no_restoring.has_restoring = false;
  EXPECT_FALSE(SolveMotionRao(no_restoring, 0.5, 0.0).ok());
  HydroDatabase no_excitation = db;
  no_excitation.excitation.clear();
  auto e = SolveMotionRao(no_excitation, 0.5, 0.0);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("no wave excitation"), std::string::npos);
}

TEST(WaveNumber, DeepAndFiniteDepth) {
  EXPECT_DOUBLE_EQ(WaveNumber(1.0, 9.81, std::numeric_limits<double>::infinity()), 1.0 / 9.81);
  // REFERENCE.md section 2: T 10 s, h 20 m -> k = 0.051826 1/m (with g = 9.81).
  EXPECT_NEAR(WaveNumber(2 * kPi / 10.0, 9.81, 20.0), 0.051826, 5e-7);
}

TEST(RigidBody, MassMatrixAndReferencePoint) {
  MassProperties p;
  p.mass_kg = 2.0;
  p.p_VG_m = Vec3(1.0, -2.0, 3.0);
  p.inertia_G_kgm2 = Vec3(10.0, 20.0, 30.0).asDiagonal();
  const Mat6 m = RigidBodyMassMatrix(p);
  // Parallel axis: I_O = I_G + m (|c|^2 I - c c^T).
  const Vec3& c = p.p_VG_m;
  const Mat3 io = p.inertia_G_kgm2 + 2.0 * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  EXPECT_TRUE((m.bottomRightCorner<3, 3>().isApprox(io, 1e-14)));
  EXPECT_TRUE(m.isApprox(m.transpose(), 1e-14));
  // The mass matrix at the CoG moved to V's origin is the same matrix.
  MassProperties at_g = p;
  at_g.p_VG_m = Vec3::Zero();
  EXPECT_TRUE(MatrixToOrigin(RigidBodyMassMatrix(at_g), c).isApprox(m, 1e-14));
  // Work is invariant: F_O . xi_O = F_P . xi_P.
  const Vec3 r(4.0, 1.0, -2.0);
  Complex6 f{C(1, 2), C(-1, 0), C(3, 1), C(0.5, 0), C(2, -1), C(1, 1)};
  Complex6 xi{C(0.1, 0), C(0, 0.2), C(-0.3, 0.1), C(0.01, 0), C(0, -0.02), C(0.03, 0.01)};
  const Mat6 h = MotionTransform(r);
  Complex6 xi_p;
  for (int i = 0; i < 6; ++i) {
    xi_p[i] = 0.0;
    for (int j = 0; j < 6; ++j)
      xi_p[i] += h(i, j) * xi[j];
  }
  const Complex6 f_o = ForceToOrigin(f, r);
  const Complex6 xi_o = MotionToOrigin(xi_p, r);
  C work_o = 0.0;
  C work_p = 0.0;
  for (int i = 0; i < 6; ++i) {
    work_o += f_o[i] * xi_o[i];
    work_p += f[i] * xi_p[i];
    EXPECT_NEAR(std::abs(xi_o[i] - xi[i]), 0.0, 1e-15);
  }
  EXPECT_NEAR(std::abs(work_o - work_p), 0.0, 1e-14);
  const Mat6 g = GravityRestoring(1000.0, Vec3(2.0, 3.0, -1.0), 10.0);
  EXPECT_DOUBLE_EQ(g(3, 3), 10000.0);
  EXPECT_DOUBLE_EQ(g(4, 4), 10000.0);
  EXPECT_DOUBLE_EQ(g(3, 5), 20000.0);
  EXPECT_DOUBLE_EQ(g(4, 5), 30000.0);
}

TEST(RigidBody, WavePhase) {
  // A wave travelling +x reaches x = 10 m later: its elevation there lags by k x.
  const C p = WavePhaseAt(Vec3(10.0, 0.0, 0.0), 0.1, 0.0);
  EXPECT_NEAR(std::arg(p), -1.0, 1e-15);
  const C q = WavePhaseAt(Vec3(0.0, 10.0, 0.0), 0.1, kPi / 2);
  EXPECT_NEAR(std::arg(q), -1.0, 1e-15);
}

}  // namespace
}  // namespace liftsim::scenarios::hydro
