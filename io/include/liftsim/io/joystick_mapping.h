#pragma once
// How joystick axes drive one crane's command (liftsim::CraneCommand, whose signs are physical;
// see rt_core/inputs.h). The default mapping:
//   BJM1 X (stick right > 0) -> slew,  gain -1: stick right = crane turns right = clockwise seen
//                                         from above = negative slew command
//   BJM1 Y (stick forward > 0) -> luff, gain -1: stick forward = boom down = negative luff
//   BJM2 Y (stick forward > 0) -> hoist, gain -1: stick forward = lower the hook = negative hoist
// Frames are matched on the PGN; by default any source address is accepted.

#include <cstdint>

#include "liftsim/io/bjm.h"
#include "liftsim/io/j1939.h"

namespace liftsim::io {

enum class JoystickAxis { kX, kY };

// One crane axis: command = gain * deadbanded(stick axis of the message with this PGN).
// pgn 0 leaves the crane axis unbound (always 0).
struct AxisBinding {
  std::uint32_t pgn = 0;  // kPgnBjm1, kPgnBjm2 or kPgnBjm3
  JoystickAxis axis = JoystickAxis::kX;
  double gain = 1.0;  // normally +1 or -1; the result is clamped to [-1, 1]
};

inline constexpr int kAnySourceAddress = -1;

struct JoystickMapping {
  AxisBinding slew{kPgnBjm1, JoystickAxis::kX, -1.0};
  AxisBinding luff{kPgnBjm1, JoystickAxis::kY, -1.0};
  AxisBinding hoist{kPgnBjm2, JoystickAxis::kY, -1.0};
  // Stick deflections with |v| <= deadband give exactly 0; beyond it the output is rescaled,
  // (|v| - deadband) / (1 - deadband) with the sign of v, so it is continuous and reaches 1.
  double deadband = 0.02;
  int source_address = kAnySourceAddress;  // 0..255 to accept one joystick only
};

// The value of one axis of a reading: 0 when the axis is not valid.
double StickValue(const JoystickReading& reading, JoystickAxis axis);

// Deadband as documented on JoystickMapping::deadband (deadband in [0, 1)).
double ApplyDeadband(double value, double deadband);

// gain * ApplyDeadband(StickValue(reading, binding.axis)), clamped to [-1, 1].
double MapAxis(const AxisBinding& binding, double deadband, const JoystickReading& reading);

bool AcceptsSourceAddress(const JoystickMapping& mapping, std::uint8_t source_address);

// Empty if the mapping is usable, else a one-line reason (bad PGN, deadband, gain, address).
const char* CheckJoystickMapping(const JoystickMapping& mapping);

}  // namespace liftsim::io
