#include "liftsim/rt_core/crane_control/lmi.h"

#include <gtest/gtest.h>

namespace liftsim::crane_control {
namespace {

constexpr double kSwl = 100e3;

TEST(Lmi, UtilisationAndThresholds) {
  const LmiModel lmi;  // 90 / 100 / 110 %, hysteresis 2 %
  LmiState s;
  LmiReading r = UpdateLmi(lmi, 50e3, kSwl, &s);
  EXPECT_DOUBLE_EQ(r.utilisation, 0.5);
  EXPECT_FALSE(r.alarm[0] || r.alarm[1] || r.alarm[2] || r.cutout);
  r = UpdateLmi(lmi, 90e3, kSwl, &s);
  EXPECT_TRUE(r.alarm[0]);
  EXPECT_FALSE(r.alarm[1]);
  r = UpdateLmi(lmi, 100e3, kSwl, &s);
  EXPECT_TRUE(r.alarm[0] && r.alarm[1] && r.cutout);
  EXPECT_FALSE(r.alarm[2]);
  r = UpdateLmi(lmi, 110e3, kSwl, &s);
  EXPECT_TRUE(r.alarm[2]);
}

TEST(Lmi, HysteresisOnTheWayDown) {
  const LmiModel lmi;
  LmiState s;
  UpdateLmi(lmi, 101e3, kSwl, &s);
  // 99 % is below the 100 % threshold but within the 2 % band: the alarm holds.
  LmiReading r = UpdateLmi(lmi, 99e3, kSwl, &s);
  EXPECT_TRUE(r.alarm[1] && r.cutout);
  r = UpdateLmi(lmi, 98.5e3, kSwl, &s);
  EXPECT_TRUE(r.alarm[1]);
  r = UpdateLmi(lmi, 97.9e3, kSwl, &s);
  EXPECT_FALSE(r.alarm[1] || r.cutout);
  EXPECT_TRUE(r.alarm[0]);
  // Rising again from below: 99 % does not raise the 100 % alarm (no latch any more).
  r = UpdateLmi(lmi, 99e3, kSwl, &s);
  EXPECT_FALSE(r.alarm[1]);
}

TEST(Lmi, CutoutAt110PercentWhenConfigured) {
  LmiModel lmi;
  lmi.cutout_level = 2;
  LmiState s;
  EXPECT_FALSE(UpdateLmi(lmi, 105e3, kSwl, &s).cutout);
  EXPECT_TRUE(UpdateLmi(lmi, 110e3, kSwl, &s).cutout);
}

TEST(Lmi, NoCapacityIsAnOverloadWhenLoaded) {
  const LmiModel lmi;
  LmiState s;
  EXPECT_TRUE(UpdateLmi(lmi, 1.0, 0.0, &s).alarm[2]);
  LmiState s2;
  EXPECT_FALSE(UpdateLmi(lmi, 0.0, 0.0, &s2).alarm[0]);
}

TEST(Lmi, CutoutsBlockHoistUpAndBoomDownOnly) {
  LmiReading r;
  r.cutout = true;
  CraneCommand c;
  c.hoist = 0.7;
  c.luff = -0.4;
  c.slew = 0.3;
  ApplyLmiCutouts(r, &c);
  EXPECT_EQ(c.hoist, 0.0);
  EXPECT_EQ(c.luff, 0.0);
  EXPECT_EQ(c.slew, 0.3);
  c.hoist = -0.5;  // lowering stays free
  c.luff = 0.6;    // boom up (radius shrinks) stays free
  ApplyLmiCutouts(r, &c);
  EXPECT_EQ(c.hoist, -0.5);
  EXPECT_EQ(c.luff, 0.6);
  r.cutout = false;
  c.hoist = 0.7;
  c.luff = -0.4;
  ApplyLmiCutouts(r, &c);
  EXPECT_EQ(c.hoist, 0.7);
  EXPECT_EQ(c.luff, -0.4);
}

// A gantry's cut-out blocks hoisting and the trolley running outwards, on either side of the
// rails' centre line; travel and running inwards stay free.
TEST(Lmi, GantryCutoutBlocksHoistUpAndTrolleyOutwards) {
  LmiReading r;
  r.cutout = true;
  CraneCommand c;
  c.hoist = 0.7;
  c.trolley = 0.5;
  c.travel = -0.8;
  ApplyGantryLmiCutouts(r, 10.0, &c);
  EXPECT_EQ(c.hoist, 0.0);
  EXPECT_EQ(c.trolley, 0.0);
  EXPECT_EQ(c.travel, -0.8);
  c.trolley = -0.5;  // inwards from +10 m
  ApplyGantryLmiCutouts(r, 10.0, &c);
  EXPECT_EQ(c.trolley, -0.5);
  ApplyGantryLmiCutouts(r, -10.0, &c);  // outwards from -10 m
  EXPECT_EQ(c.trolley, 0.0);
  c.trolley = 0.5;
  ApplyGantryLmiCutouts(r, -10.0, &c);
  EXPECT_EQ(c.trolley, 0.5);
  r.cutout = false;
  c.hoist = 0.7;
  c.trolley = -0.5;
  ApplyGantryLmiCutouts(r, -10.0, &c);
  EXPECT_EQ(c.hoist, 0.7);
  EXPECT_EQ(c.trolley, -0.5);
}

}  // namespace
}  // namespace liftsim::crane_control
