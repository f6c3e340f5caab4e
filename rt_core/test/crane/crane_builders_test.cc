#include "liftsim/rt_core/crane/crane_builders.h"

#include <gtest/gtest.h>

#include <cmath>

#include "liftsim/rt_core/crane/dynamics.h"
#include "liftsim/rt_core/crane_kinematics.h"

namespace liftsim::crane {
namespace {

// Solid box about its centre by a midpoint-rule volume integral of (y^2 + z^2) etc.
TEST(CraneBuilders, BoxInertiaMatchesAVolumeIntegral) {
  const BoxPart box{1200.0, Vec3(2.0, 3.0, 5.0), Vec3(1.0, -1.0, 0.5)};
  const int n = 40;
  Mat3 I = Mat3::Zero();
  const double dm = box.mass_kg / (n * n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 r((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5, (k + 0.5) / n - 0.5);
        const Vec3 p = r.cwiseProduct(box.size_m);
        I += dm * (p.squaredNorm() * Mat3::Identity() - p * p.transpose());
      }
  const SpatialInertia s = BoxInertia(box);
  EXPECT_NEAR(s.mass, 1200.0, 1e-12);
  EXPECT_TRUE(s.com.isApprox(box.p_center_m));
  EXPECT_TRUE(s.I_com.isApprox(I, 1e-3));  // midpoint rule error ~ 1/(12 n^2)
}

// A beam about its hinge: I_yy = m (L^2/3 + d^2/12), the slender-beam m L^2 / 3 plus the section.
TEST(CraneBuilders, BeamAboutItsFoot) {
  const BeamPart beam{30.0, 45e3, 2.0, 2.5};
  const Mat3 I_O = BeamInertia(beam).RotationalInertiaAtOrigin();
  EXPECT_NEAR(I_O(1, 1), 45e3 * (30.0 * 30.0 / 3.0 + 2.5 * 2.5 / 12.0), 1e-6);
  EXPECT_NEAR(I_O(2, 2), 45e3 * (30.0 * 30.0 / 3.0 + 2.0 * 2.0 / 12.0), 1e-6);
  EXPECT_NEAR(I_O(0, 0), 45e3 * (2.0 * 2.0 + 2.5 * 2.5) / 12.0, 1e-6);
}

TEST(CraneBuilders, BoomCraneStructure) {
  for (bool jib : {false, true}) {
    const BoomCraneParams p = ExampleOffshoreBoomCrane(jib);
    CraneTree t;
    ASSERT_EQ(BuildBoomCrane(p, &t), "");
    EXPECT_EQ(t.num_dofs, jib ? 3 : 2);
    EXPECT_EQ(t.num_bodies, jib ? 4 : 3);
    EXPECT_EQ(t.bodies[FindBody(t, "counterweight")].joint, JointType::kFixed);
    EXPECT_EQ(t.bodies[FindBody(t, "boom")].dof, 1);
    EXPECT_NEAR(
        TotalMass(t),
        p.house.mass_kg + p.counterweight.mass_kg + p.boom.mass_kg + (jib ? p.jib.mass_kg : 0.0),
        1e-9);
    EXPECT_GE(FindSite(t, "hoist"), 0);
    EXPECT_EQ(FindSite(t, "jib_tip") >= 0, jib);
  }
  BoomCraneParams no_cw = ExampleOffshoreBoomCrane(false);
  no_cw.counterweight.mass_kg = 0.0;
  CraneTree t;
  ASSERT_EQ(BuildBoomCrane(no_cw, &t), "");
  EXPECT_EQ(FindBody(t, "counterweight"), -1);
}

// The hoist tip from the tree's forward kinematics equals the closed form of crane_kinematics
// (HoistTipInBase), position and velocity, for the same geometry, with and without the jib.
TEST(CraneBuilders, HoistTipMatchesTheClosedFormKinematics) {
  for (bool with_jib : {false, true}) {
    const BoomCraneParams p = ExampleOffshoreBoomCrane(with_jib);
    CraneTree t;
    ASSERT_EQ(BuildBoomCrane(p, &t), "");
    CraneModel crane;
    crane.p_CF = p.p_CF;
    crane.boom_length_m = p.boom.length_m;
    crane.has_jib = with_jib;
    crane.jib_length_m = p.jib.length_m;
    CraneData data;
    const int tip = FindSite(t, "hoist");
    for (double slew : {-2.0, 0.0, 0.7}) {
      for (double luff : {0.1, 0.8, 1.3}) {
        CraneState s;
        s.slew = {slew, 0.05};
        s.luff = {luff, -0.02};
        s.jib = {with_jib ? -0.6 : 0.0, with_jib ? 0.03 : 0.0};
        JointVector q(t.num_dofs), qd(t.num_dofs);
        q.head<2>() << slew, luff;
        qd.head<2>() << 0.05, -0.02;
        if (with_jib) {
          q[2] = s.jib.position;
          qd[2] = s.jib.speed;
        }
        ForwardVelocity(t, Motion::Zero(), q, qd, &data);
        const TipKinematics k = HoistTipInBase(crane, s);
        // p_VT = X_VC p_CT (the example crane's C is only translated in V).
        EXPECT_TRUE(SitePosition(t, data, tip).isApprox(p.X_VC * k.p_CT, 1e-12));
        EXPECT_TRUE(SiteVelocity(t, data, tip).isApprox(k.v_CT_C, 1e-12));
      }
    }
  }
}

TEST(CraneBuilders, GantryStructureAndPortalInertia) {
  const GantryCraneParams p = ExampleGoliathCrane(true);
  CraneTree t;
  ASSERT_EQ(BuildGantryCrane(p, &t), "");
  EXPECT_EQ(t.num_dofs, 3);
  EXPECT_EQ(t.bodies[0].joint, JointType::kPrismatic);
  EXPECT_TRUE(t.bodies[0].axis.isApprox(Vec3::UnitX()));
  EXPECT_TRUE(t.bodies[2].axis.isApprox(Vec3::UnitY()));
  const SpatialInertia& portal = t.bodies[0].inertia;
  const double m = p.girder_mass_kg + 2.0 * p.leg_mass_kg;
  EXPECT_NEAR(portal.mass, m, 1e-6);
  // CoM height (m_g h + 2 m_l h/2) / m; symmetric in x and y.
  EXPECT_NEAR(portal.com.z(), (p.girder_mass_kg * p.height_m + p.leg_mass_kg * p.height_m) / m,
              1e-9);
  EXPECT_NEAR(portal.com.head<2>().norm(), 0.0, 1e-12);
  // Roll inertia about the rail level mid-span: girder (span^2 + d^2)/12 + h^2, legs
  // (w^2 + h^2)/12 + (span/2)^2 + (h/2)^2 each.
  const double h = p.height_m, s = p.span_m;
  const double Ixx =
      p.girder_mass_kg * ((s * s + p.girder_depth_m * p.girder_depth_m) / 12.0 + h * h) +
      2.0 * p.leg_mass_kg *
          ((p.leg_width_m * p.leg_width_m + h * h) / 12.0 + s * s / 4.0 + h * h / 4.0);
  EXPECT_NEAR(portal.RotationalInertiaAtOrigin()(0, 0), Ixx, 1e-6 * Ixx);
  EXPECT_GE(FindSite(t, "hoist2"), 0);
}

// A crane given no masses (a scenario without its structure) still has its tree: massless bodies
// transmit the hoist load to the base and its drives need only the load's torques.
TEST(CraneBuilders, MasslessBoomCraneBuilds) {
  CraneTree t;
  BoomCraneParams b = ExampleOffshoreBoomCrane(true);
  b.house.mass_kg = 0.0;
  b.counterweight.mass_kg = 0.0;
  b.boom.mass_kg = 0.0;
  b.jib.mass_kg = 0.0;
  b.boom.width_m = 0.0;  // no section needed without mass
  ASSERT_EQ(BuildBoomCrane(b, &t), "");
  EXPECT_EQ(TotalMass(t), 0.0);
  EXPECT_GE(FindSite(t, "hoist"), 0);
}

TEST(CraneBuilders, RejectsBadParameters) {
  CraneTree t;
  BoomCraneParams b = ExampleOffshoreBoomCrane(true);
  b.boom.length_m = -1.0;
  EXPECT_NE(BuildBoomCrane(b, &t).find("boom: length"), std::string::npos);
  b = ExampleOffshoreBoomCrane(true);
  b.jib.mass_kg = -1.0;
  EXPECT_NE(BuildBoomCrane(b, &t).find("jib: mass"), std::string::npos);
  b = ExampleOffshoreBoomCrane(false);
  b.house.size_m.x() = 0.0;
  EXPECT_NE(BuildBoomCrane(b, &t).find("house"), std::string::npos);
  b = ExampleOffshoreBoomCrane(false);
  b.X_VC.q_AB = Quat(2.0, 0.0, 0.0, 0.0);
  EXPECT_NE(BuildBoomCrane(b, &t).find("rotation"), std::string::npos);
  GantryCraneParams g = ExampleGoliathCrane(false);
  g.span_m = 0.0;
  EXPECT_NE(BuildGantryCrane(g, &t).find("span"), std::string::npos);
  g = ExampleGoliathCrane(true);
  g.trolley2.body.mass_kg = std::nan("");
  EXPECT_NE(BuildGantryCrane(g, &t).find("trolley2"), std::string::npos);
}

}  // namespace
}  // namespace liftsim::crane
