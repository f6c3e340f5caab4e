#pragma once
// Safe working load chart: capacity vs radius (piecewise linear), sea-state derating, hook radius
// from the boom geometry. Real-time: noexcept, no allocation.

#include "liftsim/rt_core/crane_control/crane_control_model.h"
#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/state.h"

namespace liftsim::crane_control {

// SWL(r) by linear interpolation of the chart; r below the first radius: the first capacity;
// r above the last radius: 0 (outside the chart no lift is permitted). Empty chart: 0.
double ChartCapacity(const LoadChart& chart, double radius_m) noexcept;

// factor(Hs), piecewise linear; 1 for an empty table, 0 above its last Hs.
double SeaStateDeratingFactor(const SeaStateDerating& derating, double hs_m) noexcept;

// SWL(r, Hs) = factor(Hs) SWL_chart(r) of the model's configuration (0 for a bad index).
double SafeWorkingLoad(const CraneControlModel& model, double radius_m, double hs_m) noexcept;

// Radius: horizontal distance from the slew axis (z of C) to the boom tip,
//   r = |(p_CT.x, p_CT.y)|, with p_CT from HoistTipInBase.
// A gantry crane's is the hoist's outreach from the rails' centre line, r = |p_CT.y| (its chart
// gives the capacity across the span, usually one value; travel does not change it).
double HookRadius(const CraneModel& crane, const CraneState& state) noexcept;
// The same from the tip p_CT already known (HoistTipInBase).
double HookRadiusOfTip(const CraneModel& crane, const Vec3& p_CT) noexcept;

}  // namespace liftsim::crane_control
