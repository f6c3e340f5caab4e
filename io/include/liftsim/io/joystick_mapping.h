#pragma once
// How joystick axes and buttons drive one crane's command (liftsim::CraneCommand, whose signs are
// physical; see rt_core/inputs.h). The default mapping keeps liftsim's original behaviour:
//   BJM1 X (stick right > 0) -> slew,  gain -1: stick right = crane turns right = clockwise seen
//                                         from above = negative slew command
//   BJM1 Y (stick forward > 0) -> luff, gain -1: stick forward = boom down = negative luff
//   BJM2 Y (stick forward > 0) -> hoist, gain -1: stick forward = lower the hook = negative hoist
// any source address, deadband 0.02, linear curve; jib, travel, trolley and the buttons unbound,
// no deadman. travel and trolley drive a gantry crane's portal and trolley (a boom crane ignores
// them, as a gantry crane ignores slew, luff and jib).
//
// An input names a message by profile: kBjm (BJM1/2/3, PGN given), kEjm (EJM1), or kDbc (any
// message of a DBC file, resolved with ResolveDbcBindings before use), and a source address
// (kAnySourceAddress or 0..255; several joysticks of the same PGN are told apart by it).

#include <cstdint>
#include <string>

#include "liftsim/io/bjm.h"
#include "liftsim/io/dbc.h"
#include "liftsim/io/j1939.h"
#include "liftsim/io/joystick/dbc_input.h"
#include "liftsim/io/joystick/response_curve.h"

namespace liftsim::io {

enum class JoystickProfile { kBjm, kEjm, kDbc };
enum class JoystickAxis { kX, kY, kTheta };  // kTheta: EJM1 only

inline constexpr int kAnySourceAddress = -1;

// The generic profile: a DBC message and signal. Axis: the normalised stick value is
// (physical - neutral) / (full - neutral), clamped to [-1, 1] (full: the physical value at full
// positive deflection). Button: pressed while the raw value equals pressed_raw.
struct DbcBinding {
  std::string message;
  std::string signal;
  double neutral = 0.0;
  double full = 1.0;
  std::int64_t pressed_raw = 1;
  // Filled by ResolveDbcBindings.
  bool resolved = false;
  DbcMessageRef ref;
  DbcSignalField field;
};

// One crane axis: command = clamp(gain * curve(deadband(stick value)), -1, 1).
// pgn 0 (profile kBjm/kEjm) or an empty dbc.message (kDbc) leaves the crane axis unbound (0).
struct AxisBinding {
  std::uint32_t pgn = 0;  // kBjm: kPgnBjm1, kPgnBjm2 or kPgnBjm3; kEjm: kPgnEjm1
  JoystickAxis axis = JoystickAxis::kX;
  double gain = 1.0;  // normally +1 or -1 (the sign maps joystick direction to physical sign)
  JoystickProfile profile = JoystickProfile::kBjm;
  int source_address = kAnySourceAddress;
  double deadband = 0.02;  // in [0, 1): |stick| <= deadband is neutral (exactly 0)
  ResponseCurve curve;
  DbcBinding dbc;
};

// One button function (e-stop, deadman, AHC toggle, constant-tension toggle). BJM buttons are
// numbered 1..12; a button is pressed when its 2-bit status is "on" (01); off, error and not
// available are "not pressed". EJM1 has no buttons.
struct ButtonBinding {
  std::uint32_t pgn = 0;  // 0: unbound (profile kBjm)
  int button = 0;         // 1..12 (kBjm)
  JoystickProfile profile = JoystickProfile::kBjm;
  int source_address = kAnySourceAddress;
  DbcBinding dbc;
};

// A J1939 (BJM or EJM) axis binding with the default deadband and a linear curve.
inline AxisBinding J1939Axis(std::uint32_t pgn, JoystickAxis axis, double gain,
                             int source_address = kAnySourceAddress) {
  AxisBinding b;
  b.pgn = pgn;
  b.axis = axis;
  b.gain = gain;
  b.profile = pgn == kPgnEjm1 ? JoystickProfile::kEjm : JoystickProfile::kBjm;
  b.source_address = source_address;
  return b;
}

// A BJM button binding.
inline ButtonBinding BjmButton(std::uint32_t pgn, int button,
                               int source_address = kAnySourceAddress) {
  ButtonBinding b;
  b.pgn = pgn;
  b.button = button;
  b.source_address = source_address;
  return b;
}

struct JoystickMapping {
  AxisBinding slew = J1939Axis(kPgnBjm1, JoystickAxis::kX, -1.0);
  AxisBinding luff = J1939Axis(kPgnBjm1, JoystickAxis::kY, -1.0);
  AxisBinding hoist = J1939Axis(kPgnBjm2, JoystickAxis::kY, -1.0);
  AxisBinding jib{};
  AxisBinding travel{};            // a gantry crane's portal along its rails: CraneCommand::travel
  AxisBinding trolley{};           // its trolley across the girder: CraneCommand::trolley
  ButtonBinding emergency_stop{};  // press: latches CraneCommand::emergency_stop
  ButtonBinding deadman{};         // held: CraneCommand::deadman
  ButtonBinding ahc_toggle{};      // each press toggles CraneCommand::ahc_enabled
  ButtonBinding constant_tension_toggle{};  // each press toggles constant_tension_enabled
  ButtonBinding mops_toggle{};              // each press toggles CraneCommand::mops_triggered
  bool deadman_required = false;            // motion only while the deadman button is held
};

bool IsBound(const AxisBinding& binding);
bool IsBound(const ButtonBinding& binding);

// The value of one axis of a BJM reading: 0 when the axis is not valid (kTheta: 0).
double StickValue(const JoystickReading& reading, JoystickAxis axis);

// clamp(gain * ApplyResponseCurve(curve, ApplyDeadband(stick, deadband)), -1, 1), never -0.0.
double ShapeAxis(const AxisBinding& binding, double stick) noexcept;

// ShapeAxis of the binding's axis of a BJM reading (0 when unbound or the axis is invalid).
double MapAxis(const AxisBinding& binding, const JoystickReading& reading);

// Resolves every kDbc binding of the mapping against db. Empty on success, else a one-line
// reason naming the function ("jib: DBC message 'X' not found").
std::string ResolveDbcBindings(const DbcDatabase& db, JoystickMapping* mapping);

// Empty if the mapping is usable, else a one-line reason naming the function (bad PGN for the
// profile, button number, deadband, gain, curve, source address, unresolved DBC binding, deadman
// required but unbound).
std::string CheckJoystickMapping(const JoystickMapping& mapping);

}  // namespace liftsim::io
