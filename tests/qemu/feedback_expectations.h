#pragma once
// gtest expectations on one liftsim run driven by the joystick sequence of drive.sh (neutral,
// slew right, boom up, lower the hook, neutral, slew right then silence), with its HIL feedback
// captured: used by the SocketCAN VM test (wall-clock capture) and the candump CLI test (capture
// stamped in simulation time).

#include <nlohmann/json.hpp>
#include <string>

#include "feedback_check.h"
#include "liftsim/io/dbc.h"

namespace liftsim::qemu_test {

struct RunUnderTest {
  DecodedCapture capture;  // feedback frames and the joystick frames (one time base)
  Csv csv;                 // liftsim --csv output at 50 Hz
  nlohmann::json summary;  // liftsim --summary-json output
  double dt_s = 0.001;
  // The capture's stamps are wall-clock times (candump on a live bus): rates are checked with
  // a tolerance. Otherwise they are simulation times (a candump:FILE transmitter): exact.
  bool wall_clock = true;
  double rate_tolerance = 0.15;  // relative, wall clock only
  // Nominal drive speeds of tests/qemu/vm_crane.yaml.
  double slew_speed_degps = 6.0;
  double luff_speed_degps = 3.0;
  double hoist_speed_mps = 0.5;
};

// Each adds gtest failures; all are safe to call on an empty or broken run.
void ExpectFramesWellFormed(const RunUnderTest& run);
void ExpectConfiguredRates(const RunUnderTest& run);
void ExpectCountersMatchCapture(const RunUnderTest& run);
void ExpectValuesMatchTheCraneState(const RunUnderTest& run);
void ExpectCommandedDirections(const RunUnderTest& run);
void ExpectWatchdogAlarmAndStop(const RunUnderTest& run);

}  // namespace liftsim::qemu_test
