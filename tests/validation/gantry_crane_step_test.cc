// Issue 4: a gantry (goliath) crane through rt_core's Step: its portal travels on rails, its
// trolley runs across the girder, both drives prescribed to the crane's tree (crane/dynamics.h).
// Independent references:
// - the drives' start forces are the moving masses times the acceleration (the load hangs
//   straight at the first step, so its wire pulls straight down), and at rest the rails carry
//   the weights;
// - while the load swings, each drive's force is the rate of change of the momentum it drives:
//   trolley force = m_trolley a_trolley + m_load a_load,y (trolley and load together), travel
//   force = (m_portal + m_trolley) a_travel + m_load a_load,x, with the load's acceleration from
//   its own velocity record (Newton's second law on the subsystem, not the crane's RNEA);
// - a block resting on the quay (a ground box) stays still under its weight, and hangs with it
//   after lift-off;
// - two trolleys on one portal (a goliath's upper and lower trolley) share one beam by the lever
//   rule, and the portal's travel force is the momentum change of everything it carries;
// - on a floating box, running the trolley across the deck heels the vessel as its restoring
//   matrix says for the moved centre of gravity, C [z roll pitch] = dM.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "liftsim/rt_core/box_hull.h"
#include "liftsim/rt_core/crane_structure.h"
#include "liftsim/rt_core/model_contacts.h"
#include "liftsim/rt_core/step.h"
#include "step_sim.h"
#include "validation_cranes.h"
#include "validation_vessels.h"

namespace liftsim {
namespace {

using Sim = validation::StepSim;

double PortalMass(const GantryGeometry& g) {
  return g.girder_mass_kg + 2.0 * g.leg_mass_kg;
}

// The goliath crane on the world, holding a 150 t block on 20 m of wire at mid-span.
Model ShipyardLift() {
  Model m;
  m.cranes.push_back(validation::GoliathCrane(-1, Vec3::Zero()));
  m.payloads.push_back(MakeBoxPayload("block", Vec3(12.0, 10.0, 4.0), 150e3));
  InitialConditions::Crane ic;
  ic.paid_out_m = 20.0;
  m.initial.cranes.push_back(ic);
  return m;
}

TEST(GantryCraneStep, AtRestTheRailsCarryTheWeightsAndTheDrivesNothing) {
  Sim sim(ShipyardLift());
  sim.Run(1);
  const CraneModel& c = sim.model.cranes[0];
  const CraneOutputs& o = sim.out.cranes[0];
  const double g = sim.model.gravity_mps2;
  const double crane_mass = PortalMass(c.gantry) + c.gantry.trolley.mass_kg;
  std::printf("at rest: hook load %.6e N (weight %.6e N), rails Fz %.6e N (statics %.6e N)\n",
              o.hook_load_N, 150e3 * g, o.base_force_C.z(), -(crane_mass * g + o.hook_load_N));
  EXPECT_NEAR(o.hook_load_N / (150e3 * g), 1.0, 1e-6);
  EXPECT_NEAR(o.base_force_C.z() / -(crane_mass * g + o.hook_load_N), 1.0, 1e-9);
  EXPECT_NEAR(o.travel_force_N, 0.0, 1e-9 * o.hook_load_N);
  EXPECT_NEAR(o.trolley_force_N, 0.0, 1e-9 * o.hook_load_N);
  // The hook hangs below the trolley's hoist point: (travel, trolley, height) + p_hoist.
  EXPECT_NEAR(sim.out.payloads[0].X_WL.p_AB.x(), 0.0, 1e-9);
  EXPECT_NEAR(sim.out.payloads[0].X_WL.p_AB.y(), 0.0, 1e-9);
  EXPECT_NEAR(o.radius_m, 0.0, 1e-12);
}

TEST(GantryCraneStep, StartForcesAreTheMovingMassesTimesTheAcceleration) {
  Sim sim(ShipyardLift());
  sim.inputs.cranes[0].travel = 1.0;
  sim.inputs.cranes[0].trolley = -1.0;
  sim.Run(1);
  const CraneModel& c = sim.model.cranes[0];
  const CraneOutputs& o = sim.out.cranes[0];
  const double m_trolley = c.gantry.trolley.mass_kg;
  const double travel = (PortalMass(c.gantry) + m_trolley) * c.travel.max_accel;
  const double trolley = -m_trolley * c.trolley.max_accel;
  std::printf("start: travel force %.6e N (M a %.6e N), trolley force %.6e N (m a %.6e N)\n",
              o.travel_force_N, travel, o.trolley_force_N, trolley);
  EXPECT_NEAR(o.travel_force_N / travel, 1.0, 1e-9);
  EXPECT_NEAR(o.trolley_force_N / trolley, 1.0, 1e-9);
  EXPECT_NEAR(o.travel_rate_mps, c.travel.max_accel * sim.model.dt_s, 1e-15);
  EXPECT_NEAR(o.trolley_rate_mps, -c.trolley.max_accel * sim.model.dt_s, 1e-15);
}

// Travel and trolley accelerate, run and stop while the block swings; at every step each drive's
// force equals the momentum change of what it drives. The step integrates semi-implicitly
// (velocities first, with the accelerations of the step's starting state), so the block's
// acceleration over a step is (v_next - v) / dt exactly.
TEST(GantryCraneStep, DriveForcesWhileTheLoadSwingsAreTheMomentumChangeTheyDrive) {
  Sim sim(ShipyardLift());
  const CraneModel& c = sim.model.cranes[0];
  const double dt = sim.model.dt_s;
  const double m_trolley = c.gantry.trolley.mass_kg;
  const double m_load = sim.model.payloads[0].mass_kg;
  const double m_travel = PortalMass(c.gantry) + m_trolley;
  double worst_trolley = 0.0, worst_travel = 0.0, peak_trolley = 0.0, peak_travel = 0.0;
  double max_swing = 0.0;
  const auto run = [&](double travel_cmd, double trolley_cmd, int steps) {
    sim.inputs.cranes[0].travel = travel_cmd;
    sim.inputs.cranes[0].trolley = trolley_cmd;
    for (int i = 0; i < steps; ++i) {
      const Vec3 v_load = sim.state.payloads[0].v_WL_W;
      const double v_travel = sim.state.cranes[0].travel.speed;
      const double v_trolley = sim.state.cranes[0].trolley.speed;
      sim.StepOnce();
      const Vec3 a_load = (sim.state.payloads[0].v_WL_W - v_load) / dt;
      const double a_travel = (sim.state.cranes[0].travel.speed - v_travel) / dt;
      const double a_trolley = (sim.state.cranes[0].trolley.speed - v_trolley) / dt;
      const CraneOutputs& o = sim.out.cranes[0];
      const double trolley = m_trolley * a_trolley + m_load * a_load.y();
      const double travel = m_travel * a_travel + m_load * a_load.x();
      worst_trolley = std::max(worst_trolley, std::abs(o.trolley_force_N - trolley));
      worst_travel = std::max(worst_travel, std::abs(o.travel_force_N - travel));
      peak_trolley = std::max(peak_trolley, std::abs(o.trolley_force_N));
      peak_travel = std::max(peak_travel, std::abs(o.travel_force_N));
      max_swing = std::max(max_swing, std::hypot(o.offlead_rad, o.sidelead_rad));
    }
  };
  run(1.0, 0.6, 8000);  // accelerate and run (travel to 0.5 m/s, trolley to 0.3 m/s)
  run(0.0, 0.0, 8000);  // stop: the block swings on
  run(-0.5, 1.0, 6000);
  std::printf(
      "swinging load (up to %.3f deg): trolley force vs momentum change %.2e N of %.3e N peak, "
      "travel %.2e N of %.3e N peak\n",
      max_swing * 180.0 / std::numbers::pi, worst_trolley, peak_trolley, worst_travel, peak_travel);
  EXPECT_GT(max_swing, 0.005);  // test premise: the block does swing
  EXPECT_GT(peak_trolley, 1.5 * m_trolley * c.trolley.max_accel);  // the swing loads the drive
  EXPECT_LT(worst_trolley, 1e-9 * peak_trolley);
  EXPECT_LT(worst_travel, 1e-9 * peak_travel);
}

// A goliath with two trolleys under one portal (crane 1's trolley runs on crane 0's portal, 4 m
// lower), both hoists holding one 200 t beam at points 8 m and 12 m either side of its centre of
// gravity, the trolleys straight above them.
Model TandemLift() {
  Model m;
  CraneModel upper = validation::GoliathCrane(-1, Vec3::Zero());
  CraneModel lower = upper;
  lower.id = "goliath_lower";
  lower.portal_crane = 0;
  lower.gantry.girder_mass_kg = lower.gantry.leg_mass_kg = 0.0;
  lower.gantry.height_m = 46.0;
  lower.gantry.trolley.mass_kg = 40e3;
  lower.travel = DriveLimits{};  // unused: the portal is crane 0's
  upper.rigging.p_LA = Vec3(0.0, -8.0, 1.5);
  lower.rigging.p_LA = Vec3(0.0, 12.0, 1.5);
  m.cranes = {upper, lower};
  m.payloads.push_back(MakeBoxPayload("beam", Vec3(3.0, 30.0, 3.0), 200e3));
  InitialConditions::Crane ic;
  ic.travel_m = 5.0;
  ic.trolley_m = -8.0;
  ic.paid_out_m = 20.0;
  m.initial.cranes.push_back(ic);
  ic.trolley_m = 12.0;
  ic.paid_out_m = 16.0;  // the same height below both hoist points
  m.initial.cranes.push_back(ic);
  return m;
}

TEST(GantryCraneStep, TwoTrolleysOnOnePortalShareTheLoadByTheLeverRule) {
  Sim sim(TandemLift());
  sim.Run(1);
  const double g = sim.model.gravity_mps2;
  const RigidTransform& X_WL = sim.state.payloads[0].X_WL;
  // Vertical wires: T1 + T2 = W and T1 x1 = T2 x2 about the centre of gravity, with the
  // attachment points' horizontal distances from it as they hang.
  const double x1 = std::abs((X_WL.q_AB * sim.model.cranes[0].rigging.p_LA).y());
  const double x2 = std::abs((X_WL.q_AB * sim.model.cranes[1].rigging.p_LA).y());
  const double W = 200e3 * g;
  const double t1 = W * x2 / (x1 + x2), t2 = W * x1 / (x1 + x2);
  const CraneOutputs& o1 = sim.out.cranes[0];
  const CraneOutputs& o2 = sim.out.cranes[1];
  std::printf("tandem: T1 %.6e N (lever rule %.6e), T2 %.6e N (%.6e), beam tilt %.2e rad\n",
              o1.hook_load_N, t1, o2.hook_load_N, t2, sim.out.payloads[0].rpy_WL.roll_rad);
  EXPECT_NEAR(o1.hook_load_N / t1, 1.0, 1e-4);
  EXPECT_NEAR(o2.hook_load_N / t2, 1.0, 1e-4);
  EXPECT_NEAR(t1 / W, 0.6, 0.01);  // test premise: 12 / 20 of the weight on the upper hoist
}

// The portal's travel drive moves both trolleys (the second trolley's own travel command is not
// a drive); its force is the momentum change of the portal, both trolleys and the beam.
TEST(GantryCraneStep, OnePortalCarriesBothTrolleysAndTheirLoad) {
  Sim sim(TandemLift());
  const CraneModel& upper = sim.model.cranes[0];
  const CraneModel& lower = sim.model.cranes[1];
  const double dt = sim.model.dt_s;
  const double m_moving =
      PortalMass(upper.gantry) + upper.gantry.trolley.mass_kg + lower.gantry.trolley.mass_kg;
  sim.inputs.cranes[0].travel = 1.0;
  sim.inputs.cranes[1].travel = -1.0;  // ignored: crane 1 has no travel drive of its own
  sim.Run(1);
  const double start = m_moving * upper.travel.max_accel;
  std::printf("tandem start: portal travel force %.6e N (M a %.6e N)\n",
              sim.out.cranes[0].travel_force_N, start);
  EXPECT_NEAR(sim.out.cranes[0].travel_force_N / start, 1.0, 1e-9);
  EXPECT_EQ(sim.out.cranes[1].travel_force_N, 0.0);
  double worst = 0.0, peak = 0.0;
  for (int i = 0; i < 12000; ++i) {
    if (i == 6000) sim.inputs.cranes[0].travel = 0.0;
    const Vec3 v_load = sim.state.payloads[0].v_WL_W;
    const double v_travel = sim.state.cranes[0].travel.speed;
    sim.StepOnce();
    ASSERT_EQ(sim.state.cranes[1].travel.position, sim.state.cranes[0].travel.position);
    const double a_load = (sim.state.payloads[0].v_WL_W - v_load).x() / dt;
    const double a_travel = (sim.state.cranes[0].travel.speed - v_travel) / dt;
    const double expected = m_moving * a_travel + 200e3 * a_load;
    worst = std::max(worst, std::abs(sim.out.cranes[0].travel_force_N - expected));
    peak = std::max(peak, std::abs(sim.out.cranes[0].travel_force_N));
  }
  std::printf("tandem travel: force vs momentum change %.2e N of %.3e N peak; travelled %.3f m\n",
              worst, peak, sim.state.cranes[0].travel.position - 5.0);
  EXPECT_GT(sim.state.cranes[0].travel.position - 5.0, 2.0);
  EXPECT_LT(worst, 1e-9 * peak);
}

// The same beam resting on the quay with both hoists just taut (the rails at the quay's top): the
// DAF's static reference is the load share of lifting it off from there, the lever rule, even
// though the two hoist points (and so the just-taut lengths) differ by 4 m.
TEST(GantryCraneStep, JustTautHoistsOfARestingLoadHaveTheLeverRulesStaticLoads) {
  Model m = TandemLift();
  for (InitialConditions::Crane& ic : m.initial.cranes)
    ic.paid_out_m = 0.0;  // just taut
  m.initial.payloads.push_back({true, -1, {Quat::Identity(), Vec3(5.0, 0.0, 1.5)}});
  GroundBox quay;
  quay.id = "quay";
  quay.X_WS.p_AB = Vec3(0.0, 0.0, -5.0);
  quay.size_m = Vec3(200.0, 100.0, 10.0);
  m.contacts = MakeModelContacts(m, {0.2, 0.3}, true, {quay});
  Sim sim(std::move(m));
  sim.Run(1);
  const double W = 200e3 * sim.model.gravity_mps2;
  const double s1 = sim.out.cranes[0].static_load_N, s2 = sim.out.cranes[1].static_load_N;
  std::printf("just taut on the quay: static loads %.6e N and %.6e N (lever rule %.6e, %.6e)\n", s1,
              s2, 0.6 * W, 0.4 * W);
  EXPECT_NEAR(s1 / (0.6 * W), 1.0, 1e-3);
  EXPECT_NEAR(s2 / (0.4 * W), 1.0, 1e-3);
  sim.Run(1000);
  EXPECT_TRUE(sim.out.payloads[0].in_contact);
  EXPECT_LT(sim.out.cranes[0].hook_load_N, 1e-3 * W);  // resting: the ropes just taut
}

// Sharing a portal needs the same rails, an owner that comes first, and one set of portal masses.
TEST(GantryCraneStep, ASharedPortalIsChecked) {
  Model m = TandemLift();
  m.cranes[1].X_VC.p_AB.x() = 1.0;
  EXPECT_NE(FinalizeModel(&m).find("rails"), std::string::npos);
  m = TandemLift();
  m.cranes[1].gantry.girder_mass_kg = 1e3;
  EXPECT_NE(FinalizeModel(&m).find("massless"), std::string::npos);
  m = TandemLift();
  m.initial.cranes[1].travel_m = 4.0;
  EXPECT_NE(FinalizeModel(&m).find("initial travel"), std::string::npos);
  m = TandemLift();
  m.cranes[1].portal_crane = 1;
  EXPECT_NE(FinalizeModel(&m).find("before"), std::string::npos);
  m = TandemLift();
  EXPECT_EQ(FinalizeModel(&m), "");
}

// The goliath on a quay (rails at the quay's top, z = 3 m) over a 150 t block resting on it,
// its single wire just taut to the block's top centre; the quay a ground box of the world.
Model BlockOnTheQuay() {
  Model m;
  CraneModel c = validation::GoliathCrane(-1, Vec3(0.0, 0.0, 3.0));
  c.rigging.p_LA = Vec3(0.0, 0.0, 2.0);
  m.cranes.push_back(c);
  m.payloads.push_back(MakeBoxPayload("block", Vec3(12.0, 10.0, 4.0), 150e3));
  m.initial.cranes.push_back({});  // paid out: just taut
  m.initial.payloads.push_back({true, -1, {Quat::Identity(), Vec3(0.0, 0.0, 5.0)}});
  GroundBox quay;
  quay.id = "quay";
  quay.X_WS.p_AB = Vec3(0.0, 20.0, -2.0);
  quay.size_m = Vec3(200.0, 100.0, 10.0);
  m.contacts = MakeModelContacts(m, {0.2, 0.3}, true, {quay});
  return m;
}

TEST(GantryCraneStep, RestsOnTheQuayThenHangsWithItsWeight) {
  Sim sim(BlockOnTheQuay());
  const double weight = 150e3 * sim.model.gravity_mps2;
  const Vec3 p0 = sim.state.payloads[0].X_WL.p_AB;
  double max_move = 0.0, force_sum = 0.0;
  int n = 0;
  while (sim.time() < 60.0 - 1e-9) {
    sim.StepOnce();
    max_move = std::max(max_move, (sim.state.payloads[0].X_WL.p_AB - p0).norm());
    if (sim.time() > 10.0) {
      force_sum += sim.out.payloads[0].contact_force_W.z();
      ++n;
    }
  }
  std::printf("on the quay 60 s: max displacement %.3g mm, mean contact force / m g - 1 = %.2e\n",
              max_move * 1e3, force_sum / n / weight - 1.0);
  EXPECT_LT(max_move, 1e-3);
  EXPECT_NEAR(force_sum / n / weight, 1.0, 1e-3);
  EXPECT_TRUE(sim.out.payloads[0].in_contact);
  // Lift-off: hoist for 6 s, hold 30 s.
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
  const double clearance = sim.state.payloads[0].X_WL.p_AB.z() - p0.z();
  std::printf("after lift-off: %.2f m clear, hook load / m g - 1 = %.2e\n", clearance,
              load_sum / n / weight - 1.0);
  EXPECT_FALSE(touched);
  EXPECT_GT(clearance, 0.5);
  EXPECT_NEAR(load_sum / n / weight, 1.0, 1e-3);
}

// A deck gantry across the box OSV's deck (rails along x at 20 m aft, span 16 m, trolley 18 m
// above the deck, 40 t): the trolley runs 6 m to +y (port), and the vessel heels.
TEST(GantryCraneStep, RunningTheTrolleyAcrossTheDeckHeelsTheVesselAsItsRestoringSays) {
  Model m;
  m.vessels.push_back(MakeBoxVessel(validation::BoxOsv(0.3), 1025.0, 9.80665));
  CraneModel c = validation::GoliathCrane(0, Vec3(-20.0, 0.0, 2.0));
  c.gantry.span_m = 16.0;
  c.gantry.height_m = 18.0;
  c.gantry.girder_mass_kg = 60e3;
  c.gantry.girder_width_m = 2.0;
  c.gantry.girder_depth_m = 2.5;
  c.gantry.leg_mass_kg = 20e3;
  c.gantry.leg_width_m = 1.5;
  c.gantry.trolley = {40e3, Vec3(4.0, 4.0, 2.0), Vec3(0.0, 0.0, 1.0)};
  c.trolley = {0.3, 0.1, -6.0, 6.0, true};
  c.payload_index = -1;
  m.cranes.push_back(c);
  m.initial.cranes.push_back({});
  Sim sim(std::move(m));
  const CraneState cs0 = sim.state.cranes[0];
  sim.inputs.cranes[0].trolley = 1.0;  // to the end stop at +6 m
  sim.Run(40000);
  sim.inputs.cranes[0].trolley = 0.0;
  sim.Run(150000);
  ASSERT_NEAR(sim.state.cranes[0].trolley.position, 6.0, 1e-12);
  const double g = sim.model.gravity_mps2;
  crane::CraneData scratch;
  const auto first_moment = [&](const CraneState& cs) {
    const crane::SpatialInertia I = CraneCompositeInertia(sim.model.cranes[0], cs, &scratch);
    return Vec3(I.mass * I.com);
  };
  const Vec3 dS = first_moment(sim.state.cranes[0]) - first_moment(cs0);
  const Mat3 C = sim.model.vessels[0].restoring.block<3, 3>(2, 2);
  const Vec3 expected = C.lu().solve(Vec3(0.0, -g * dS.y(), g * dS.x()));
  const RollPitchYaw rpy = sim.out.vessels[0].rpy_WV;
  std::printf("trolley 6 m across: roll %.5f deg (restoring %.5f deg, %+.3f %%), pitch %.2e rad\n",
              rpy.roll_rad * 180 / std::numbers::pi, expected.y() * 180 / std::numbers::pi,
              100 * (rpy.roll_rad / expected.y() - 1), rpy.pitch_rad);
  EXPECT_NEAR(dS.y(), 40e3 * 6.0, 1e-6);  // only the trolley moved
  EXPECT_GT(std::abs(expected.y()), 0.005);
  EXPECT_NEAR(rpy.roll_rad / expected.y(), 1.0, 0.01);
  EXPECT_NEAR(rpy.pitch_rad, expected.z(), 0.01 * std::abs(expected.y()));
}

}  // namespace
}  // namespace liftsim
