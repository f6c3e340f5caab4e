#include "liftsim/rt_core/crane_control/load_chart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace liftsim::crane_control {
namespace {

CraneControlModel TwoConfigurations() {
  CraneControlModel m;
  m.charts.push_back({"main_4fall", {10.0, 20.0, 40.0}, {1000e3, 600e3, 200e3}});
  m.charts.push_back({"whip", {8.0, 50.0}, {100e3, 50e3}});
  m.derating = {{0.0, 2.0, 4.0}, {1.0, 0.8, 0.5}};
  return m;
}

TEST(LoadChart, InterpolatesLinearlyBetweenPoints) {
  const LoadChart c = TwoConfigurations().charts[0];
  EXPECT_DOUBLE_EQ(ChartCapacity(c, 10.0), 1000e3);
  EXPECT_DOUBLE_EQ(ChartCapacity(c, 20.0), 600e3);
  EXPECT_DOUBLE_EQ(ChartCapacity(c, 40.0), 200e3);
  EXPECT_NEAR(ChartCapacity(c, 15.0), 800e3, 1e-6);
  EXPECT_NEAR(ChartCapacity(c, 25.0), 600e3 - 0.25 * 400e3, 1e-6);
  EXPECT_NEAR(ChartCapacity(c, 39.0), 200e3 + 400e3 / 20.0, 1e-6);
}

TEST(LoadChart, OutsideTheChart) {
  const LoadChart c = TwoConfigurations().charts[0];
  EXPECT_DOUBLE_EQ(ChartCapacity(c, 2.0), 1000e3);  // inside the minimum radius: first value
  EXPECT_EQ(ChartCapacity(c, 40.001), 0.0);         // beyond the last radius: no lift
  EXPECT_EQ(ChartCapacity(c, std::nan("")), 0.0);
  EXPECT_EQ(ChartCapacity(LoadChart{}, 10.0), 0.0);
}

TEST(LoadChart, SeaStateDerating) {
  const CraneControlModel m = TwoConfigurations();
  EXPECT_DOUBLE_EQ(SeaStateDeratingFactor(m.derating, 0.0), 1.0);
  EXPECT_NEAR(SeaStateDeratingFactor(m.derating, 1.0), 0.9, 1e-12);
  EXPECT_NEAR(SeaStateDeratingFactor(m.derating, 3.0), 0.65, 1e-12);
  EXPECT_DOUBLE_EQ(SeaStateDeratingFactor(m.derating, 4.0), 0.5);
  EXPECT_EQ(SeaStateDeratingFactor(m.derating, 4.5), 0.0);  // outside the envelope
  EXPECT_EQ(SeaStateDeratingFactor(SeaStateDerating{}, 6.0), 1.0);
  EXPECT_NEAR(SafeWorkingLoad(m, 15.0, 3.0), 0.65 * 800e3, 1e-6);
}

TEST(LoadChart, ConfigurationSelectsTheChart) {
  CraneControlModel m = TwoConfigurations();
  m.configuration = 1;
  EXPECT_NEAR(SafeWorkingLoad(m, 29.0, 0.0), 75e3, 1e-6);
  m.configuration = 2;
  EXPECT_EQ(SafeWorkingLoad(m, 29.0, 0.0), 0.0);
}

TEST(LoadChart, RadiusFromBoomGeometry) {
  CraneModel crane;
  crane.p_CF = Vec3(1.5, 0.0, 3.0);
  crane.boom_length_m = 30.0;
  CraneState s;
  s.luff.position = std::numbers::pi / 3.0;  // 60 deg
  s.slew.position = 1.1;                     // slewing does not change the radius
  EXPECT_NEAR(HookRadius(crane, s), 1.5 + 30.0 * 0.5, 1e-12);
  s.luff.position = 0.0;
  EXPECT_NEAR(HookRadius(crane, s), 31.5, 1e-12);
}

// A gantry crane's radius is the hook's outreach from the rails' centre line: the trolley's
// position across the span, whatever the travel.
TEST(LoadChart, GantryRadiusIsTheTrolleysOutreach) {
  CraneModel crane;
  crane.kind = CraneKind::kGantry;
  crane.gantry.height_m = 50.0;
  crane.gantry.p_hoist_m = Vec3(0.0, 1.0, -1.5);
  CraneState s;
  s.travel.position = 40.0;
  s.trolley.position = -12.0;
  EXPECT_NEAR(HookRadius(crane, s), 11.0, 1e-12);
}

}  // namespace
}  // namespace liftsim::crane_control
