#pragma once
// Active heave compensation: the hoist's paid-out rate that cancels the boom tip's vertical
// motion, from the vessel's measured motion. Real-time.

#include "liftsim/rt_core/crane_control/crane_control_model.h"
#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/state.h"

namespace liftsim::crane_control {

// The boom tip's height and vertical velocity in W.
struct TipVerticalMotion {
  double z_m = 0.0;
  double vz_mps = 0.0;
};

// From the vessel's pose X_WV and velocity V_WV_V (at V's origin, in V) and the crane's joints:
//   p_WT = X_WV X_VC p_CT,
//   v_WT_W = R_WV (v_V + w_V x p_VT + R_VC v_CT_C),  p_VT = X_VC p_CT
// (p_CT, v_CT_C from HoistTipInBase). A fixed crane (no vessel) passes X_WV = identity, V = 0.
TipVerticalMotion MeasureTipVerticalMotion(const RigidTransform& X_WV, const Vec6& V_WV_V,
                                           const CraneModel& crane,
                                           const CraneState& crane_state) noexcept;

struct AhcInput {
  TipVerticalMotion tip;
  double paid_out_m = 0.0;         // L (hoist position)
  double paid_out_rate_mps = 0.0;  // the hoist's current speed
  double operator_hoist = 0.0;     // normalised hoist command, > 0 hoists up
};

struct AhcCommand {
  double speed_target_mps = 0.0;  // dL/dt target, within the AHC's speed/accel/stroke limits
  bool at_stroke_limit = false;   // the stroke (or the braking distance to it) clipped v
  bool saturated = false;         // the speed or acceleration limit clipped v
};

// Engages on the first call after the state was disengaged (L_c = L, z_T0 = z_T), then
//   a_f <- a_f + dt / (tau_f + dt) ((v_Tz - v_Tz_prev) / dt - a_f)
//   L_c <- L_c + v_op dt,   v_op = -hoist * operator_speed
//   v = v_Tz + tau a_f + k_p (clamp(L_c + z_T - z_T0, L_c - s, L_c + s) - L) + v_op
//   v <- min(v, b(L_c + s - L)), v <- max(v, -b(L - L_c + s)),
//        b(d) = (sqrt((a dt)^2 + 8 a d) - a dt) / 2 (the discrete braking distance fits in d)
//   v <- clamp(v, -v_max, v_max), v <- clamp(v, v_now - a dt, v_now + a dt).
AhcCommand AhcSpeedTarget(const AhcModel& ahc, const AhcInput& in, double dt_s,
                          AhcState* state) noexcept;

// Disengages (the next AhcSpeedTarget re-engages at the then current L and z_T).
inline void DisengageAhc(AhcState* state) noexcept {
  *state = AhcState{};
}

}  // namespace liftsim::crane_control
