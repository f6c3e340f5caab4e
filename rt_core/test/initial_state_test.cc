#include <gtest/gtest.h>

#include <cmath>

#include "liftsim/rt_core/step.h"
#include "test_models.h"

namespace liftsim {
namespace {

// The hung load sinks and heels the vessel as hydrostatics says: z = -W / C33, and the heel of
// a load W at outreach d (to starboard, y_T = -d, heels to starboard: roll > 0) hung at height
// z_T above V's origin, for small angles: C44 phi = W (d + z_T phi), phi = W d / (C44 - W z_T)
// (REFERENCE.md: tan(phi) = w d / (Delta GM'), with GM' lowered by the load acting at the tip).
TEST(InitialState, VesselEquilibriumUnderHungLoad) {
  Model m = testing::FloatingCraneModel();
  m.initial.cranes[0].slew_rad = testing::Deg(-90.0);  // boom over the starboard side
  ASSERT_EQ(FinalizeModel(&m), "");
  const State s = MakeInitialState(m);
  Workspace ws = MakeWorkspace(m);
  Outputs out;
  CalcOutputs(m, s, Inputs{}, &out, &ws);
  const double weight = 50e3 * m.gravity_mps2;
  const VesselModel& v = m.vessels[0];
  // Tip position in V, the same at every heel.
  const Vec3 p_VT =
      s.vessels[0].X_WV.q_AB.conjugate() * (out.cranes[0].p_WT - s.vessels[0].X_WV.p_AB);
  ASSERT_LT(p_VT.y(), -20.0);
  const double roll = weight * -p_VT.y() / (v.restoring(3, 3) - weight * p_VT.z());
  EXPECT_NEAR(s.vessels[0].X_WV.p_AB.z(), -weight / v.restoring(2, 2), 1e-6);
  EXPECT_NEAR(out.vessels[0].rpy_WV.roll_rad, roll, 0.02 * roll);
  EXPECT_NEAR(out.vessels[0].rpy_WV.pitch_rad,
              weight * p_VT.x() / (v.restoring(4, 4) - weight * p_VT.z()), 1e-5);
  EXPECT_NEAR(out.cranes[0].tension_N, weight, 1e-6 * weight);
  EXPECT_DOUBLE_EQ(out.cranes[0].paid_out_m, 20.0);
}

}  // namespace
}  // namespace liftsim
