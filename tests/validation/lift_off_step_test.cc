// Issue 4 acceptance through rt_core's Step (rigging, contacts and vessel together):
//  - resting: a 25 t box on the deck of a floating OSV in calm water for 60 s moves less than
//    1 mm and the contact force equals its weight within 0.1 %; after lift-off (the winch hoists
//    it clear, then holds) the hoist carries the weight of box and hook block within 0.1 %;
//  - lift-off from a barge moving in waves: a quay crane lifts a box off the barge's deck; lifted
//    only a little, the barge's heave closes the gap again and contact events follow; lifted
//    well clear, none do.
// The hook block (2 t) hangs on 2 falls of 64 mm rope and carries the box by four 6 m slings
// to its top corners; the box starts at rest on the deck with the slings just slack (1 cm).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "liftsim/rt_core/box_hull.h"
#include "liftsim/rt_core/model_contacts.h"
#include "liftsim/rt_core/rigging/rigging_builders.h"
#include "liftsim/rt_core/step.h"
#include "liftsim/rt_core/vessel/nonlinear_hydrostatics.h"
#include "step_sim.h"
#include "validation_cranes.h"

namespace liftsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHookMass = 2000.0;

rigging::RiggingModel HookAndSlings(const Vec3& box_size_m) {
  return rigging::MakeFourSlingRigging(rigging::MakeWinch(0.5, 0.5, 2.0, 200.0), 2.6e8,
                                       0.02 * 2.6e8, 2, kHookMass, box_size_m, 6.0, 5e7,
                                       0.02 * 5e7);
}

BoxVesselSpec Osv() {
  BoxVesselSpec s;
  s.id = "osv";
  s.hull = {82.8, 19.2, 6.0, 8.0};
  s.p_VG = Vec3(0.0, 0.0, 1.3);
  s.radii_of_gyration_m = Vec3(6.72, 20.7, 20.7);
  s.damping_ratio = Vec6::Constant(0.05);
  s.mooring_stiffness = Vec3(4e4, 5.8e4, 2.7e7);
  s.gm_t_m = 2.144;
  s.gm_l_m = 103.6;
  return s;
}

using Sim = validation::StepSim;

// The crane on the OSV's deck, boom aft over the deck; the box on the deck below its tip.
Model BoxOnOsvDeck() {
  Model m;
  m.vessels.push_back(MakeBoxVessel(Osv(), m.water_density_kgpm3, m.gravity_mps2));
  CraneModel crane = validation::PedestalCrane(0, Vec3(-5.0, -4.0, 2.0));
  const Vec3 size(4.0, 4.0, 2.0);
  crane.rigging = HookAndSlings(size);
  m.cranes.push_back(crane);
  m.payloads.push_back(MakeBoxPayload("box", size, 25e3));
  // Slew 180 deg, luff 60 deg: the tip 1.5 + 30 cos 60 = 16.5 m aft of the slew axis.
  m.initial.cranes.push_back({kPi, 60 * kPi / 180, 0.0});  // paid out: just taut
  const double deck_z = 8.0 - 6.0;
  m.initial.payloads.push_back({true, 0, {Quat::Identity(), Vec3(-21.5, -4.0, deck_z + 1.0)}});
  m.contacts = MakeModelContacts(m, {0.2, 0.3});
  return m;
}

TEST(LiftOffStep, RestsOnTheDeckThenHangsWithItsWeight) {
  Sim sim(BoxOnOsvDeck());
  const double weight = 25e3 * sim.model.gravity_mps2;
  const Vec3 p0 = sim.state.payloads[0].X_WL.p_AB;
  double max_move = 0.0, force_sum = 0.0, force_worst = 0.0;
  int n = 0;
  while (sim.time() < 60.0 - 1e-9) {
    sim.StepOnce();
    max_move = std::max(max_move, (sim.state.payloads[0].X_WL.p_AB - p0).norm());
    if (sim.time() > 10.0) {
      const double f = sim.out.payloads[0].contact_force_W.z();
      force_sum += f;
      force_worst = std::max(force_worst, std::abs(f / weight - 1.0));
      ++n;
    }
  }
  const double force_mean = force_sum / n;
  std::printf(
      "resting 60 s: max displacement %.3g mm, mean contact force / m g - 1 = %.2e "
      "(worst step %.2e), slings %s\n",
      max_move * 1e3, force_mean / weight - 1.0, force_worst,
      sim.out.cranes[0].sling_slack[0] ? "slack" : "taut");
  EXPECT_LT(max_move, 1e-3);
  EXPECT_NEAR(force_mean / weight, 1.0, 1e-3);
  EXPECT_TRUE(sim.out.payloads[0].in_contact);

  // Lift-off: hoist at full speed for 6 s (about 2.5 m of rope on two falls), then hold.
  sim.inputs.cranes[0].hoist = 1.0;
  while (sim.time() < 66.0 - 1e-9)
    sim.StepOnce();
  sim.inputs.cranes[0].hoist = 0.0;
  double load_sum = 0.0;
  n = 0;
  bool touched = false;
  while (sim.time() < 96.0 - 1e-9) {
    sim.StepOnce();
    if (sim.time() > 70.0) touched = touched || sim.out.payloads[0].in_contact;
    if (sim.time() > 91.0) {
      load_sum += sim.out.cranes[0].hook_load_N;
      ++n;
    }
  }
  const double hung = (25e3 + kHookMass) * sim.model.gravity_mps2;
  const double clearance = sim.state.payloads[0].X_WL.p_AB.z() - p0.z();
  std::printf(
      "after lift-off: %.2f m clear, hook load / (m + m_hook) g - 1 = %.2e, rope "
      "tension x falls / hook load - 1 = %.1e\n",
      clearance, load_sum / n / hung - 1.0,
      2.0 * sim.out.cranes[0].tension_N / sim.out.cranes[0].hook_load_N - 1.0);
  EXPECT_FALSE(touched);
  EXPECT_GT(clearance, 0.5);
  EXPECT_NEAR(load_sum / n / hung, 1.0, 1e-3);
  EXPECT_TRUE(sim.out.cranes[0].brake_engaged);
}

// A quay crane (fixed base) over a 60 m x 20 m barge in regular 1 m, 8 s waves along it (it
// heaves and pitches; beam seas would roll it near resonance); a 10 t box on the
// barge's deck below the tip.
Model BoxOnBargeInWaves() {
  Model m;
  BoxVesselSpec barge;
  barge.id = "barge";
  barge.hull = {60.0, 20.0, 2.5, 5.0};
  barge.p_VG = Vec3(0.0, 0.0, 0.5);
  barge.radii_of_gyration_m = Vec3(7.0, 17.0, 18.0);
  barge.damping_ratio = Vec6::Constant(0.05);
  barge.mooring_stiffness = Vec3(2e4, 2e4, 1e7);
  VesselModel v = MakeBoxVessel(barge, m.water_density_kgpm3, m.gravity_mps2);
  // The box hull's wave loads: the incident-wave pressure over its wetted surface (nonlinear
  // Froude-Krylov and hydrostatics, vessel/nonlinear_hydrostatics.h).
  v.nonlinear_hydrostatics = MakeBoxNonlinearHydrostatics(barge.hull);
  v.p_WV_station = Vec3(16.5, 0.0, 0.0);
  m.vessels.push_back(v);
  CraneModel crane = validation::PedestalCrane(-1, Vec3(0.0, 0.0, 12.0));
  const Vec3 size(3.0, 3.0, 1.5);
  crane.rigging = HookAndSlings(size);
  for (rigging::SlingModel& s : crane.rigging.slings)
    s.length_m = 5.0;
  m.cranes.push_back(crane);
  m.payloads.push_back(MakeBoxPayload("box", size, 10e3));
  m.initial.cranes.push_back({0.0, 60 * kPi / 180, 0.0});
  m.initial.payloads.push_back({true, 0, {Quat::Identity(), Vec3(0.0, 0.0, 2.5 + 0.75)}});
  SeaEnvironment env;
  m.sea = MakeCalmSea(env);
  EXPECT_EQ(AddRegularWave({1.0, 8.0, 0.0, 0.0}, &m.sea), "");  // along the barge
  m.contacts = MakeModelContacts(m, {0.2, 0.3});
  return m;
}

struct LiftOff {
  double lift_off_s = -1.0;  // clear of the deck for 0.5 s after the hoist started, since then
  int events_after = 0;      // contact events after it
  double min_gap_m = 1e9;    // payload bottom above the deck, in the barge's frame
  double barge_heave_m = 0.0;
};

LiftOff LiftOffFromBarge(double hoist_s) {
  Sim sim(BoxOnBargeInWaves());
  LiftOff r;
  const double t_hoist = 10.0;
  double clear_since = -1.0;
  while (sim.time() < 80.0 - 1e-9) {
    const double t = sim.time();
    sim.inputs.cranes[0].hoist = t >= t_hoist && t < t_hoist + hoist_s ? 1.0 : 0.0;
    sim.StepOnce();
    const bool clear = !sim.out.payloads[0].in_contact && sim.out.contacts.num_points == 0;
    clear_since = clear ? (clear_since < 0.0 ? sim.time() : clear_since) : -1.0;
    if (t >= t_hoist && r.lift_off_s < 0.0 && clear_since >= 0.0 &&
        sim.time() - clear_since >= 0.5) {
      r.lift_off_s = sim.time();
    }
    if (r.lift_off_s >= 0.0 && sim.time() > r.lift_off_s) {
      r.events_after += sim.out.contacts.num_events;
      // The gap: the box's bottom above the barge's deck plane, below the box's centre.
      const RigidTransform& X_WV = sim.state.vessels[0].X_WV;
      const Vec3 p_VL = X_WV.q_AB.conjugate() * (sim.state.payloads[0].X_WL.p_AB - X_WV.p_AB);
      r.min_gap_m = std::min(r.min_gap_m, p_VL.z() - 0.75 - 2.5);
      r.barge_heave_m = std::max(r.barge_heave_m, std::abs(X_WV.p_AB.z()));
    }
  }
  return r;
}

TEST(LiftOffStep, BargeInWavesHitsTheLoadOnlyWhenTheGapCloses) {
  const LiftOff low = LiftOffFromBarge(1.5);    // about 0.35 m of lift
  const LiftOff high = LiftOffFromBarge(12.0);  // about 3 m
  std::printf(
      "barge lift-off: lifted a little: lift-off at %.2f s, min gap %.3f m, %d contact "
      "events after it; lifted clear: lift-off at %.2f s, min gap %.3f m, %d events after "
      "it (barge heave up to %.2f m)\n",
      low.lift_off_s, low.min_gap_m, low.events_after, high.lift_off_s, high.min_gap_m,
      high.events_after, high.barge_heave_m);
  ASSERT_GE(low.lift_off_s, 10.0);
  ASSERT_GE(high.lift_off_s, 10.0);
  EXPECT_GT(low.events_after, 0);
  EXPECT_EQ(high.events_after, 0);
}

}  // namespace
}  // namespace liftsim
