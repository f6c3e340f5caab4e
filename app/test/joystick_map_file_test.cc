#include "joystick_map_file.h"

#include <gtest/gtest.h>

#include <string>

namespace liftsim::app {
namespace {

std::string AllErrors(const JoystickMapLoad& r) {
  std::string s;
  for (const std::string& e : r.errors)
    s += e + "\n";
  return s;
}

TEST(JoystickMapFile, LoadsTheExample) {
  const JoystickMapLoad r =
      LoadJoystickMapFile(LIFTSIM_JOYSTICK_CONFIG_DIR "/two_joysticks_deadman.yaml");
  ASSERT_TRUE(r.ok()) << AllErrors(r);
  ASSERT_EQ(r.map.cranes.size(), 2u);
  EXPECT_EQ(r.map.watchdog_timeout_ns, 200'000'000);
  EXPECT_EQ(r.map.max_frames_per_step, 256);
  const io::JoystickMapping& a = r.map.cranes[0];
  EXPECT_TRUE(a.deadman_required);
  EXPECT_EQ(a.slew.pgn, io::kPgnBjm1);
  EXPECT_EQ(a.slew.source_address, 0x33);
  EXPECT_EQ(a.slew.gain, -1.0);
  EXPECT_EQ(a.slew.deadband, 0.03);
  EXPECT_EQ(a.hoist.source_address, 0x34);
  EXPECT_EQ(a.hoist.axis, io::JoystickAxis::kY);
  EXPECT_EQ(a.hoist.curve.kind, io::ResponseCurveKind::kExpo);
  EXPECT_EQ(a.hoist.curve.factor, 0.4);
  EXPECT_EQ(a.jib.curve.kind, io::ResponseCurveKind::kPower);
  EXPECT_EQ(a.jib.curve.factor, 1.5);
  EXPECT_EQ(a.emergency_stop.button, 1);
  EXPECT_EQ(a.deadman.button, 2);
  EXPECT_EQ(a.ahc_toggle.source_address, 0x34);
  EXPECT_EQ(a.constant_tension_toggle.button, 2);
  const io::JoystickMapping& b = r.map.cranes[1];
  EXPECT_EQ(b.slew.profile, io::JoystickProfile::kDbc);
  EXPECT_TRUE(b.slew.dbc.resolved);
  EXPECT_EQ(b.slew.dbc.ref.can_id, 0x500U);
  EXPECT_FALSE(b.slew.dbc.ref.extended);
  EXPECT_EQ(b.slew.dbc.field.length, 16);
  EXPECT_EQ(b.hoist.dbc.field.start_bit, 16);
  EXPECT_EQ(b.emergency_stop.dbc.field.start_bit, 32);
  EXPECT_FALSE(io::IsBound(b.luff));  // not listed under axes: unbound
  EXPECT_EQ(io::CheckJoystickMapping(b), "");

  // The i-th --can gets the i-th entry; inputs beyond the list keep the default mapping.
  const io::CanCommandInputConfig c0 = CanInputConfigFor(&r.map, 0);
  EXPECT_EQ(c0.crane_index, 0);
  EXPECT_TRUE(c0.mapping.deadman_required);
  const io::CanCommandInputConfig c2 = CanInputConfigFor(&r.map, 2);
  EXPECT_EQ(c2.crane_index, 2);
  EXPECT_EQ(c2.mapping.hoist.pgn, io::kPgnBjm2);
  EXPECT_EQ(CanInputConfigFor(nullptr, 1).mapping.slew.pgn, io::kPgnBjm1);
}

TEST(JoystickMapFile, NoAxesKeepsTheDefaults) {
  const JoystickMapLoad r = ParseJoystickMap(
      "liftsim_joystick_map: 1\ncranes:\n  - buttons: {emergency_stop: {message: BJM2, button: "
      "3}}\n",
      "m.yaml", "");
  ASSERT_TRUE(r.ok()) << AllErrors(r);
  EXPECT_EQ(r.map.cranes[0].slew.pgn, io::kPgnBjm1);
  EXPECT_EQ(r.map.cranes[0].hoist.pgn, io::kPgnBjm2);
  EXPECT_EQ(r.map.cranes[0].emergency_stop.pgn, io::kPgnBjm2);
  EXPECT_EQ(r.map.cranes[0].emergency_stop.button, 3);
}

TEST(JoystickMapFile, GantryTravelAndTrolleyAxes) {
  const JoystickMapLoad r = ParseJoystickMap(
      "liftsim_joystick_map: 1\n"
      "cranes:\n"
      "  - axes:\n"
      "      travel: {message: BJM1, axis: x, gain: 1, source_address: 0x33}\n"
      "      trolley: {message: BJM1, axis: y, gain: -1, deadband: 0.05, curve: expo, "
      "factor: 0.3}\n"
      "      hoist: {message: BJM2, axis: y, gain: -1}\n",
      "m.yaml", "");
  ASSERT_TRUE(r.ok()) << AllErrors(r);
  const io::JoystickMapping& m = r.map.cranes[0];
  EXPECT_EQ(m.travel.pgn, io::kPgnBjm1);
  EXPECT_EQ(m.travel.axis, io::JoystickAxis::kX);
  EXPECT_EQ(m.travel.gain, 1.0);
  EXPECT_EQ(m.travel.source_address, 0x33);
  EXPECT_EQ(m.trolley.axis, io::JoystickAxis::kY);
  EXPECT_EQ(m.trolley.gain, -1.0);
  EXPECT_EQ(m.trolley.deadband, 0.05);
  EXPECT_EQ(m.trolley.curve.kind, io::ResponseCurveKind::kExpo);
  EXPECT_EQ(m.hoist.pgn, io::kPgnBjm2);
  // Axes not listed are unbound, as for a boom crane's map.
  EXPECT_FALSE(io::IsBound(m.slew));
  EXPECT_FALSE(io::IsBound(m.luff));
  EXPECT_FALSE(io::IsBound(m.jib));
  // Without axes, travel and trolley stay unbound (the boom crane's default).
  const JoystickMapLoad d = ParseJoystickMap(
      "liftsim_joystick_map: 1\ncranes:\n  - deadman_required: false\n", "m.yaml", "");
  ASSERT_TRUE(d.ok()) << AllErrors(d);
  EXPECT_FALSE(io::IsBound(d.map.cranes[0].travel));
  EXPECT_FALSE(io::IsBound(d.map.cranes[0].trolley));
  EXPECT_EQ(d.map.cranes[0].slew.pgn, io::kPgnBjm1);
}

TEST(JoystickMapFile, TravelAndTrolleyErrors) {
  JoystickMapLoad r = ParseJoystickMap(
      "liftsim_joystick_map: 1\n"
      "cranes:\n"
      "  - axes:\n"
      "      travel: {message: BJM1, axis: theta}\n"
      "      trolly: {message: BJM1, axis: y}\n",
      "bad.yaml", "");
  ASSERT_FALSE(r.ok());
  const std::string all = AllErrors(r);
  EXPECT_NE(all.find("bad.yaml:5:7: cranes[0].axes.trolly: unknown key (expected one of slew, "
                     "luff, hoist, jib, travel, trolley)"),
            std::string::npos)
      << all;
  r = ParseJoystickMap(
      "liftsim_joystick_map: 1\ncranes:\n  - axes: {travel: {message: BJM1, axis: theta}}\n",
      "m.yaml", "");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0], "m.yaml:3:5: cranes[0]: travel: a BJM has no theta axis (EJM1 has)");
  r = ParseJoystickMap(
      "liftsim_joystick_map: 1\ndbc: vendor_console.dbc\ncranes:\n"
      "  - axes: {trolley: {dbc: VendorConsole, signal: Nope, full: 1}}\n",
      "m.yaml", LIFTSIM_JOYSTICK_CONFIG_DIR);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0],
            "m.yaml:4:5: cranes[0]: trolley: DBC message 'VendorConsole' has no signal 'Nope'");
}

TEST(JoystickMapFile, ErrorsNameFileLineAndColumn) {
  const std::string text =
      "liftsim_joystick_map: 1\n"                                         // 1
      "cranes:\n"                                                         // 2
      "  - axes:\n"                                                       // 3
      "      slew: {message: BJM7, axis: x}\n"                            // 4
      "      luff: {message: BJM1, axis: q, gain: abc}\n"                 // 5
      "      hoist: {message: BJM2, axis: y, curve: expo}\n"              // 6
      "    buttons:\n"                                                    // 7
      "      deadman: {message: BJM1, button: 2, source_address: 300}\n"  // 8
      "    deadmen_required: true\n";                                     // 9
  const JoystickMapLoad r = ParseJoystickMap(text, "bad.yaml", "");
  ASSERT_FALSE(r.ok());
  const std::string all = AllErrors(r);
  EXPECT_NE(all.find("bad.yaml:4:23: cranes[0].axes.slew.message: unknown message 'BJM7'"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("bad.yaml:5:35: cranes[0].axes.luff.axis: expected x, y or theta"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("bad.yaml:5:44: cranes[0].axes.luff.gain: expected a number"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("bad.yaml:6:"), std::string::npos) << all;  // expo without factor
  EXPECT_NE(all.find("needs 'factor'"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:8:"), std::string::npos) << all;
  EXPECT_NE(all.find("source_address: must be 0..255"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.yaml:9:5: cranes[0].deadmen_required: unknown key"), std::string::npos)
      << all;
  // In file order.
  EXPECT_EQ(r.errors.front().rfind("bad.yaml:4:23:", 0), 0u) << all;
  EXPECT_EQ(r.errors.back().rfind("bad.yaml:9:5:", 0), 0u) << all;
}

TEST(JoystickMapFile, SemanticErrorsFromTheMappingCheck) {
  JoystickMapLoad r = ParseJoystickMap(
      "liftsim_joystick_map: 1\ncranes:\n  - deadman_required: true\n", "m.yaml", "");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0], "m.yaml:3:5: cranes[0]: deadman: required but no deadman button is bound");
  r = ParseJoystickMap(
      "liftsim_joystick_map: 1\ncranes:\n  - axes: {jib: {dbc: Console, signal: Jib, full: 1}}\n",
      "m.yaml", "");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].find("'dbc' inputs need a DBC file"), std::string::npos) << r.errors[0];
  r = ParseJoystickMap(
      "liftsim_joystick_map: 1\ndbc: vendor_console.dbc\ncranes:\n"
      "  - axes: {jib: {dbc: VendorConsole, signal: Nope, full: 1}}\n",
      "m.yaml", LIFTSIM_JOYSTICK_CONFIG_DIR);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0],
            "m.yaml:4:5: cranes[0]: jib: DBC message 'VendorConsole' has no signal 'Nope'");
  r = ParseJoystickMap("liftsim_joystick_map: 2\ncranes: []\n", "m.yaml", "");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0],
            "m.yaml:1:23: liftsim_joystick_map: unsupported version 2 (this liftsim reads 1)");
  r = ParseJoystickMap("cranes: [\n", "m.yaml", "");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].rfind("m.yaml:", 0), 0u) << r.errors[0];
  EXPECT_FALSE(LoadJoystickMapFile("/nonexistent/map.yaml").ok());
}

}  // namespace
}  // namespace liftsim::app
