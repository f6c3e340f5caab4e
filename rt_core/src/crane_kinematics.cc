#include "liftsim/rt_core/crane_kinematics.h"

#include <cmath>

namespace liftsim {

TipKinematics HoistTipInBase(const CraneModel& crane, const CraneState& state) noexcept {
  if (crane.kind == CraneKind::kGantry) {
    const GantryGeometry& g = crane.gantry;
    TipKinematics k;
    k.p_CT = Vec3(state.travel.position, state.trolley.position, g.height_m) + g.p_hoist_m;
    k.v_CT_C = Vec3(state.travel.speed, state.trolley.speed, 0.0);
    return k;
  }
  const double cs = std::cos(state.slew.position);
  const double ss = std::sin(state.slew.position);
  const double cl = std::cos(state.luff.position);
  const double sl = std::sin(state.luff.position);
  const double lb = crane.boom_length_m;
  // Before slewing (slew = 0).
  Vec3 p0 = crane.p_CF + Vec3(lb * cl, 0.0, lb * sl);
  Vec3 v0 = Vec3(-lb * sl, 0.0, lb * cl) * state.luff.speed;
  if (crane.has_jib) {
    const double a = state.luff.position + state.jib.position;
    const double lj = crane.jib_length_m;
    p0 += Vec3(lj * std::cos(a), 0.0, lj * std::sin(a));
    v0 += Vec3(-lj * std::sin(a), 0.0, lj * std::cos(a)) * (state.luff.speed + state.jib.speed);
  }
  TipKinematics k;
  k.p_CT = Vec3(cs * p0.x() - ss * p0.y(), ss * p0.x() + cs * p0.y(), p0.z());
  const Vec3 v_rot(cs * v0.x() - ss * v0.y(), ss * v0.x() + cs * v0.y(), v0.z());
  k.v_CT_C = Vec3::UnitZ().cross(k.p_CT) * state.slew.speed + v_rot;
  return k;
}

}  // namespace liftsim
