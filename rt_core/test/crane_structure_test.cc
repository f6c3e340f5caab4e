#include "liftsim/rt_core/crane_structure.h"

#include <gtest/gtest.h>

#include <cmath>

#include "liftsim/rt_core/box_hull.h"
#include "liftsim/rt_core/crane/dynamics.h"
#include "liftsim/rt_core/crane_kinematics.h"
#include "test_models.h"

namespace liftsim {
namespace {

CraneModel KnuckleCrane() {
  CraneModel c = testing::BasicCrane(0);
  c.has_jib = true;
  c.jib_length_m = 10.0;
  c.structure.house = {30e3, Vec3(8.0, 6.0, 5.0), Vec3(-1.0, 0.5, 2.5)};
  c.structure.counterweight = {20e3, Vec3(2.0, 5.0, 3.0), Vec3(-5.0, 0.0, 2.0)};
  c.structure.boom_mass_kg = 20e3;
  c.structure.boom_width_m = 2.0;
  c.structure.boom_depth_m = 2.5;
  c.structure.jib_mass_kg = 6e3;
  c.structure.jib_width_m = 1.0;
  c.structure.jib_depth_m = 1.2;
  return c;
}

TEST(CraneStructure, TreeHasTheDrivesAsDofsAndTheHoistAtTheTip) {
  CraneModel c = KnuckleCrane();
  ASSERT_EQ(BuildCraneTree(&c), "");
  EXPECT_EQ(c.tree.num_dofs, 3);
  ASSERT_GE(c.hoist_site, 0);
  CraneState s;
  s.slew = {0.4, 0.0};
  s.luff = {0.9, 0.0};
  s.jib = {-0.5, 0.0};
  crane::JointVector q, qd;
  CraneJointState(c, s, &q, &qd);
  EXPECT_EQ(q[kSlewDof], 0.4);
  EXPECT_EQ(q[kLuffDof], 0.9);
  EXPECT_EQ(q[kJibDof], -0.5);
  crane::CraneData data;
  crane::ForwardKinematics(c.tree, q, &data);
  const Vec3 p_VT = crane::SitePosition(c.tree, data, c.hoist_site);
  EXPECT_TRUE(p_VT.isApprox(c.X_VC * HoistTipInBase(c, s).p_CT, 1e-12));
}

// The composite's mass and centre: the parts' masses and their centres moved by slew and luff
// (house and counterweight turn with the slew; the beams' centres are at half their lengths).
TEST(CraneStructure, CompositeInertiaHasThePartsMassesAndCentre) {
  CraneModel c = KnuckleCrane();
  ASSERT_EQ(BuildCraneTree(&c), "");
  CraneState s;
  s.slew.position = 1.1;
  s.luff.position = 0.7;
  s.jib.position = -0.3;
  crane::CraneData scratch;
  const crane::SpatialInertia I = CraneCompositeInertia(c, s, &scratch);
  const CraneStructure& st = c.structure;
  EXPECT_DOUBLE_EQ(I.mass,
                   st.house.mass_kg + st.counterweight.mass_kg + st.boom_mass_kg + st.jib_mass_kg);
  const Eigen::AngleAxisd slew(1.1, Vec3::UnitZ());
  const Vec3 e_boom(std::cos(0.7), 0.0, std::sin(0.7));
  const Vec3 e_jib(std::cos(0.4), 0.0, std::sin(0.4));
  const Vec3 boom_c = c.p_CF + 0.5 * c.boom_length_m * e_boom;
  const Vec3 jib_c = c.p_CF + c.boom_length_m * e_boom + 0.5 * c.jib_length_m * e_jib;
  const Vec3 first_moment_C = st.house.mass_kg * st.house.p_center_m +
                              st.counterweight.mass_kg * st.counterweight.p_center_m +
                              st.boom_mass_kg * boom_c + st.jib_mass_kg * jib_c;
  const Vec3 com_V = c.X_VC * (slew * first_moment_C / I.mass);
  EXPECT_TRUE(I.com.isApprox(com_V, 1e-12)) << I.com.transpose() << " vs " << com_V.transpose();
}

CraneModel Goliath() {
  CraneModel c;
  c.id = "goliath";
  c.kind = CraneKind::kGantry;
  c.X_VC.p_AB = Vec3(-20.0, 0.0, 2.0);
  c.X_VC.q_AB = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  c.gantry.span_m = 16.0;
  c.gantry.height_m = 18.0;
  c.gantry.girder_mass_kg = 60e3;
  c.gantry.girder_width_m = 2.0;
  c.gantry.girder_depth_m = 2.5;
  c.gantry.leg_mass_kg = 20e3;
  c.gantry.leg_width_m = 1.5;
  c.gantry.trolley = {40e3, Vec3(4.0, 4.0, 2.0), Vec3(0.0, 0.5, 1.0)};
  c.gantry.p_hoist_m = Vec3(0.0, 0.0, -1.0);
  c.travel = {0.5, 0.2, -30.0, 30.0, true};
  c.trolley = {0.3, 0.1, -6.0, 6.0, true};
  return c;
}

// A gantry crane's tree: travel and trolley as its dofs, the hoist at the trolley's hoist point
// (the closed-form tip), its mass the portal's and the trolley's with the trolley where it is.
TEST(CraneStructure, GantryTreeHasTravelAndTrolleyAsDofs) {
  CraneModel c = Goliath();
  ASSERT_EQ(BuildCraneTree(&c), "");
  EXPECT_EQ(c.tree.num_dofs, 2);
  CraneState s;
  s.travel = {7.5, 0.2};
  s.trolley = {-3.0, -0.1};
  s.slew = {1.0, 1.0};  // a boom crane's drives are not a gantry's
  crane::JointVector q, qd;
  CraneJointState(c, s, &q, &qd);
  EXPECT_EQ(q[kTravelDof], 7.5);
  EXPECT_EQ(q[kTrolleyDof], -3.0);
  EXPECT_EQ(qd[kTravelDof], 0.2);
  EXPECT_EQ(qd[kTrolleyDof], -0.1);
  EXPECT_EQ(&CraneDrive(c, &s, kTravelDof), &s.travel);
  EXPECT_EQ(&CraneDrive(c, &s, kTrolleyDof), &s.trolley);
  EXPECT_EQ(&CraneDriveLimits(c, kTrolleyDof), &c.trolley);
  CraneCommand cmd;
  cmd.travel = 0.25;
  cmd.trolley = -0.5;
  cmd.slew = 1.0;
  EXPECT_EQ(CraneDriveCommand(c, cmd, kTravelDof), 0.25);
  EXPECT_EQ(CraneDriveCommand(c, cmd, kTrolleyDof), -0.5);
  crane::CraneData data;
  crane::ForwardKinematics(c.tree, q, &data);
  const Vec3 p_VT = crane::SitePosition(c.tree, data, c.hoist_site);
  EXPECT_TRUE(p_VT.isApprox(c.X_VC * HoistTipInBase(c, s).p_CT, 1e-12));
  const crane::SpatialInertia I = CraneCompositeInertia(c, s, &data);
  EXPECT_DOUBLE_EQ(I.mass, 60e3 + 2 * 20e3 + 40e3);
  // Portal centre (girder at height h, legs at h/2, symmetric) and the trolley's, in C.
  const Vec3 portal_C(7.5, 0.0, (60e3 * 18.0 + 2 * 20e3 * 9.0) / 100e3);
  const Vec3 trolley_C = Vec3(7.5, -3.0, 18.0) + c.gantry.trolley.p_center_m;
  const Vec3 com_V = c.X_VC * ((100e3 * portal_C + 40e3 * trolley_C) / 140e3);
  EXPECT_TRUE(I.com.isApprox(com_V, 1e-12)) << I.com.transpose() << " vs " << com_V.transpose();
  // Massless: allowed (a crane whose drives carry only the hoist's load).
  c.gantry.girder_mass_kg = c.gantry.leg_mass_kg = c.gantry.trolley.mass_kg = 0.0;
  EXPECT_EQ(BuildCraneTree(&c), "");
  c.gantry.span_m = 0.0;
  EXPECT_NE(BuildCraneTree(&c).find("span"), std::string::npos);
}

// The scenario's initial drive positions, by kind.
TEST(CraneStructure, InitialCraneStateHasTheGivenPositions) {
  InitialConditions::Crane ic;
  ic.slew_rad = 0.1;
  ic.luff_rad = 0.2;
  ic.paid_out_m = 30.0;
  ic.jib_rad = -0.3;
  ic.travel_m = 4.0;
  ic.trolley_m = -2.0;
  const CraneState s = InitialCraneState(ic);
  EXPECT_EQ(s.slew.position, 0.1);
  EXPECT_EQ(s.luff.position, 0.2);
  EXPECT_EQ(s.jib.position, -0.3);
  EXPECT_EQ(s.travel.position, 4.0);
  EXPECT_EQ(s.trolley.position, -2.0);
  EXPECT_EQ(s.rigging.winch.paid_out_m, 30.0);
  EXPECT_EQ(s.slew.speed, 0.0);
}

// FinalizeModel keeps the vessel's given mass properties for the whole (hull + cranes in their
// initial configuration) and gives the hull the rest; a crane heavier than its vessel is refused.
TEST(CraneStructure, FinalizeModelTakesTheCranesOutOfTheHull) {
  Model m = testing::FloatingCraneModel();
  m.cranes[0] = KnuckleCrane();
  m.cranes[0].payload_index = 0;
  ASSERT_EQ(FinalizeModel(&m), "");
  const VesselModel& v = m.vessels[0];
  EXPECT_EQ(v.num_cranes, 1);
  EXPECT_DOUBLE_EQ(v.crane_reference_inertia_V.mass, 76e3);
  EXPECT_TRUE((v.hull_rigid_body_mass + v.crane_reference_inertia_V.Matrix())
                  .isApprox(v.rigid_body_mass, 1e-12));
  EXPECT_TRUE((v.hull_mass - v.hull_rigid_body_mass).isApprox(v.added_mass, 1e-12));

  m.cranes[0].structure.boom_mass_kg = 2.0 * m.vessels[0].mass_kg;
  const std::string error = FinalizeModel(&m);
  EXPECT_NE(error.find("exceed the vessel"), std::string::npos) << error;
  m.cranes[0].structure.boom_mass_kg = -1.0;
  EXPECT_NE(FinalizeModel(&m).find("boom: mass"), std::string::npos);
}

}  // namespace
}  // namespace liftsim
