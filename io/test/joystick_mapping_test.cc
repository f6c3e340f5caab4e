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
  EXPECT_EQ(m.slew.deadband, 0.02);
  EXPECT_EQ(m.slew.source_address, kAnySourceAddress);
  EXPECT_EQ(m.slew.curve.kind, ResponseCurveKind::kLinear);
  EXPECT_FALSE(IsBound(m.jib));
  EXPECT_FALSE(IsBound(m.travel));
  EXPECT_FALSE(IsBound(m.trolley));
  EXPECT_FALSE(IsBound(m.emergency_stop));
  EXPECT_FALSE(IsBound(m.deadman));
  EXPECT_FALSE(m.deadman_required);
  EXPECT_EQ(CheckJoystickMapping(m), "");

  // Stick right: crane turns right (clockwise from above): negative slew command.
  EXPECT_EQ(MapAxis(m.slew, Stick(1.0, 0.0)), -1.0);
  EXPECT_EQ(MapAxis(m.slew, Stick(-1.0, 0.0)), 1.0);
  // Stick forward: boom down: negative luff.
  EXPECT_EQ(MapAxis(m.luff, Stick(0.0, 1.0)), -1.0);
  // (BJM2) stick forward: lower the hook: negative hoist.
  EXPECT_EQ(MapAxis(m.hoist, Stick(0.0, 1.0)), -1.0);
  EXPECT_DOUBLE_EQ(MapAxis(m.hoist, Stick(0.0, -0.51)), 0.5);  // (0.51 - 0.02) / 0.98
}

TEST(JoystickMappingTest, DeadbandGivesExactZero) {
  const JoystickMapping m;
  for (double x : {0.0, 0.001, -0.02, 0.02}) {
    const double v = MapAxis(m.slew, Stick(x, 0.0));
    EXPECT_EQ(v, 0.0) << x;
    EXPECT_FALSE(std::signbit(v)) << x;
  }
  EXPECT_GT(-MapAxis(m.slew, Stick(0.021, 0.0)), 0.0);
}

TEST(JoystickMappingTest, ShapeAppliesDeadbandCurveAndGain) {
  AxisBinding b = J1939Axis(kPgnBjm1, JoystickAxis::kX, -0.8);
  b.deadband = 0.1;
  b.curve = {ResponseCurveKind::kExpo, 0.4};
  // stick 0.55 -> u = (0.55 - 0.1) / 0.9 = 0.5 -> (1 - 0.4) 0.5 + 0.4 0.125 = 0.35 -> * -0.8
  EXPECT_NEAR(ShapeAxis(b, 0.55), -0.28, 1e-12);
  b.curve = {ResponseCurveKind::kPower, 3.0};
  EXPECT_NEAR(ShapeAxis(b, -0.55), 0.1, 1e-12);  // -(0.5^3) * -0.8
  b.gain = 3.0;
  b.curve = {};
  EXPECT_EQ(ShapeAxis(b, 0.9), 1.0);  // clamped
  EXPECT_EQ(ShapeAxis(b, std::nan("")), 0.0);
}

TEST(JoystickMappingTest, InvalidAxesGiveZero) {
  BjmFields f = BjmFieldsFromAxes(0.8, 0.8);
  f.x.position = kBjmPositionNotAvailable;
  const JoystickReading r = InterpretBjm(f);
  const JoystickMapping m;
  EXPECT_EQ(StickValue(r, JoystickAxis::kX), 0.0);
  EXPECT_EQ(MapAxis(m.slew, r), 0.0);
  EXPECT_NE(MapAxis(m.luff, r), 0.0);
  f.x.position = kBjmPositionError;
  EXPECT_EQ(MapAxis(m.slew, InterpretBjm(f)), 0.0);
}

TEST(JoystickMappingTest, UnboundAxis) {
  const AxisBinding unbound{};
  EXPECT_FALSE(IsBound(unbound));
  EXPECT_EQ(MapAxis(unbound, Stick(1.0, 1.0)), 0.0);
}

TEST(JoystickMappingTest, CheckRejectsBadMappings) {
  const auto check = [](auto edit) {
    JoystickMapping m;
    edit(&m);
    return CheckJoystickMapping(m);
  };
  EXPECT_EQ(check([](JoystickMapping* m) { m->slew.pgn = 0x1234; }),
            "slew: PGN must be BJM1, BJM2 or BJM3");
  EXPECT_EQ(check([](JoystickMapping* m) { m->luff.deadband = 1.0; }),
            "luff: deadband must be in [0, 1)");
  EXPECT_EQ(check([](JoystickMapping* m) { m->hoist.gain = std::nan(""); }),
            "hoist: gain must be finite");
  EXPECT_EQ(check([](JoystickMapping* m) { m->slew.source_address = 300; }),
            "slew: source address must be 0..255 or any");
  EXPECT_EQ(check([](JoystickMapping* m) { m->slew.axis = JoystickAxis::kTheta; }),
            "slew: a BJM has no theta axis (EJM1 has)");
  EXPECT_EQ(check([](JoystickMapping* m) {
              m->jib = J1939Axis(kPgnBjm1, JoystickAxis::kX, 1.0);
              m->jib.profile = JoystickProfile::kEjm;
            }),
            "jib: the EJM profile needs PGN EJM1");
  EXPECT_EQ(check([](JoystickMapping* m) {
              m->jib.curve = {ResponseCurveKind::kExpo, 2.0};
              m->jib.pgn = kPgnBjm3;
            }),
            "jib: expo factor must be in [0, 1]");
  EXPECT_EQ(
      check([](JoystickMapping* m) { m->travel = J1939Axis(kPgnBjm1, JoystickAxis::kTheta, 1.0); }),
      "travel: a BJM has no theta axis (EJM1 has)");
  EXPECT_EQ(check([](JoystickMapping* m) {
              m->trolley = J1939Axis(kPgnBjm2, JoystickAxis::kY, 1.0);
              m->trolley.deadband = -0.1;
            }),
            "trolley: deadband must be in [0, 1)");
  EXPECT_EQ(check([](JoystickMapping* m) {
              m->trolley.profile = JoystickProfile::kDbc;
              m->trolley.dbc.message = "Console";
            }),
            "trolley: DBC message 'Console' not resolved (no DBC file given?)");
  EXPECT_EQ(check([](JoystickMapping* m) { m->emergency_stop = BjmButton(kPgnBjm1, 13); }),
            "emergency_stop: button must be 1..12");
  EXPECT_EQ(check([](JoystickMapping* m) { m->deadman_required = true; }),
            "deadman: required but no deadman button is bound");
  EXPECT_EQ(check([](JoystickMapping* m) {
              m->ahc_toggle.profile = JoystickProfile::kDbc;
              m->ahc_toggle.dbc.message = "Console";
            }),
            "ahc: DBC message 'Console' not resolved (no DBC file given?)");
  EXPECT_EQ(check([](JoystickMapping* m) {
              m->jib = J1939Axis(kPgnEjm1, JoystickAxis::kTheta, 1.0);
              m->deadman = BjmButton(kPgnBjm2, 12);
              m->deadman_required = true;
            }),
            "");
}

TEST(JoystickMappingTest, ResolvesDbcBindings) {
  const DbcLoadResult r = ParseDbc(R"(BO_ 1280 Console: 8 C
 SG_ Jib : 0|16@1- (0.01,0) [-100|100] "%" liftsim
 SG_ Stop : 16|1@1+ (1,0) [0|1] "" liftsim
)",
                                   "console.dbc");
  ASSERT_TRUE(r.ok()) << r.error;
  JoystickMapping m;
  m.jib.profile = JoystickProfile::kDbc;
  m.jib.dbc.message = "Console";
  m.jib.dbc.signal = "Jib";
  m.jib.dbc.full = 100.0;
  m.emergency_stop.profile = JoystickProfile::kDbc;
  m.emergency_stop.dbc.message = "Console";
  m.emergency_stop.dbc.signal = "Stop";
  EXPECT_EQ(ResolveDbcBindings(r.database, &m), "");
  EXPECT_TRUE(m.jib.dbc.resolved);
  EXPECT_EQ(m.jib.dbc.ref.can_id, 0x500U);
  EXPECT_EQ(m.emergency_stop.dbc.field.start_bit, 16);
  EXPECT_EQ(CheckJoystickMapping(m), "");
  m.hoist.profile = JoystickProfile::kDbc;
  m.hoist.dbc.message = "Console";
  m.hoist.dbc.signal = "Missing";
  EXPECT_EQ(ResolveDbcBindings(r.database, &m),
            "hoist: DBC message 'Console' has no signal 'Missing'");
}

// A gantry crane's travel and trolley: bound like the jib, resolved and checked by name.
TEST(JoystickMappingTest, TravelAndTrolleyAreBoundResolvedAndChecked) {
  const DbcLoadResult r = ParseDbc(R"(BO_ 1280 Console: 8 C
 SG_ Travel : 0|16@1- (0.01,0) [-100|100] "%" liftsim
 SG_ Trolley : 16|16@1- (0.01,0) [-100|100] "%" liftsim
)",
                                   "console.dbc");
  ASSERT_TRUE(r.ok()) << r.error;
  JoystickMapping m;
  m.travel = J1939Axis(kPgnBjm3, JoystickAxis::kX, 1.0);
  m.trolley.profile = JoystickProfile::kDbc;
  m.trolley.dbc.message = "Console";
  m.trolley.dbc.signal = "Trolley";
  m.trolley.dbc.full = 100.0;
  EXPECT_TRUE(IsBound(m.travel));
  EXPECT_TRUE(IsBound(m.trolley));
  EXPECT_EQ(CheckJoystickMapping(m),
            "trolley: DBC message 'Console' not resolved (no DBC file "
            "given?)");
  EXPECT_EQ(ResolveDbcBindings(r.database, &m), "");
  EXPECT_TRUE(m.trolley.dbc.resolved);
  EXPECT_EQ(m.trolley.dbc.field.start_bit, 16);
  EXPECT_EQ(CheckJoystickMapping(m), "");
  EXPECT_EQ(MapAxis(m.travel, Stick(1.0, 0.0)), 1.0);
  EXPECT_EQ(MapAxis(m.travel, Stick(0.0, 1.0)), 0.0);
  m.travel.profile = JoystickProfile::kDbc;
  m.travel.dbc.message = "Console";
  m.travel.dbc.signal = "Portal";
  EXPECT_EQ(ResolveDbcBindings(r.database, &m),
            "travel: DBC message 'Console' has no signal 'Portal'");
}

}  // namespace
}  // namespace liftsim::io
