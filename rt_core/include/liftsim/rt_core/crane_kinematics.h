#pragma once
// Boom-tip kinematics of a slewing, luffing boom crane.

#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/state.h"

namespace liftsim {

struct TipKinematics {
  Vec3 p_CT = Vec3::Zero();    // tip position in the crane base frame C [m]
  Vec3 v_CT_C = Vec3::Zero();  // its velocity relative to C, expressed in C [m/s]
};

// p_CT = Rz(slew) (p_CF + L_boom [cos(luff), 0, sin(luff)])
// v_CT = slew_rate z x p_CT + Rz(slew) L_boom luff_rate [-sin(luff), 0, cos(luff)]
TipKinematics BoomTipInBase(const CraneModel& crane, const CraneState& state) noexcept;

}  // namespace liftsim
