#include "liftsim/rt_core/crane_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace liftsim {
namespace {

CraneModel Crane() {
  CraneModel c;
  c.p_CF = Vec3(1.0, 0.0, 5.0);
  c.boom_length_m = 20.0;
  return c;
}

TEST(CraneKinematics, TipPositionAtKnownAngles) {
  CraneState s;
  s.slew.position = std::numbers::pi / 2;
  s.luff.position = std::numbers::pi / 6;
  const TipKinematics k = HoistTipInBase(Crane(), s);
  // Before slew: x = 1 + 20 cos 30 deg, z = 5 + 10; slewing 90 deg maps x to y.
  EXPECT_NEAR(k.p_CT.x(), 0.0, 1e-12);
  EXPECT_NEAR(k.p_CT.y(), 1.0 + 20.0 * std::cos(std::numbers::pi / 6), 1e-12);
  EXPECT_NEAR(k.p_CT.z(), 15.0, 1e-12);
}

// The analytic tip velocity equals the finite difference of the tip position.
TEST(CraneKinematics, TipVelocityMatchesFiniteDifference) {
  CraneState s;
  s.slew.position = 0.7;
  s.slew.speed = 0.05;
  s.luff.position = 0.9;
  s.luff.speed = -0.03;
  const double h = 1e-6;
  CraneState s2 = s;
  s2.slew.position += s.slew.speed * h;
  s2.luff.position += s.luff.speed * h;
  const Vec3 fd = (HoistTipInBase(Crane(), s2).p_CT - HoistTipInBase(Crane(), s).p_CT) / h;
  EXPECT_TRUE(HoistTipInBase(Crane(), s).v_CT_C.isApprox(fd, 1e-6));
}

// A gantry crane's tip is its trolley's hoist point; travel and trolley are not mixed up.
TEST(CraneKinematics, GantryTipIsTheTrolleysHoistPoint) {
  CraneModel c;
  c.kind = CraneKind::kGantry;
  c.gantry.height_m = 40.0;
  c.gantry.p_hoist_m = Vec3(0.5, -0.25, -2.0);
  CraneState s;
  s.travel = {12.0, 0.4};
  s.trolley = {-7.0, -0.2};
  s.slew.position = 1.0;  // unused by a gantry crane
  const TipKinematics k = HoistTipInBase(c, s);
  EXPECT_EQ(k.p_CT, Vec3(12.5, -7.25, 38.0));
  EXPECT_EQ(k.v_CT_C, Vec3(0.4, -0.2, 0.0));
}

}  // namespace
}  // namespace liftsim
