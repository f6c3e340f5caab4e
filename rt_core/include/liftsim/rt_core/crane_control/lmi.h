#pragma once
// Load-moment indicator (LMI): utilisation, alarms with hysteresis, cut-outs. Real-time.

#include <array>

#include "liftsim/rt_core/crane_control/crane_control_model.h"
#include "liftsim/rt_core/inputs.h"

namespace liftsim::crane_control {

struct LmiReading {
  double swl_N = 0.0;
  double utilisation = 0.0;  // hook load / SWL (a large value when SWL = 0 and there is a load)
  std::array<bool, kLmiLevels> alarm{};  // warning (90 %), limit (100 %), overload (110 %)
  bool cutout = false;                   // hoist up and luff down are blocked
};

// u = F_hook / SWL; for each level k: alarm_k <- u >= th_k, or (alarm_k and u >= th_k - hyst).
// cutout = alarm[cutout_level]. Updates the latches in `state`.
LmiReading UpdateLmi(const LmiModel& lmi, double hook_load_N, double swl_N,
                     LmiState* state) noexcept;

// Blocks the motions that raise the load moment while the cut-out is on: hoist up (hoist > 0)
// and boom down (luff < 0, the radius grows). Lowering, boom up and slewing stay free.
void ApplyLmiCutouts(const LmiReading& reading, CraneCommand* command) noexcept;

// A gantry crane's: hoist up and the trolley moving outwards (away from the rails' centre line,
// its radius; outreach_m is the hook's signed y in the rail frame). Lowering, travel and the
// trolley moving inwards stay free.
void ApplyGantryLmiCutouts(const LmiReading& reading, double outreach_m,
                           CraneCommand* command) noexcept;

}  // namespace liftsim::crane_control
