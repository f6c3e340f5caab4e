#include "liftsim/io/joystick_mapping.h"

#include <gtest/gtest.h>

#include <cmath>

namespace liftsim::io {
namespace {

JoystickReading Stick(double x, double y) {
  return InterpretBjm(BjmFieldsFromAxes(x, y));
}

TEST(JoystickMappingTest, DefaultBindingsAndSigns) {
  const JoystickMapping m;
  EXPECT_EQ(m.slew.pgn, kPgnBjm1);
  EXPECT_EQ(m.slew.axis, JoystickAxis::kX);
  EXPECT_EQ(m.luff.pgn, kPgnBjm1);
  EXPECT_EQ(m.luff.axis, JoystickAxis::kY);
  EXPECT_EQ(m.hoist.pgn, kPgnBjm2);
  EXPECT_EQ(m.hoist.axis, JoystickAxis::kY);
  EXPECT_EQ(m.deadband, 0.02);
  EXPECT_EQ(m.source_address, kAnySourceAddress);
  EXPECT_STREQ(CheckJoystickMapping(m), "");

  // Stick right: crane turns right (clockwise from above): negative slew command.
  EXPECT_EQ(MapAxis(m.slew, m.deadband, Stick(1.0, 0.0)), -1.0);
  EXPECT_EQ(MapAxis(m.slew, m.deadband, Stick(-1.0, 0.0)), 1.0);
  // Stick forward: boom down: negative luff.
  EXPECT_EQ(MapAxis(m.luff, m.deadband, Stick(0.0, 1.0)), -1.0);
  // (BJM2) stick forward: lower the hook: negative hoist.
  EXPECT_EQ(MapAxis(m.hoist, m.deadband, Stick(0.0, 1.0)), -1.0);
  EXPECT_DOUBLE_EQ(MapAxis(m.hoist, m.deadband, Stick(0.0, -0.51)), 0.5);
}

TEST(JoystickMappingTest, DeadbandGivesExactZeroAndIsContinuous) {
  EXPECT_EQ(ApplyDeadband(0.0, 0.02), 0.0);
  EXPECT_EQ(ApplyDeadband(0.02, 0.02), 0.0);  // |v| <= deadband
  EXPECT_EQ(ApplyDeadband(-0.02, 0.02), 0.0);
  EXPECT_GT(ApplyDeadband(0.021, 0.02), 0.0);
  EXPECT_LT(ApplyDeadband(0.021, 0.02), 0.002);
  EXPECT_DOUBLE_EQ(ApplyDeadband(0.51, 0.02), 0.5);
  EXPECT_DOUBLE_EQ(ApplyDeadband(-0.51, 0.02), -0.5);
  EXPECT_EQ(ApplyDeadband(1.0, 0.02), 1.0);
  EXPECT_EQ(ApplyDeadband(-1.0, 0.02), -1.0);
  EXPECT_EQ(ApplyDeadband(0.3, 0.0), 0.3);
  EXPECT_EQ(ApplyDeadband(std::nan(""), 0.02), 0.0);
  // A centred stick (position 0..20 of 1000) gives exactly 0, never -0.0.
  const JoystickMapping m;
  for (double x : {0.0, 0.001, -0.02, 0.02}) {
    const double v = MapAxis(m.slew, m.deadband, Stick(x, 0.0));
    EXPECT_EQ(v, 0.0) << x;
    EXPECT_FALSE(std::signbit(v)) << x;
  }
}

TEST(JoystickMappingTest, InvalidAxesGiveZero) {
  BjmFields f = BjmFieldsFromAxes(0.8, 0.8);
  f.x.position = kBjmPositionNotAvailable;
  const JoystickReading r = InterpretBjm(f);
  const JoystickMapping m;
  EXPECT_EQ(StickValue(r, JoystickAxis::kX), 0.0);
  EXPECT_EQ(MapAxis(m.slew, m.deadband, r), 0.0);
  EXPECT_NE(MapAxis(m.luff, m.deadband, r), 0.0);
}

TEST(JoystickMappingTest, UnboundAxisAndGainClamp) {
  const AxisBinding unbound{};
  EXPECT_EQ(MapAxis(unbound, 0.02, Stick(1.0, 1.0)), 0.0);
  const AxisBinding strong{kPgnBjm1, JoystickAxis::kX, 3.0};
  EXPECT_EQ(MapAxis(strong, 0.0, Stick(0.5, 0.0)), 1.0);
}

TEST(JoystickMappingTest, SourceAddressRestriction) {
  JoystickMapping m;
  EXPECT_TRUE(AcceptsSourceAddress(m, 0x33));
  EXPECT_TRUE(AcceptsSourceAddress(m, 0xFE));
  m.source_address = 0x33;
  EXPECT_TRUE(AcceptsSourceAddress(m, 0x33));
  EXPECT_FALSE(AcceptsSourceAddress(m, 0x34));
}

TEST(JoystickMappingTest, CheckRejectsBadMappings) {
  JoystickMapping m;
  m.hoist.pgn = kPgnEjm1;
  EXPECT_STRNE(CheckJoystickMapping(m), "");
  m = JoystickMapping{};
  m.deadband = 1.0;
  EXPECT_STRNE(CheckJoystickMapping(m), "");
  m = JoystickMapping{};
  m.source_address = 256;
  EXPECT_STRNE(CheckJoystickMapping(m), "");
  m = JoystickMapping{};
  m.luff.gain = std::nan("");
  EXPECT_STRNE(CheckJoystickMapping(m), "");
}

}  // namespace
}  // namespace liftsim::io
