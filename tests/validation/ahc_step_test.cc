// Issue 4 acceptance (AHC) through rt_core's Step: an OSV (its VERES database) in regular 10 s
// head waves heaves and pitches its crane's boom tip by 2 m (amplitude); with active heave
// compensation switched on
// the winch (1.5 m/s, 1 m/s^2, 3 m stroke) cancels it from the vessel's measured motion and the
// payload's residual heave is at most 10 % of the tip's. The wave height is found from a first
// runs without AHC, which also check that without AHC the payload follows the tip.
// tests/validation/ahc_residual_heave_test.cc checks the law on a prescribed tip motion.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "liftsim/rt_core/box_hull.h"
#include "liftsim/rt_core/rigging/rigging_builders.h"
#include "liftsim/rt_core/step.h"
#include "liftsim/rt_core/vessel/database_vessel.h"
#include "liftsim/scenarios/hydro/database_loader.h"
#include "validation_cranes.h"

namespace liftsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPeriod = 10.0;

// The 82.8 m supply vessel from its VERES database (wave excitation, radiation memory), 5 %
// roll damping, soft mooring.
const VesselModel& SupplyVessel() {
  static const VesselModel vessel = [] {
    VesselModel v;
    auto loaded = scenarios::hydro::LoadHydroDatabase(std::string(LIFTSIM_SCENARIO_DIR) +
                                                      "/data/hydro/supply_osv/supply");
    EXPECT_TRUE(loaded.ok());
    if (!loaded.ok()) return v;
    DatabaseVesselSpec spec;
    spec.id = "osv";
    spec.hull = {82.8, 19.2, 6.0, 8.0};
    spec.database = std::make_shared<HydroDatabase>(loaded->database);
    spec.radiation.rational.target_error = 0.005;
    spec.radiation.omega_max_radps = 2.0;
    spec.damping_ratio[3] = 0.05;
    spec.mooring_stiffness = Vec3(4e4, 5.8e4, 2.7e7);
    EXPECT_EQ(MakeDatabaseVessel(spec, &v), "");
    return v;
  }();
  return vessel;
}

Model OsvInHeadWaves(double wave_amplitude_m) {
  Model m;
  m.vessels.push_back(SupplyVessel());
  SeaEnvironment env;
  m.sea = MakeCalmSea(env);
  // Head waves: travelling towards -x, against the bow.
  EXPECT_EQ(AddRegularWave({2.0 * wave_amplitude_m, kPeriod, kPi, 0.0}, &m.sea), "");
  CraneModel crane = validation::PedestalCrane(0, Vec3(-30.0, -6.5, 2.0));
  crane.rigging.winch = rigging::MakeWinch(1.5, 1.0, 2.0, 200.0);
  crane.control.has_ahc = true;
  crane.control.ahc.max_speed_mps = 1.5;
  crane.control.ahc.max_accel_mps2 = 1.0;
  crane.control.ahc.stroke_m = 3.0;
  m.cranes.push_back(crane);
  m.payloads.push_back(MakeBoxPayload("box", Vec3(3, 3, 2), 10e3));
  m.initial.cranes.push_back({-0.5 * kPi, 70 * kPi / 180, 30.0});
  return m;
}

// Amplitudes at the wave frequency (the first harmonic over whole periods): the slow drift of
// a soft-moored vessel and the pendulum's 2 omega heave are not the tip's or payload's heave.
struct Heave {
  double tip_m = 0.0;      // boom tip heave amplitude over the last 5 periods
  double payload_m = 0.0;  // payload CoG heave amplitude
  double max_stroke_m = 0.0;
};

struct FirstHarmonic {
  void Add(double t, double x) {
    c += x * std::cos(omega * t);
    s += x * std::sin(omega * t);
    ++n;
  }
  double Amplitude() const { return 2.0 * std::hypot(c, s) / n; }
  double omega = 2.0 * kPi / kPeriod;
  double c = 0.0, s = 0.0;
  int n = 0;
};

Heave RunInWaves(double wave_amplitude_m, bool ahc) {
  Model m = OsvInHeadWaves(wave_amplitude_m);
  EXPECT_EQ(FinalizeModel(&m), "");
  State state = MakeInitialState(m);
  Workspace ws = MakeWorkspace(m);
  Inputs in;
  in.cranes[0].ahc_enabled = ahc;
  Outputs out;
  const int steps = static_cast<int>(15 * kPeriod / m.dt_s);
  const int measure_from = static_cast<int>(10 * kPeriod / m.dt_s);
  FirstHarmonic tip, payload;
  Heave h;
  const double paid0 = state.cranes[0].rigging.winch.paid_out_m;
  for (int i = 0; i < steps; ++i) {
    Step(m, in, &state, &out, &ws);
    h.max_stroke_m = std::max(h.max_stroke_m, std::abs(out.cranes[0].paid_out_m - paid0));
    if (i < measure_from) continue;
    tip.Add(out.time_s, out.cranes[0].p_WT.z());
    payload.Add(out.time_s, out.payloads[0].X_WL.p_AB.z());
  }
  EXPECT_EQ(out.cranes[0].hoist_mode, ahc ? HoistModeOutput::kAhc : HoistModeOutput::kOperator);
  h.tip_m = tip.Amplitude();
  h.payload_m = payload.Amplitude();
  return h;
}

TEST(AhcStep, ResidualHeaveAtMostTenPercentOfTwoMetresTipHeave) {
  // The wave amplitude giving 2 m of tip heave, by two secant steps from 1 m (the response is
  // nearly linear: the soft-moored vessel's slow yaw changes its heading a little).
  double amplitude = 1.0;
  Heave off;
  for (int k = 0; k < 3; ++k) {
    off = RunInWaves(amplitude, false);
    ASSERT_GT(off.tip_m, 0.1);
    if (k < 2) amplitude *= 2.0 / off.tip_m;
  }
  const Heave on = RunInWaves(amplitude, true);
  std::printf(
      "at %.2f m wave amplitude: without AHC tip %.3f m, payload %.3f m; with AHC tip "
      "%.3f m, payload %.3f m: residual %.2f %% (stroke used %.2f m of 3 m)\n",
      amplitude, off.tip_m, off.payload_m, on.tip_m, on.payload_m, 100.0 * on.payload_m / on.tip_m,
      on.max_stroke_m);
  EXPECT_NEAR(off.tip_m, 2.0, 0.05);
  EXPECT_NEAR(off.payload_m / off.tip_m, 1.0, 0.05);  // it follows the tip without AHC
  EXPECT_NEAR(on.tip_m, 2.0, 0.1);
  EXPECT_LE(on.payload_m / on.tip_m, 0.10);
}

}  // namespace
}  // namespace liftsim
