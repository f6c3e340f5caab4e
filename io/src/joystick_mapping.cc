#include "liftsim/io/joystick_mapping.h"

#include <algorithm>
#include <cmath>

namespace liftsim::io {
namespace {

bool BindingOk(const AxisBinding& b) {
  const bool pgn_ok = b.pgn == 0 || b.pgn == kPgnBjm1 || b.pgn == kPgnBjm2 || b.pgn == kPgnBjm3;
  return pgn_ok && std::isfinite(b.gain);
}

}  // namespace

double StickValue(const JoystickReading& reading, JoystickAxis axis) {
  if (axis == JoystickAxis::kX) return reading.x_valid ? reading.x : 0.0;
  return reading.y_valid ? reading.y : 0.0;
}

double ApplyDeadband(double value, double deadband) {
  const double magnitude = std::fabs(value);
  if (!(magnitude > deadband)) return 0.0;  // also maps NaN to 0
  const double scaled = std::min(1.0, (magnitude - deadband) / (1.0 - deadband));
  return value < 0 ? -scaled : scaled;
}

double MapAxis(const AxisBinding& binding, double deadband, const JoystickReading& reading) {
  if (binding.pgn == 0) return 0.0;
  const double v = binding.gain * ApplyDeadband(StickValue(reading, binding.axis), deadband);
  return std::clamp(v, -1.0, 1.0) + 0.0;  // + 0.0 turns -0.0 into 0.0
}

bool AcceptsSourceAddress(const JoystickMapping& mapping, std::uint8_t source_address) {
  return mapping.source_address == kAnySourceAddress ||
         mapping.source_address == static_cast<int>(source_address);
}

const char* CheckJoystickMapping(const JoystickMapping& mapping) {
  if (!BindingOk(mapping.slew)) return "slew binding: PGN must be BJM1, BJM2 or BJM3, gain finite";
  if (!BindingOk(mapping.luff)) return "luff binding: PGN must be BJM1, BJM2 or BJM3, gain finite";
  if (!BindingOk(mapping.hoist)) {
    return "hoist binding: PGN must be BJM1, BJM2 or BJM3, gain finite";
  }
  if (!(mapping.deadband >= 0.0 && mapping.deadband < 1.0)) return "deadband must be in [0, 1)";
  if (mapping.source_address != kAnySourceAddress &&
      (mapping.source_address < 0 || mapping.source_address > 255)) {
    return "source address must be 0..255 or kAnySourceAddress";
  }
  return "";
}

}  // namespace liftsim::io
