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
