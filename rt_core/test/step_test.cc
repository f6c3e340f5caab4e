#include "liftsim/rt_core/step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "liftsim/rt_core/rigging/rigging_builders.h"
#include "liftsim/rt_core/state_hash.h"
#include "test_models.h"

namespace liftsim {
namespace {

struct Sim {
  explicit Sim(Model m) : model(std::move(m)) {
    EXPECT_EQ(FinalizeModel(&model), "");
    state = MakeInitialState(model);
    ws = MakeWorkspace(model);
  }
  void Run(int steps) {
    for (int i = 0; i < steps; ++i)
      Step(model, inputs, &state, &out, &ws);
  }
  Model model;
  State state;
  Inputs inputs;
  Outputs out;
  Workspace ws{};
};

TEST(Step, TimeIsStepTimesDt) {
  Sim sim(testing::FixedCraneModel());
  sim.Run(1234);
  EXPECT_EQ(sim.out.step, 1234);
  EXPECT_DOUBLE_EQ(sim.out.time_s, 1234 * sim.model.dt_s);
}

TEST(Step, HangingLoadOnFixedCraneStaysAtRest) {
  Sim sim(testing::FixedCraneModel());
  const Vec3 p0 = sim.state.payloads[0].X_WL.p_AB;
  sim.Run(10000);
  const double weight = 50e3 * sim.model.gravity_mps2;
  EXPECT_NEAR(sim.out.cranes[0].tension_N, weight, 1e-6 * weight);
  EXPECT_LT((sim.state.payloads[0].X_WL.p_AB - p0).norm(), 1e-6);
  EXPECT_NEAR(sim.out.cranes[0].static_load_N, weight, 1e-9 * weight);  // the hanging statics
}

// Vertical bounce of the load on the elastic wire: omega = sqrt(k / m), k = n^2 EA / L_rope.
TEST(Step, BounceFrequencyOnElasticWire) {
  Sim sim(testing::FixedCraneModel());
  sim.state.payloads[0].X_WL.p_AB.z() -= 0.005;
  const double k = sim.model.cranes[0].rigging.wire.ea_N / 20.0;  // one fall, no fixed length
  const double expected_period = 2.0 * std::numbers::pi * std::sqrt(50e3 / k);
  const double z_eq = sim.state.payloads[0].X_WL.p_AB.z() + 0.005;
  std::vector<double> upward_crossings;
  double prev = sim.state.payloads[0].X_WL.p_AB.z() - z_eq;
  for (int i = 1; i <= 5000; ++i) {
    sim.Run(1);
    const double z = sim.state.payloads[0].X_WL.p_AB.z() - z_eq;
    if (prev < 0.0 && z >= 0.0) {
      upward_crossings.push_back((i - 1 + prev / (prev - z)) * sim.model.dt_s);
    }
    prev = z;
  }
  ASSERT_GE(upward_crossings.size(), 5u);
  const double period =
      (upward_crossings.back() - upward_crossings.front()) / (upward_crossings.size() - 1);
  EXPECT_NEAR(period, expected_period, 0.005 * expected_period);
}

TEST(Step, CommandsMoveDrivesInTheirPhysicalDirections) {
  Sim sim(testing::FixedCraneModel());
  const double slew0 = sim.state.cranes[0].slew.position;
  const double luff0 = sim.state.cranes[0].luff.position;
  const double paid0 = sim.state.cranes[0].rigging.winch.paid_out_m;
  sim.inputs.cranes[0] = {1.0, -1.0, 1.0, false};
  sim.Run(2000);
  EXPECT_GT(sim.state.cranes[0].slew.position, slew0);
  EXPECT_LT(sim.state.cranes[0].luff.position, luff0);
  EXPECT_LT(sim.state.cranes[0].rigging.winch.paid_out_m, paid0);  // hoisting up shortens the wire
  EXPECT_DOUBLE_EQ(sim.out.cranes[0].command.slew, 1.0);
  sim.inputs.cranes[0].emergency_stop = true;
  sim.Run(1);
  EXPECT_EQ(sim.state.cranes[0].slew.speed, 0.0);
  EXPECT_EQ(sim.state.cranes[0].luff.speed, 0.0);
  EXPECT_EQ(sim.state.cranes[0].rigging.winch.speed_mps, 0.0);
}

TEST(Step, FloatingVesselStartsInEquilibriumWithItsLoad) {
  Sim sim(testing::FloatingCraneModel());
  const State s0 = sim.state;
  sim.Run(20000);
  EXPECT_LT((sim.state.vessels[0].X_WV.p_AB - s0.vessels[0].X_WV.p_AB).norm(), 1e-4);
  EXPECT_LT(sim.state.vessels[0].X_WV.q_AB.angularDistance(s0.vessels[0].X_WV.q_AB), 1e-5);
  EXPECT_LT((sim.state.payloads[0].X_WL.p_AB - s0.payloads[0].X_WL.p_AB).norm(), 1e-3);
}

// Undamped heave of the box vessel alone: T = 2 pi sqrt((m + A33) / C33).
TEST(Step, UndampedHeavePeriodOfBoxVessel) {
  Model m;
  BoxVesselSpec spec = testing::OsvSpec();
  spec.damping_ratio.setZero();
  m.vessels.push_back(MakeBoxVessel(spec, 1025.0, 9.80665));
  Sim sim(m);
  const VesselModel& v = sim.model.vessels[0];
  const double expected =
      2.0 * std::numbers::pi * std::sqrt((v.mass_kg + v.added_mass(2, 2)) / v.restoring(2, 2));
  sim.state.vessels[0].X_WV.p_AB.z() = 0.5;
  std::vector<double> downward_crossings;
  double prev = 0.5;
  for (int i = 1; i <= 60000; ++i) {
    sim.Run(1);
    const double z = sim.state.vessels[0].X_WV.p_AB.z();
    if (prev > 0.0 && z <= 0.0) downward_crossings.push_back((i - 1 + prev / (prev - z)) * 1e-3);
    prev = z;
  }
  ASSERT_GE(downward_crossings.size(), 3u);
  const double period =
      (downward_crossings.back() - downward_crossings.front()) / (downward_crossings.size() - 1);
  EXPECT_NEAR(period, expected, 0.005 * expected);
}

TEST(Step, BitIdenticalForTheSameInputs) {
  auto run = [] {
    Sim sim(testing::FloatingCraneModel());
    for (int i = 0; i < 3000; ++i) {
      sim.inputs.cranes[0].slew = std::sin(i * 1e-3);
      sim.inputs.cranes[0].hoist = (i / 500) % 2 == 0 ? 0.5 : -0.5;
      sim.Run(1);
    }
    return sim.state;
  };
  const State a = run();
  const State b = run();
  EXPECT_EQ(StateHash(a), StateHash(b));
  EXPECT_EQ(a.payloads[0].X_WL.p_AB, b.payloads[0].X_WL.p_AB);
  EXPECT_NE(StateHash(a), StateHash(Sim(testing::FloatingCraneModel()).state));
}

}  // namespace
}  // namespace liftsim

namespace liftsim {
namespace {

// The environment stage: the outputs carry the incident wave elevation at each vessel, the regular
// wave's eta = a cos(omega t - k x + phi) at the vessel's (x, y), at the output's time.
TEST(Step, WaveElevationAtTheVesselFollowsTheRegularWave) {
  Model m = testing::FloatingCraneModel();
  SeaEnvironment env;
  env.gravity_mps2 = m.gravity_mps2;
  env.water_density_kgpm3 = m.water_density_kgpm3;
  m.sea = MakeCalmSea(env);
  ASSERT_EQ(AddRegularWave({2.0, 9.0, 0.0, 0.3}, &m.sea), "");
  Sim sim(m);
  const double omega = 2.0 * std::numbers::pi / 9.0;
  for (int i = 0; i < 5; ++i) {
    sim.Run(1000);
    const double x = sim.state.vessels[0].X_WV.p_AB.x();
    const double k = m.sea.components[0].k_radpm;
    EXPECT_NEAR(sim.out.vessels[0].wave_elevation_m, std::cos(omega * sim.out.time_s - k * x + 0.3),
                1e-9);
  }
}

}  // namespace
}  // namespace liftsim

namespace liftsim {
namespace {

Model HookAndSlingsModel() {
  Model m = testing::FixedCraneModel();
  m.cranes[0].rigging =
      rigging::MakeFourSlingRigging(rigging::MakeWinch(0.5, 1.0, 2.0, 200.0), 2.6e8, 0.02 * 2.6e8,
                                    2, 1500.0, Vec3(4, 4, 2), 5.0, 5e7, 1e6);
  m.initial.cranes[0].paid_out_m = 40.0;
  return m;
}

// The hook block and four slings start in static equilibrium (hanging_statics.h) and stay.
TEST(StepRigging, HookBlockAndSlingsHangAtRest) {
  Sim sim(HookAndSlingsModel());
  const Vec3 p0 = sim.state.payloads[0].X_WL.p_AB;
  const Vec3 h0 = sim.state.cranes[0].rigging.hook.p_WH;
  sim.Run(5000);
  const double g = sim.model.gravity_mps2;
  EXPECT_LT((sim.state.payloads[0].X_WL.p_AB - p0).norm(), 1e-6);
  EXPECT_LT((sim.state.cranes[0].rigging.hook.p_WH - h0).norm(), 1e-6);
  EXPECT_NEAR(sim.out.cranes[0].hook_load_N, (50e3 + 1500.0) * g, 1e-6 * 50e3 * g);
  EXPECT_NEAR(sim.out.cranes[0].tension_N, 0.5 * sim.out.cranes[0].hook_load_N, 1e-9 * 50e3 * g);
  EXPECT_EQ(sim.out.cranes[0].num_slings, 4);
  double slings = 0.0;
  for (double t : sim.out.cranes[0].sling_tension_N)
    slings += t;
  EXPECT_GT(slings, 50e3 * g);  // each sling also pulls inwards
  EXPECT_NEAR(sim.out.cranes[0].daf, 1.0, 1e-6);
  EXPECT_EQ(sim.out.cranes[0].slack_events, 0);
  EXPECT_NEAR(sim.out.cranes[0].offlead_rad, 0.0, 1e-6);
  // The hook point of the outputs is the hook block.
  EXPECT_LT((sim.out.cranes[0].p_WA - sim.state.cranes[0].rigging.hook.p_WH).norm(), 1e-9);
}

// Hydraulic power limit: hoisting a heavy load the line speed is P / T_drum (< v_max).
TEST(StepRigging, WinchPowerLimitSlowsAHeavyLoad) {
  Model m = testing::FixedCraneModel();
  m.cranes[0].rigging.winch.power_W = 100e3;  // 50 t: T = 490 kN, P / T = 0.204 m/s < 0.5 m/s
  Sim sim(m);
  sim.inputs.cranes[0].hoist = 1.0;
  sim.Run(3000);
  const double expected = 100e3 / sim.out.cranes[0].tension_N;
  EXPECT_NEAR(-sim.out.cranes[0].paid_out_rate_mps, expected, 0.01 * expected);
  EXPECT_FALSE(sim.out.cranes[0].brake_engaged);
  sim.inputs.cranes[0].hoist = 0.0;
  sim.Run(2000);
  EXPECT_TRUE(sim.out.cranes[0].brake_engaged);
  EXPECT_EQ(sim.out.cranes[0].paid_out_rate_mps, 0.0);
}

// LMI: a chart below the hook load raises the alarms and cuts out hoisting up; lowering stays.
TEST(StepControl, LoadMomentCutOutBlocksHoistingUp) {
  Model m = testing::FixedCraneModel();
  m.cranes[0].control.charts.push_back({"main", {5.0, 40.0}, {400e3, 400e3}});  // < 490 kN
  Sim sim(m);
  const double paid0 = sim.state.cranes[0].rigging.winch.paid_out_m;
  sim.inputs.cranes[0].hoist = 1.0;
  sim.Run(2000);
  EXPECT_TRUE(sim.out.cranes[0].lmi_cutout);
  EXPECT_TRUE(sim.out.cranes[0].lmi_alarm[2]);  // 123 % > 110 %
  EXPECT_NEAR(sim.out.cranes[0].utilisation, 50e3 * sim.model.gravity_mps2 / 400e3, 1e-3);
  EXPECT_DOUBLE_EQ(sim.out.cranes[0].command.hoist, 0.0);
  EXPECT_DOUBLE_EQ(sim.state.cranes[0].rigging.winch.paid_out_m, paid0);
  sim.inputs.cranes[0].hoist = -1.0;
  sim.Run(2000);
  EXPECT_GT(sim.state.cranes[0].rigging.winch.paid_out_m, paid0);
  EXPECT_DOUBLE_EQ(sim.out.cranes[0].swl_N, 400e3);
}

TEST(StepControl, AhcSwitchIsIgnoredOnACraneWithoutAhc) {
  Sim sim(testing::FixedCraneModel());
  sim.inputs.cranes[0].ahc_enabled = true;
  sim.Run(10);
  EXPECT_EQ(sim.out.cranes[0].hoist_mode, HoistModeOutput::kOperator);
  EXPECT_FALSE(sim.out.cranes[0].command.ahc_enabled);
  EXPECT_FALSE(sim.state.cranes[0].control.ahc.engaged);
}

// MOPS: while the operator's switch is on, the winch lets the load go at up to its MOPS speed
// while the line tension is above the MOPS set point, whatever the hoist lever says; switched
// off, the operator has the hoist again. Without MOPS fitted the switch does nothing.
TEST(StepControl, MopsLetsTheLoadGoWhateverTheLever) {
  Model m = testing::FixedCraneModel();
  m.cranes[0].control.has_mops = true;
  m.cranes[0].control.mops = {100e3, 1e-5, 0.4};  // set point well below the 490 kN load
  Sim sim(m);
  const double paid0 = sim.state.cranes[0].rigging.winch.paid_out_m;
  sim.inputs.cranes[0].hoist = 1.0;  // hoisting up
  sim.inputs.cranes[0].mops_triggered = true;
  sim.Run(3000);
  EXPECT_EQ(sim.out.cranes[0].hoist_mode, HoistModeOutput::kMops);
  EXPECT_NEAR(sim.out.cranes[0].paid_out_rate_mps, 0.4, 1e-9);  // at its speed limit
  EXPECT_GT(sim.state.cranes[0].rigging.winch.paid_out_m, paid0 + 0.5);
  sim.inputs.cranes[0].mops_triggered = false;
  sim.Run(3000);
  EXPECT_EQ(sim.out.cranes[0].hoist_mode, HoistModeOutput::kOperator);
  EXPECT_LT(sim.out.cranes[0].paid_out_rate_mps, 0.0);  // hoisting up again

  Sim unfitted(testing::FixedCraneModel());
  unfitted.inputs.cranes[0].mops_triggered = true;
  unfitted.Run(10);
  EXPECT_EQ(unfitted.out.cranes[0].hoist_mode, HoistModeOutput::kOperator);
  EXPECT_FALSE(unfitted.out.cranes[0].command.mops_triggered);
}

TEST(StepRigging, EmergencyStopSetsTheWinchBrake) {
  Sim sim(testing::FixedCraneModel());
  sim.inputs.cranes[0].hoist = -1.0;
  sim.Run(2000);
  ASSERT_GT(sim.out.cranes[0].paid_out_rate_mps, 0.4);
  sim.inputs.cranes[0].emergency_stop = true;
  sim.Run(1);
  EXPECT_TRUE(sim.out.cranes[0].brake_engaged);
  EXPECT_EQ(sim.out.cranes[0].paid_out_rate_mps, 0.0);
}

}  // namespace
}  // namespace liftsim
