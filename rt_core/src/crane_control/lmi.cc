#include "liftsim/rt_core/crane_control/lmi.h"

#include <algorithm>
#include <limits>

namespace liftsim::crane_control {

LmiReading UpdateLmi(const LmiModel& lmi, double hook_load_N, double swl_N,
                     LmiState* state) noexcept {
  LmiReading r;
  r.swl_N = swl_N;
  const double load = std::max(0.0, hook_load_N);
  if (swl_N > 0.0) {
    r.utilisation = load / swl_N;
  } else {
    // No capacity here (outside the chart or the sea-state envelope): any load is an overload.
    r.utilisation = load > 0.0 ? std::numeric_limits<double>::max() : 0.0;
  }
  for (int k = 0; k < kLmiLevels; ++k) {
    const bool on = r.utilisation >= lmi.threshold[k];
    const bool hold = state->alarm[k] && r.utilisation >= lmi.threshold[k] - lmi.hysteresis;
    state->alarm[k] = on || hold;
    r.alarm[k] = state->alarm[k];
  }
  r.cutout = r.alarm[std::clamp(lmi.cutout_level, 0, kLmiLevels - 1)];
  return r;
}

void ApplyLmiCutouts(const LmiReading& reading, CraneCommand* command) noexcept {
  if (!reading.cutout) return;
  command->hoist = std::min(command->hoist, 0.0);
  command->luff = std::max(command->luff, 0.0);
}

void ApplyGantryLmiCutouts(const LmiReading& reading, double outreach_m,
                           CraneCommand* command) noexcept {
  if (!reading.cutout) return;
  command->hoist = std::min(command->hoist, 0.0);
  if (outreach_m > 0.0) command->trolley = std::min(command->trolley, 0.0);
  if (outreach_m < 0.0) command->trolley = std::max(command->trolley, 0.0);
}

}  // namespace liftsim::crane_control
