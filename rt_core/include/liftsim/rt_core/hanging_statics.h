#pragma once
// Build-time statics of what hangs from the cranes: hook blocks and payloads at rest under fixed
// boom tips, for the initial state and the static tensions of the DAF. Handles a payload shared
// by several cranes (a two-crane lift), which the single-crane relaxation of rigging/statics.h
// does not. Not for the real-time loop (it allocates and its time is not bounded).

#include <array>

#include "liftsim/rt_core/capacity.h"
#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/state.h"

namespace liftsim {

struct HangingStaticsResult {
  bool converged = false;
  int iterations = 0;
  double residual_N = 0.0;  // largest force (or torque / 1 m) left on a hook or payload
};

// The point of a crane's rigging on the payload that hangs straight below the hook, in L: the
// apex of the sling pyramid with the slings straight (the lowest hook height at which none is
// stretched: above the padeyes' centroid, h = min_i z_i + sqrt(L_i^2 - r_i^2)), or the
// single wire's attachment point.
Vec3 RiggingApex_L(const rigging::RiggingModel& rigging);

// The hook block over a resting payload: straight below the tip p_WT (so that it hangs at rest on
// its rope), 1 cm below the height at which its first sling would go taut (so that the payload
// settling into its contact, tens of micrometres, does not load them): for padeye P_i at
// horizontal distance r_i from the hook, the sling is straight at z_i + sqrt(L_i^2 - r_i^2).
Vec3 HookAboveRestingPayload(const rigging::RiggingModel& rig, const RigidTransform& X_WL,
                             const Vec3& p_WT);

// The "just taut" paid-out length of a crane rigged to a resting payload: the slings straight and
// unloaded, the rope carrying the hook block alone (p_W_end: the hook above the payload, or the
// single wire's attachment point),
//   n T = m_H g,  T = EA (n l - p) / (p + L_fixed)  =>  p = (n l - c L_fixed) / (1 + c),
// l = |p_W_end - p_WT|, c = m_H g / (n EA) (no hook block: p = n l, the rope at zero tension).
double JustTautPaidOut(const rigging::RiggingModel& rig, const Vec3& p_WT, const Vec3& p_W_end,
                       double gravity_mps2);

// Newton-Raphson (Levenberg-Marquardt damped, Jacobian by central differences) on the positions
// of the hook blocks and the poses of the hanging payloads (hanging[j]) such that the net force
// and torque on each vanish: gravity and the rigging loads of CalcRiggingLoads at zero velocity.
// The tips p_WT (one per crane) and everything else in *state stay fixed; hooks of cranes whose
// payload does not hang are left alone. Starts from a straight-down guess (hooks p/n plus the
// static stretch below their tips, payloads upright with the rigging apex at the hook, a shared
// payload at the mean of its cranes' guesses).
HangingStaticsResult SolveHangingStatics(const Model& model,
                                         const std::array<Vec3, kMaxCranes>& p_WT,
                                         const std::array<bool, kMaxPayloads>& hanging,
                                         State* state);

}  // namespace liftsim
