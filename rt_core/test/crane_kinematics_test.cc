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

}  // namespace
}  // namespace liftsim
