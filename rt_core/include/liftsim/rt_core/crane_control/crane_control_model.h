#pragma once
// Crane control and safety systems: model (build-time, may allocate) and state (plain value,
// fixed size, part of the crane's State) of the load chart, load-moment indicator (LMI),
// automatic and manual overload protection (AOPS, MOPS), active heave compensation (AHC) and
// constant tension (CT). See docs/crane_control.md.
//
// Sign convention of every speed here: the hoist drive's paid-out rate dL/dt [m/s], > 0 pays out
// (lowers the hook), as DriveState::speed of CraneState::hoist.

#include <array>
#include <string>
#include <vector>

namespace liftsim::crane_control {

// Safe working load vs radius for one crane configuration (boom length, reeving, main/aux hoist),
// piecewise linear between points; radius_m strictly increasing.
struct LoadChart {
  std::string configuration;
  std::vector<double> radius_m;    // horizontal distance slew axis -> boom tip [m]
  std::vector<double> capacity_N;  // SWL at that radius, in harbour (Hs = 0) [N]
};

// Operational sea-state derating: SWL(r, Hs) = factor(Hs) SWL(r), factor piecewise linear in Hs
// (hs_m strictly increasing, factors in [0, 1]). Below the first Hs the first factor applies;
// above the last Hs the factor is 0 (outside the crane's operational envelope). An empty table
// means no derating. The factors are meant to be taken from the crane's offshore load chart
// (e.g. ratios psi(0) / psi(Hs) of the standards' dynamic factors), not computed at run time.
struct SeaStateDerating {
  std::vector<double> hs_m;
  std::vector<double> factor;
};

// Load-moment indicator: utilisation u = hook load / SWL(radius, Hs); alarm k is raised when
// u >= threshold[k] and cleared when u < threshold[k] - hysteresis.
inline constexpr int kLmiLevels = 3;
struct LmiModel {
  std::array<double, kLmiLevels> threshold = {0.90, 1.00, 1.10};  // warning, limit, overload
  double hysteresis = 0.02;
  // The alarm level at and above which the motions that raise the load moment (hoist up, luff
  // down) are cut out: 1 = at 100 % (default, as an EN 13852-1 rated capacity limiter), 2 = 110 %.
  int cutout_level = 1;
};

// AOPS: above the set point the winch renders (pays out) at v_r = min(max_render, gain (T -
// T_set)), overriding any slower target, so the tension stays near the set point.
struct AopsModel {
  bool enabled = false;         // off unless the scenario sets it up
  double set_point_N = 0.0;     // line tension at the winch [N]
  double gain_mps_per_N = 0.0;  // render speed per newton above the set point
  double max_render_speed_mps = 0.0;
};

// MOPS: operator-triggered; while active the operator's command is ignored and the winch pays
// out at v = clamp(gain (T - T_mops), 0, max_speed): the load is let go up to the hook's
// paid-out limit with the line held near a low tension (a load snagged on a departing deck).
struct MopsModel {
  double set_point_N = 0.0;
  double gain_mps_per_N = 0.0;
  double max_speed_mps = 0.0;
};

// AHC: paid-out rate cancelling the boom tip's vertical motion (payload height z_T - L held),
//   v = v_Tz + tau a_Tz + k_p (L* - L) + v_op,   L* = L_c + (z_T - z_T0),
// with L_c the stroke centre (L at engagement, moved by the operator at v_op), limited to
// |v| <= max_speed, |dv/dt| <= max_accel and L in [L_c - stroke, L_c + stroke] (with the braking
// distance v^2 / (2 a) kept inside the stroke).
struct AhcModel {
  double max_speed_mps = 0.0;        // line speed available to AHC (<= the hoist's max_speed)
  double max_accel_mps2 = 0.0;       // (<= the hoist's max_accel)
  double stroke_m = 0.0;             // half range of paid-out length around the centre [m]
  double position_gain_per_s = 0.5;  // k_p: drift correction towards L*
  double accel_lookahead_s = 0.0;    // tau: acceleration feed-forward (prediction horizon)
  double accel_filter_s = 0.05;      // first-order filter on the differentiated tip velocity
  double operator_speed_mps = 0.3;   // v_op = hoist command * this while AHC is on
};

// Constant tension: PI on the line-tension error e = T - T_set (T_set: set_point_N when > 0,
// else the tension at engagement), v = k_p e + k_i int(e) + ff v_Tz, within speed and
// acceleration limits (integrator frozen while saturated).
struct ConstantTensionModel {
  double set_point_N = 0.0;
  double kp_mps_per_N = 0.0;
  double ki_mps_per_Ns = 0.0;
  double tip_velocity_feedforward = 0.0;  // 0 (pure tension loop) .. 1
  double max_speed_mps = 0.0;
  double max_accel_mps2 = 0.0;
};

struct CraneControlModel {
  std::vector<LoadChart> charts;  // one per configuration
  int configuration = 0;          // the chart in use
  SeaStateDerating derating;
  LmiModel lmi;
  AopsModel aops;
  // The crane has these systems fitted: without them the operator's switches are ignored (the
  // step clears CraneCommand::mops_triggered / ahc_enabled / constant_tension_enabled) and
  // their parameters are not checked.
  bool has_mops = false;
  MopsModel mops;
  bool has_ahc = false;
  AhcModel ahc;
  bool has_constant_tension = false;
  ConstantTensionModel constant_tension;
};

// ---- State (plain values, fixed size) ----

struct LmiState {
  std::array<bool, kLmiLevels> alarm{};
};

struct AhcState {
  bool engaged = false;
  double centre_m = 0.0;  // L_c: stroke centre [m]
  double tip_z0_m = 0.0;  // z_T0: tip height at engagement [m]
  double prev_tip_vz_mps = 0.0;
  double tip_az_mps2 = 0.0;  // filtered tip vertical acceleration [m/s^2]
};

struct ConstantTensionState {
  bool engaged = false;
  double set_point_N = 0.0;
  double integral_mps = 0.0;  // k_i int(e) dt
};

struct CraneControlState {
  LmiState lmi;
  AhcState ahc;
  ConstantTensionState constant_tension;
};

// Build-time check: empty string when consistent, else what is wrong.
std::string CheckCraneControlModel(const CraneControlModel& model);

}  // namespace liftsim::crane_control
