#include "status_line.h"

#include <gtest/gtest.h>

#include <numbers>

namespace liftsim::app {
namespace {

TEST(StatusLine, ShowsTimeJointsTensionAndWatchdog) {
  Model m;
  CraneModel c;
  c.id = "main";
  m.cranes.push_back(c);
  Snapshot s;
  s.outputs.time_s = 12.5;
  s.outputs.cranes[0].slew_rad = std::numbers::pi / 2;
  s.outputs.cranes[0].tension_N = 490500.0;
  s.outputs.cranes[0].command.slew = -0.5;
  StatusExtras e;
  e.wall_elapsed_s = 12.5;
  e.has_can = true;
  e.watchdog_neutral = true;
  const std::string line = FormatStatusLine(m, s, e);
  EXPECT_NE(line.find("t   12.50 s"), std::string::npos) << line;
  EXPECT_NE(line.find("x1.00"), std::string::npos) << line;
  EXPECT_NE(line.find("slew   90.0 deg"), std::string::npos) << line;
  EXPECT_NE(line.find("490.5 kN"), std::string::npos) << line;
  EXPECT_NE(line.find("-0.50"), std::string::npos) << line;
  EXPECT_NE(line.find("no joystick"), std::string::npos) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos);
}

TEST(StatusLine, ShowsAGantryCranesTravelAndTrolley) {
  Model m;
  CraneModel c;
  c.id = "goliath";
  c.kind = CraneKind::kGantry;
  m.cranes.push_back(c);
  Snapshot s;
  s.outputs.cranes[0].travel_m = 15.25;
  s.outputs.cranes[0].trolley_m = -4.5;
  s.outputs.cranes[0].command.trolley = 0.75;
  const std::string line = FormatStatusLine(m, s, StatusExtras{});
  EXPECT_NE(line.find("goliath travel   15.25 m trolley  -4.50 m"), std::string::npos) << line;
  EXPECT_NE(line.find("+0.75"), std::string::npos) << line;
  EXPECT_EQ(line.find("slew"), std::string::npos) << line;
}

TEST(StatusLine, ShowsJoystickEstopNeutralHoldAndIgnoredFrames) {
  Model m;
  m.cranes.emplace_back();
  Snapshot s;
  StatusExtras e;
  e.has_can = true;
  e.neutral_hold = true;
  std::string line = FormatStatusLine(m, s, e);
  EXPECT_NE(line.find("can ok | stick to neutral"), std::string::npos) << line;
  EXPECT_EQ(line.find("ignored"), std::string::npos) << line;
  e.emergency_stop = true;
  e.bad_frames = 7;
  line = FormatStatusLine(m, s, e);
  EXPECT_NE(line.find("E-STOP"), std::string::npos) << line;
  EXPECT_EQ(line.find("stick to neutral"), std::string::npos) << line;  // the e-stop says it
  EXPECT_NE(line.find("7 frames ignored"), std::string::npos) << line;
}

TEST(StatusLine, ShowsCanBusAlarmsBeforeTheJoystickState) {
  Model m;
  m.cranes.emplace_back();
  Snapshot s;
  StatusExtras e;
  e.has_can = true;
  e.can_alarm = "bus-off";
  std::string line = FormatStatusLine(m, s, e);
  EXPECT_NE(line.find(" | can: bus-off"), std::string::npos) << line;
  EXPECT_EQ(line.find("can ok"), std::string::npos) << line;  // not ok with an alarm on
  e.can_alarm = "interface down";
  e.watchdog_neutral = true;
  line = FormatStatusLine(m, s, e);
  EXPECT_NE(line.find(" | can: interface down | can: no joystick (neutral)"), std::string::npos)
      << line;
  e.can_alarm.clear();
  e.watchdog_neutral = false;
  EXPECT_NE(FormatStatusLine(m, s, e).find(" | can ok"), std::string::npos);
}

}  // namespace
}  // namespace liftsim::app
