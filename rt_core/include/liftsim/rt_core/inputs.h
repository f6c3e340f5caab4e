#pragma once
// Inputs: what arrives from outside for one step.

#include <array>
#include <cstdint>

#include "liftsim/rt_core/capacity.h"

namespace liftsim {

// Normalised operator command for one crane, each axis in [-1, 1] (values outside are clamped by
// the step). Signs are physical, not joystick directions (io maps joystick directions to these):
//   slew  > 0: slew angle increases (counter-clockwise seen from above)
//   luff  > 0: boom up (luff angle increases, radius decreases)
//   hoist > 0: hoist up (paid-out length decreases)
struct CraneCommand {
  double slew = 0.0;
  double luff = 0.0;
  double hoist = 0.0;
  bool emergency_stop = false;  // all drives of this crane stop at once (brakes)
  // The joystick functions beyond the three axes (io/joystick_mapping.h).
  double jib = 0.0;          // [-1, 1], > 0: jib (knuckle) angle increases
  double travel = 0.0;       // [-1, 1] a gantry crane's portal, > 0 along +x of its rails
  double trolley = 0.0;      // [-1, 1] a gantry crane's trolley, > 0 along +y across the girder
  bool ahc_enabled = false;  // active heave compensation switched on
  bool constant_tension_enabled = false;  // constant-tension mode switched on
  // The operator's MOPS (manual overload protection) switch is on: the winch lets the load go
  // at the MOPS tension, whatever the hoist lever says (a load snagged on a departing deck).
  // The emergency stop overrides it (brakes on).
  bool mops_triggered = false;
  bool deadman = false;  // the deadman button is held (io already holds the
                         // axes at 0 when the mapping requires it)
};

struct Inputs {
  std::int64_t step = -1;  // the step at which the loop consumed these inputs
  std::array<CraneCommand, kMaxCranes> cranes{};
};

}  // namespace liftsim
