// Issue 4: the crane's recursive dynamics through rt_core's Step (drives prescribed, the vessel as
// the floating base; crane/dynamics.h), against independent references:
// - slew start on a fixed base: the slew torque equals I_zz alpha, with I_zz summed by hand from
//   the parts' box formulas and the parallel-axis theorem;
// - holding torques at rest under a hanging load: luff (and knuckle jib) torques and the
//   pedestal's load equal the moments of the weights about the hinges, by statics;
// - slewing a heavy, unbalanced crane on a floating box: the vessel settles at the heel and trim
//   that its restoring matrix gives for the moved centre of gravity, C [z roll pitch] = dM;
// - a vessel in (almost) free space: slewing the crane turns the vessel the other way, and the
//   momentum of vessel plus crane stays what it was (zero), within the integrator's O(dt) error.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "liftsim/rt_core/box_hull.h"
#include "liftsim/rt_core/crane/dynamics.h"
#include "liftsim/rt_core/crane_structure.h"
#include "liftsim/rt_core/step.h"
#include "step_sim.h"
#include "validation_cranes.h"
#include "validation_vessels.h"

namespace liftsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLuff = 60.0 * kPi / 180.0;

// The pedestal crane with a structure: a 30 t house (8 x 6 x 5 m, centre 1 m behind the slew
// axis), an optional 20 t counterweight, a 20 t boom of 2 x 2.5 m section.
CraneModel StructuredCrane(int vessel_index, const Vec3& base_p, bool counterweight) {
  CraneModel c = validation::PedestalCrane(vessel_index, base_p);
  c.structure.house = {30e3, Vec3(8.0, 6.0, 5.0), Vec3(-1.0, 0.0, 2.5)};
  if (counterweight) c.structure.counterweight = {20e3, Vec3(2.0, 5.0, 3.0), Vec3(-5.0, 0.0, 2.0)};
  c.structure.boom_mass_kg = 20e3;
  c.structure.boom_width_m = 2.0;
  c.structure.boom_depth_m = 2.5;
  return c;
}

using Sim = validation::StepSim;

// I_zz of a box about the vertical axis through its centre, and the parallel-axis shift.
double BoxIzz(const crane::BoxPart& b) {
  const double a = b.size_m.x(), w = b.size_m.y();
  return b.mass_kg * ((a * a + w * w) / 12.0 + b.p_center_m.head<2>().squaredNorm());
}

TEST(CraneDynamicsStep, SlewStartTorqueIsIzzTimesAlpha) {
  Model m;
  m.cranes.push_back(StructuredCrane(-1, Vec3::Zero(), true));
  m.cranes[0].payload_index = -1;
  m.initial.cranes.push_back({0.0, kLuff, 20.0});
  Sim sim(std::move(m));
  sim.inputs.cranes[0].slew = 1.0;
  sim.Run(1);
  const CraneModel& c = sim.model.cranes[0];
  // The boom: a box L x w x d pitched up by the luff angle: about the vertical through its
  // centre Izz = Ixx_b sin^2 + Izz_b cos^2, with Ixx_b = m (w^2 + d^2) / 12 and
  // Izz_b = m (L^2 + w^2) / 12; its centre is x_F + L/2 cos(luff) from the slew axis.
  const double L = c.boom_length_m, w = c.structure.boom_width_m, d = c.structure.boom_depth_m;
  const double mb = c.structure.boom_mass_kg;
  const double s = std::sin(kLuff), co = std::cos(kLuff);
  const double r_boom = c.p_CF.x() + 0.5 * L * co;
  const double izz = BoxIzz(c.structure.house) + BoxIzz(c.structure.counterweight) +
                     mb * (w * w + d * d) / 12.0 * s * s + mb * (L * L + w * w) / 12.0 * co * co +
                     mb * r_boom * r_boom;
  const double alpha = c.slew.max_accel;  // from rest, the command's first step
  const double expected = izz * alpha;
  std::printf("slew start: torque %.6e N m, I_zz alpha %.6e N m (%.2e)\n",
              sim.out.cranes[0].slew_torque_Nm, expected,
              sim.out.cranes[0].slew_torque_Nm / expected - 1.0);
  EXPECT_NEAR(sim.out.cranes[0].slew_torque_Nm / expected, 1.0, 1e-6);
  // The pedestal feels the reaction about its axis.
  EXPECT_NEAR(sim.out.cranes[0].base_moment_C.z() / -expected, 1.0, 1e-6);
}

// At rest under the 50 t load: the luff drive holds the boom's weight at half its length and the
// hoist's pull at the tip, both at the horizontal lever arm L cos(luff) from the boom foot; the
// pedestal carries the crane's weight and the pull. Massless crane: only the pull.
TEST(CraneDynamicsStep, HoldingTorquesAndPedestalLoadByStatics) {
  for (bool massless : {true, false}) {
    Model m;
    m.cranes.push_back(StructuredCrane(-1, Vec3::Zero(), true));
    if (massless) m.cranes[0].structure = CraneStructure{};
    m.payloads.push_back(MakeBoxPayload("box", Vec3(4, 4, 2), 50e3));
    m.initial.cranes.push_back({0.3, kLuff, 20.0});
    Sim sim(std::move(m));
    sim.Run(1);
    const CraneModel& c = sim.model.cranes[0];
    const CraneOutputs& o = sim.out.cranes[0];
    const double g = sim.model.gravity_mps2;
    const double L = c.boom_length_m, co = std::cos(kLuff);
    const double pull = o.tension_N;  // single wire, vertical at rest
    const double mb = c.structure.boom_mass_kg;
    const double luff = g * mb * 0.5 * L * co + pull * L * co;
    const double crane_mass = c.structure.house.mass_kg + c.structure.counterweight.mass_kg + mb;
    std::printf("%s: luff torque %.6e N m, statics %.6e N m; pedestal Fz %.6e N, statics %.6e N\n",
                massless ? "massless crane" : "crane with structure", o.luff_torque_Nm, luff,
                o.base_force_C.z(), -(crane_mass * g + pull));
    EXPECT_NEAR(pull / (50e3 * g), 1.0, 1e-6);
    EXPECT_NEAR(o.luff_torque_Nm / luff, 1.0, 1e-9);
    EXPECT_NEAR(o.slew_torque_Nm, 0.0, 1e-9 * luff);
    EXPECT_NEAR(o.base_force_C.z() / -(crane_mass * g + pull), 1.0, 1e-9);
    EXPECT_NEAR(o.base_force_C.head<2>().norm(), 0.0, 1e-9 * pull);
  }
}

// A knuckle jib at -40 deg to the boom: the jib drive holds the jib's weight and the pull about
// the jib hinge; the luff drive holds both about the boom foot.
TEST(CraneDynamicsStep, KnuckleJibHoldingTorquesByStatics) {
  Model m;
  CraneModel c = StructuredCrane(-1, Vec3::Zero(), true);
  c.has_jib = true;
  c.jib_length_m = 12.0;
  c.jib = {0.05, 0.05, -2.5, 0.5, true};
  c.structure.jib_mass_kg = 8e3;
  c.structure.jib_width_m = 1.2;
  c.structure.jib_depth_m = 1.5;
  m.cranes.push_back(c);
  m.payloads.push_back(MakeBoxPayload("box", Vec3(4, 4, 2), 30e3));
  const double jib = -40.0 * kPi / 180.0;
  m.initial.cranes.push_back({0.0, kLuff, 20.0, jib});
  Sim sim(std::move(m));
  sim.Run(1);
  const CraneOutputs& o = sim.out.cranes[0];
  const double g = sim.model.gravity_mps2;
  const double L = c.boom_length_m, Lj = c.jib_length_m;
  const double xb = L * std::cos(kLuff), xj = Lj * std::cos(kLuff + jib);
  const double pull = o.tension_N;
  const double mj = c.structure.jib_mass_kg, mb = c.structure.boom_mass_kg;
  const double jib_torque = g * mj * 0.5 * xj + pull * xj;
  const double luff_torque = g * (mb * 0.5 * xb + mj * (xb + 0.5 * xj)) + pull * (xb + xj);
  // The tip the rope hangs from is the jib's: the radius says so.
  EXPECT_NEAR(o.radius_m, c.p_CF.x() + xb + xj, 1e-9);
  std::printf("jib torque %.6e (statics %.6e), luff torque %.6e (statics %.6e) N m\n",
              o.jib_torque_Nm, jib_torque, o.luff_torque_Nm, luff_torque);
  EXPECT_NEAR(o.jib_torque_Nm / jib_torque, 1.0, 1e-9);
  EXPECT_NEAR(o.luff_torque_Nm / luff_torque, 1.0, 1e-9);
}

// The crane's bodies' centre of gravity moments sum_i m_i p_i in V, in this configuration.
Vec3 FirstMoment(const CraneModel& c, const CraneState& cs) {
  crane::CraneData scratch;
  const crane::SpatialInertia I = CraneCompositeInertia(c, cs, &scratch);
  return I.mass * I.com;
}

TEST(CraneDynamicsStep, SlewingAnUnbalancedCraneHeelsTheVesselAsItsRestoringSays) {
  Model m;
  m.vessels.push_back(MakeBoxVessel(validation::BoxOsv(0.3), 1025.0, 9.80665));
  // On the centreline 20 m aft, no counterweight, no load: the boom swings from ahead to port.
  CraneModel c = StructuredCrane(0, Vec3(-20.0, 0.0, 8.0), false);
  c.payload_index = -1;
  c.slew = {0.1, 0.05, 0.0, kPi / 2, true};
  m.cranes.push_back(c);
  m.initial.cranes.push_back({0.0, kLuff, 20.0});
  Sim sim(std::move(m));
  const double z0 = sim.state.vessels[0].X_WV.p_AB.z();
  const CraneState cs0 = sim.state.cranes[0];
  // Slew at full speed to the end stop at 90 deg (the drive ramps up at 0.05 rad/s^2, hits the
  // stop at full speed), then let the vessel settle for 150 s.
  sim.inputs.cranes[0].slew = 1.0;
  sim.Run(40000);
  sim.inputs.cranes[0].slew = 0.0;
  double max_roll = 0.0;
  for (int i = 0; i < 150000; ++i) {
    sim.Run(1);
    max_roll = std::max(max_roll, std::abs(sim.out.vessels[0].rpy_WV.roll_rad));
  }
  ASSERT_NEAR(sim.state.cranes[0].slew.position, kPi / 2, 1e-12);
  // The static loads changed by the weight's moment: dM = (-g dS_y, g dS_x) about x and y, with
  // S = sum m p the crane's first moment of mass; C [dz droll dpitch] = [0 dMx dMy].
  const double g = sim.model.gravity_mps2;
  const Vec3 dS =
      FirstMoment(sim.model.cranes[0], sim.state.cranes[0]) - FirstMoment(sim.model.cranes[0], cs0);
  const Mat3 C = sim.model.vessels[0].restoring.block<3, 3>(2, 2);
  const Vec3 expected = C.lu().solve(Vec3(0.0, -g * dS.y(), g * dS.x()));
  const RollPitchYaw rpy = sim.out.vessels[0].rpy_WV;
  const double heave = sim.state.vessels[0].X_WV.p_AB.z() - z0;
  std::printf(
      "slewed 90 deg: roll %.5f deg (restoring %.5f deg, %+.3f %%), pitch %.5f deg (restoring "
      "%.5f deg), heave %.2e m; peak roll while slewing %.4f deg\n",
      rpy.roll_rad * 180 / kPi, expected.y() * 180 / kPi, 100 * (rpy.roll_rad / expected.y() - 1),
      rpy.pitch_rad * 180 / kPi, expected.z() * 180 / kPi, heave, max_roll * 180 / kPi);
  EXPECT_GT(std::abs(expected.y()), 0.01);  // a heel worth measuring (> 0.5 deg)
  EXPECT_NEAR(rpy.roll_rad / expected.y(), 1.0, 0.01);
  EXPECT_NEAR(rpy.pitch_rad, expected.z(), 0.01 * std::abs(expected.y()));
}

// Vessel plus crane in (almost) free space: gravity 1e-9 (the model needs one), no restoring, no
// damping, no moorings, no added mass. Nothing external acts, so the total momentum (vessel hull
// M_hull nu plus the crane bodies' momentum, both at W's origin in W) stays zero while the crane
// slews out and back. The vessel turns the other way; the residual is the semi-implicit Euler
// step's O(dt).
TEST(CraneDynamicsStep, SlewingInFreeSpaceConservesMomentum) {
  const double g = 1e-9;
  Model m;
  m.gravity_mps2 = g;
  m.sea.gravity_mps2 = g;
  BoxVesselSpec spec = validation::BoxOsv(0.0);
  spec.mooring_stiffness = Vec3::Zero();
  m.vessels.push_back(MakeBoxVessel(spec, 1025.0, g));
  m.vessels[0].restoring.setZero();
  // Without added mass: the model's vessel bias has the rigid body's velocity products only (no
  // Munk moment), so only the dry system's momentum is a conserved quantity of it.
  m.vessels[0].added_mass.setZero();
  CraneModel c = StructuredCrane(0, Vec3(-20.0, 5.0, 8.0), true);
  c.payload_index = -1;
  m.cranes.push_back(c);
  m.initial.cranes.push_back({0.0, kLuff, 20.0});
  Sim sim(std::move(m));
  const VesselModel& v = sim.model.vessels[0];
  const CraneModel& cm = sim.model.cranes[0];
  crane::CraneData data;
  const auto momentum_W = [&](Vec6* crane_part) {
    const VesselState& vs = sim.state.vessels[0];
    crane::JointVector q, qd;
    CraneJointState(cm, sim.state.cranes[0], &q, &qd);
    crane::ForwardVelocity(cm.tree, crane::Motion::FromVector(vs.V_WV_V), q, qd, &data);
    const crane::Force crane_V = crane::CraneMomentum(cm.tree, data);
    const crane::Force hull_V = crane::Force::FromVector(v.hull_rigid_body_mass * vs.V_WV_V);
    const crane::SpatialTransform X_WV = crane::SpatialTransform::FromRigidTransform(vs.X_WV);
    *crane_part = X_WV.Act(crane_V).ToVector();
    return X_WV.Act(crane_V + hull_V).ToVector();
  };
  double worst = 0.0, crane_peak = 0.0;
  const auto watch = [&](int steps) {
    for (int i = 0; i < steps; ++i) {
      sim.Run(1);
      Vec6 crane_part;
      const Vec6 h = momentum_W(&crane_part);
      worst = std::max(worst, h.norm());
      crane_peak = std::max(crane_peak, crane_part.norm());
    }
  };
  sim.inputs.cranes[0].slew = 1.0;  // out at 0.1 rad/s
  watch(10000);
  const double yaw_out = sim.out.vessels[0].rpy_WV.yaw_rad;
  const double slew_out = sim.state.cranes[0].slew.position;
  sim.inputs.cranes[0].slew = -1.0;  // and back
  watch(10000);
  sim.inputs.cranes[0].slew = 0.0;
  watch(3000);
  std::printf(
      "free space: |h| <= %.3e of the crane's peak momentum %.3e; the crane slewed %.3f rad, "
      "the vessel yawed %.3e rad\n",
      worst / crane_peak, crane_peak, slew_out, yaw_out);
  EXPECT_GT(crane_peak, 1e5);  // the crane did move (N s, N m s)
  EXPECT_LT(worst / crane_peak, 1e-3);
  EXPECT_LT(yaw_out, -1e-4);  // the reaction turns the vessel against the slew
}

}  // namespace
}  // namespace liftsim
