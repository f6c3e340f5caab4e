#include "liftsim/rt_core/vessel_dynamics.h"

#include <gtest/gtest.h>

#include "test_models.h"

namespace liftsim {
namespace {

VesselModel Finalized(VesselModel v) {
  Model m;
  m.vessels.push_back(v);
  EXPECT_EQ(FinalizeModel(&m), "");
  return m.vessels[0];
}

TEST(VesselDynamics, RestoringOfSmallHeelHeaveAndYawedVessel) {
  BoxVesselSpec spec = testing::OsvSpec();
  spec.mooring_stiffness.setZero();  // the yaw spring's moment would tilt with the heel
  const VesselModel v = Finalized(MakeBoxVessel(spec, 1025.0, 9.81));
  RigidTransform X;
  X.p_AB = Vec3(0, 0, -0.1);
  X.q_AB = QuatFromRollPitchYaw({0.01, 0.0, 0.0});
  Vec6 w = RestoringWrench(v, X);
  EXPECT_NEAR(w(2), 0.1 * v.restoring(2, 2), 1e-4 * v.restoring(2, 2));
  EXPECT_NEAR(w(3), -0.01 * v.restoring(3, 3), 1e-4 * v.restoring(3, 3));
  // Yawed 90 deg: the roll moment still acts about the vessel's own x axis.
  X.q_AB = QuatFromRollPitchYaw({0.01, 0.0, std::numbers::pi / 2});
  X.p_AB = Vec3::Zero();
  w = RestoringWrench(v, X);
  EXPECT_NEAR(w(3), -0.01 * v.restoring(3, 3), 1e-4 * v.restoring(3, 3));
  EXPECT_NEAR(w(4), 0.0, 1e-4 * v.restoring(3, 3));
}

// Second formulation: Newton-Euler about the CoG, translated to V's origin, must give the same
// accelerations as the body-frame equations at the origin (no added mass).
TEST(VesselDynamics, CoriolisMatchesNewtonEulerAboutCog) {
  VesselModel v = MakeBoxVessel(testing::OsvSpec(), 1025.0, 9.81);
  v.added_mass.setZero();
  v.p_VG = Vec3(1.5, -0.7, 2.0);
  v = Finalized(v);
  Vec6 nu;
  nu << 1.0, -0.5, 0.2, 0.03, -0.02, 0.05;
  Vec6 tau;
  tau << 1e5, -2e5, 3e5, 1e7, -4e6, 2e6;
  const Vec6 a = VesselAcceleration(v, nu, tau);

  const Vec3 r = v.p_VG;
  const Vec3 vo = nu.head<3>();
  const Vec3 w = nu.tail<3>();
  const Vec3 f = tau.head<3>();
  const Vec3 tau_g = tau.tail<3>() - r.cross(f);
  const Vec3 wdot = v.I_G_V.inverse() * (tau_g - w.cross(v.I_G_V * w));
  const Vec3 vg = vo + w.cross(r);
  const Vec3 vg_dot = f / v.mass_kg - w.cross(vg);  // body-frame derivative of v_G
  const Vec3 vo_dot = vg_dot - wdot.cross(r);
  EXPECT_TRUE(a.head<3>().isApprox(vo_dot, 1e-10));
  EXPECT_TRUE(a.tail<3>().isApprox(wdot, 1e-10));
}

}  // namespace
}  // namespace liftsim
