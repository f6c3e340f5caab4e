#pragma once
// Hoist-tip kinematics of a slewing, luffing boom crane, with or without a knuckle jib, or of a
// gantry crane (the same geometry as its kinematic tree, crane/crane_builders.h, in closed form).

#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/state.h"

namespace liftsim {

struct TipKinematics {
  Vec3 p_CT = Vec3::Zero();    // tip position in the crane base frame C [m]
  Vec3 v_CT_C = Vec3::Zero();  // its velocity relative to C, expressed in C [m/s]
};

// The tip T where the hoist rope leaves the crane: the boom tip, or the jib tip with a jib.
// With l = luff, j = jib (0 without one), e(a) = [cos a, 0, sin a] and e'(a) = [-sin a, 0, cos a]:
//   p_CT = Rz(slew) (p_CF + L_boom e(l) + L_jib e(l + j))
//   v_CT = slew_rate z x p_CT + Rz(slew) (L_boom dl/dt e'(l) + L_jib (dl/dt + dj/dt) e'(l + j))
// A gantry crane's tip is its trolley's hoist point (x = travel, y = trolley, z = height):
//   p_CT = [travel, trolley, h] + p_hoist,   v_CT = [d travel/dt, d trolley/dt, 0]
TipKinematics HoistTipInBase(const CraneModel& crane, const CraneState& state) noexcept;

}  // namespace liftsim
