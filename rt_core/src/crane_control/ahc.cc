#include "liftsim/rt_core/crane_control/ahc.h"

#include <algorithm>
#include <cmath>

#include "liftsim/rt_core/crane_kinematics.h"

namespace liftsim::crane_control {

TipVerticalMotion MeasureTipVerticalMotion(const RigidTransform& X_WV, const Vec6& V_WV_V,
                                           const CraneModel& crane,
                                           const CraneState& crane_state) noexcept {
  const TipKinematics tip = HoistTipInBase(crane, crane_state);
  const Vec3 p_VT = crane.X_VC * tip.p_CT;
  const Vec3 v_V = V_WV_V.head<3>();
  const Vec3 w_V = V_WV_V.tail<3>();
  const Vec3 v_WT_V = v_V + w_V.cross(p_VT) + crane.X_VC.q_AB * tip.v_CT_C;
  TipVerticalMotion m;
  m.z_m = (X_WV * p_VT).z();
  m.vz_mps = (X_WV.q_AB * v_WT_V).z();
  return m;
}

AhcCommand AhcSpeedTarget(const AhcModel& ahc, const AhcInput& in, double dt_s,
                          AhcState* state) noexcept {
  AhcState& s = *state;
  if (!s.engaged) {
    s.engaged = true;
    s.centre_m = in.paid_out_m;
    s.tip_z0_m = in.tip.z_m;
    s.prev_tip_vz_mps = in.tip.vz_mps;
    s.tip_az_mps2 = 0.0;
  }
  // Filtered tip acceleration (for the feed-forward of the drive's lag).
  const double a_raw = (in.tip.vz_mps - s.prev_tip_vz_mps) / dt_s;
  s.tip_az_mps2 += dt_s / (ahc.accel_filter_s + dt_s) * (a_raw - s.tip_az_mps2);
  s.prev_tip_vz_mps = in.tip.vz_mps;

  // The operator moves the payload (and with it the stroke window) at v_op.
  const double v_op = -std::clamp(in.operator_hoist, -1.0, 1.0) * ahc.operator_speed_mps;
  s.centre_m += v_op * dt_s;

  const double lo = s.centre_m - ahc.stroke_m;
  const double hi = s.centre_m + ahc.stroke_m;
  // The length that keeps the payload's height (z_T - L) at its value at engagement.
  const double l_star = s.centre_m + (in.tip.z_m - s.tip_z0_m);
  const double l_ref = std::clamp(l_star, lo, hi);
  const double v_ff = in.tip.vz_mps + ahc.accel_lookahead_s * s.tip_az_mps2;
  double v = v_ff + ahc.position_gain_per_s * (l_ref - in.paid_out_m) + v_op;

  AhcCommand c;
  c.at_stroke_limit = l_star != l_ref;
  // Keep the braking distance inside the stroke: decelerating by a dt per step from v covers
  // v (v + a dt) / (2 a) (positions advance with the new speed), so v <= BrakingSpeed(d).
  const double a_dt = ahc.max_accel_mps2 * dt_s;
  auto braking_speed = [&](double d) {
    return 0.5 * (std::sqrt(a_dt * a_dt + 8.0 * ahc.max_accel_mps2 * std::max(0.0, d)) - a_dt);
  };
  const double v_out = braking_speed(hi - in.paid_out_m);
  const double v_in = braking_speed(in.paid_out_m - lo);
  if (v > v_out || v < -v_in) {
    c.at_stroke_limit = true;
    v = std::clamp(v, -v_in, v_out);
  }
  const double v_lim = std::clamp(v, -ahc.max_speed_mps, ahc.max_speed_mps);
  const double v_acc = std::clamp(v_lim, in.paid_out_rate_mps - a_dt, in.paid_out_rate_mps + a_dt);
  c.saturated = v_acc != v;
  c.speed_target_mps = v_acc;
  return c;
}

}  // namespace liftsim::crane_control
