// Issue 4: a payload's impact under water moves the water with it. Through rt_core's Step, a
// dense, level 4 x 3 x 2 m box sinks onto the seabed (the contact stage's seabed plane); the
// impulse of the landing is the restitution law's for the body's effective mass, which in the
// water includes its heave added mass (DNV-RP-H103, the splash-zone model's A33):
//   J = (1 + e) v_n (m + A33)
// where the dry mass alone would give (1 + e) v_n m. With the contact stage holding it, the
// splash zone's own penalty seabed is off (one seabed, not two): at rest the contact force
// carries the submerged weight.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "liftsim/rt_core/box_hull.h"
#include "liftsim/rt_core/model_contacts.h"
#include "liftsim/rt_core/step.h"

namespace liftsim {
namespace {

TEST(SubmergedImpactStep, LandingImpulseIncludesTheAddedMass) {
  const double depth = 30.0, e = 0.5;
  Model m;
  m.sea.water_depth_m = depth;
  const Vec3 size(4.0, 3.0, 2.0);
  m.payloads.push_back(MakeBoxPayload("box", size, 2.0 * 1025.0 * size.prod()));
  m.contacts = MakeModelContacts(m, {e, 0.3}, true);
  ASSERT_EQ(FinalizeModel(&m), "");
  EXPECT_FALSE(m.payloads[0].splash.seabed_contact);
  State state{};
  // Level, its bottom 5 cm above the seabed, sinking at 0.8 m/s.
  state.payloads[0].X_WL.p_AB = Vec3(0.0, 0.0, -depth + 0.5 * size.z() + 0.05);
  state.payloads[0].v_WL_W = Vec3(0.0, 0.0, -0.8);
  Workspace ws = MakeWorkspace(m);
  Inputs in;
  Outputs out;
  double impulse = 0.0, v_n = 0.0, a33 = 0.0;
  for (int i = 0; i < 200 && impulse == 0.0; ++i) {
    Step(m, in, &state, &out, &ws);
    if (out.contacts.num_events > 0) {
      impulse = out.payloads[0].contact_force_W.z() * m.dt_s;
      v_n = std::abs(out.contacts.events[0].normal_velocity_mps);
      a33 = ws.splash[0].added_mass_L(2, 2);
    }
  }
  ASSERT_GT(impulse, 0.0) << "no landing";
  const double mass = m.payloads[0].mass_kg;
  const double wet = (1.0 + e) * v_n * (mass + a33);
  const double dry = (1.0 + e) * v_n * mass;
  std::printf(
      "landing at %.3f m/s: impulse %.6e N s, (1 + e) v (m + A33) %.6e N s (%+.3f %%), dry mass "
      "alone %.6e N s; A33 / m = %.3f\n",
      v_n, impulse, wet, 100 * (impulse / wet - 1), dry, a33 / mass);
  EXPECT_GT(a33 / mass, 0.1);  // the added mass matters for this flat box
  EXPECT_NEAR(impulse / wet, 1.0, 0.01);

  // Resting on the seabed: the contact force is the submerged weight (m - rho V) g.
  for (int i = 0; i < 20000; ++i)
    Step(m, in, &state, &out, &ws);
  const double submerged_weight = (mass - 1025.0 * size.prod()) * m.gravity_mps2;
  std::printf("at rest on the seabed: contact force %.6e N, submerged weight %.6e N\n",
              out.payloads[0].contact_force_W.z(), submerged_weight);
  EXPECT_NEAR(out.payloads[0].contact_force_W.z() / submerged_weight, 1.0, 1e-3);
  EXPECT_EQ(ws.splash[0].seabed_contacts, 0);
}

}  // namespace
}  // namespace liftsim
