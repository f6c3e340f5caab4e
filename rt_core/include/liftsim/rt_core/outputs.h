#pragma once
// Outputs: derived values computed from State (and the Inputs of the step), never changing it.

#include <array>
#include <cstdint>

#include "liftsim/rt_core/capacity.h"
#include "liftsim/rt_core/contact/contact_solver.h"
#include "liftsim/rt_core/crane_control/crane_control_model.h"
#include "liftsim/rt_core/inputs.h"
#include "liftsim/rt_core/rigging/rigging_model.h"
#include "liftsim/rt_core/spatial.h"

namespace liftsim {

struct VesselOutputs {
  RigidTransform X_WV;
  RollPitchYaw rpy_WV;
  Vec3 v_WV_W = Vec3::Zero();     // velocity of V's origin [m/s]
  Vec3 w_WV_W = Vec3::Zero();     // angular velocity [rad/s]
  double wave_elevation_m = 0.0;  // incident wave elevation at V's origin (x, y) [m]
  Vec3 dp_thrust = Vec3::Zero();  // DP thrust this step: surge, sway [N], yaw [N m] in V
  bool dp_saturated = false;      // a DP axis at its thrust limit
};

// How the hoist's speed target was set this step (crane_control::HoistMode).
enum class HoistModeOutput : std::uint8_t { kOperator, kAhc, kConstantTension, kMops };

struct CraneOutputs {
  double slew_rad = 0.0;
  double slew_rate_radps = 0.0;
  double luff_rad = 0.0;
  double luff_rate_radps = 0.0;
  double jib_rad = 0.0;  // knuckle jib angle to the boom line (0 without a jib)
  double jib_rate_radps = 0.0;
  // The drives' torques from the crane's recursive dynamics [N m]: what the slew, luff and jib
  // motors deliver to follow the commanded motion against the structure's inertia and weight,
  // the vessel's motion and the hoist's pull.
  double slew_torque_Nm = 0.0;
  double luff_torque_Nm = 0.0;
  double jib_torque_Nm = 0.0;
  // A gantry crane's drives (0 for a boom crane): positions [m], speeds [m/s] and the forces
  // the travel and trolley drives deliver [N].
  double travel_m = 0.0;
  double travel_rate_mps = 0.0;
  double trolley_m = 0.0;
  double trolley_rate_mps = 0.0;
  double travel_force_N = 0.0;
  double trolley_force_N = 0.0;
  // The crane's load on its base at the slew bearing, in the base frame C: force [N] and moment
  // about C's origin [N m] (weight, inertia and the hoist's pull; the pedestal's design load).
  Vec3 base_force_C = Vec3::Zero();
  Vec3 base_moment_C = Vec3::Zero();
  double paid_out_m = 0.0;
  double paid_out_rate_mps = 0.0;  // > 0 paying out (lowering)
  double tension_N = 0.0;          // hoist rope tension (per fall): the winch's line pull
  double hook_load_N = 0.0;        // falls x rope tension: the pull of the reeving on the hook
  double max_tension_N = 0.0;      // rope tension, since the start of the run
  double static_load_N = 0.0;      // static rope tension in air (SettleInAir), the DAF's reference
  double daf = 0.0;                // dynamic amplification factor: max tension / static tension
  bool slack = false;              // the hoist rope is slack
  int num_slings = 0;
  std::array<double, rigging::kMaxSlings> sling_tension_N{};
  std::array<bool, rigging::kMaxSlings> sling_slack{};
  int slack_events = 0;  // taut -> slack transitions of the rope and slings, since the start
  int snap_events = 0;   // snap loads (rigging/monitors.h), since the start
  // A gantry crane's "boom plane" is the vertical plane along its rails (x_C): offlead along the
  // rails (> 0 towards +x_C), sidelead across them (> 0 towards +y_C).
  double offlead_rad = 0.0;   // hoist wire in the boom plane, > 0 with the load outboard
  double sidelead_rad = 0.0;  // out of the boom plane, > 0 towards positive slew
  bool brake_engaged = false;
  bool brake_slipping = false;
  bool rendering = false;  // the winch pays out under overload (winch render or AOPS)
  HoistModeOutput hoist_mode = HoistModeOutput::kOperator;
  bool ahc_at_stroke_limit = false;
  double radius_m = 0.0;     // hook radius [m]
  double swl_N = 0.0;        // safe working load at this radius and sea state (0: no chart)
  double utilisation = 0.0;  // LMI: hook load / SWL
  std::array<bool, crane_control::kLmiLevels> lmi_alarm{};  // 90 / 100 / 110 %
  bool lmi_cutout = false;                                  // hoist up and boom down are blocked
  Vec3 p_WT = Vec3::Zero();                                 // boom tip in W [m]
  Vec3 p_WA = Vec3::Zero();  // wire end (hook block or single-wire attachment) in W [m]
  CraneCommand command;      // the command applied this step (after watchdog and limits)
};

struct PayloadOutputs {
  RigidTransform X_WL;
  RollPitchYaw rpy_WL;
  Vec3 v_WL_W = Vec3::Zero();
  Vec3 w_WL_W = Vec3::Zero();
  double submerged_fraction = 0.0;
  Vec3 water_force_W = Vec3::Zero();  // buoyancy, inertia, drag, slamming, seabed [N]
  double slamming_force_N = 0.0;
  Vec3 contact_force_W = Vec3::Zero();  // sum of the contact forces on it (impulses / dt) [N]
  bool in_contact = false;
};

// The contact stage of this step. Events are first contacts of a pair (separation -> contact);
// their bodies are numbered as the model's (VesselContactBody, PayloadContactBody).
struct ContactOutputs {
  int num_points = 0;
  int num_events = 0;
  std::array<contact::ContactEvent, contact::kMaxContactEvents> events{};
  int events_dropped = 0;
};

struct Outputs {
  std::int64_t step = 0;
  double time_s = 0.0;
  int num_vessels = 0;
  int num_cranes = 0;
  int num_payloads = 0;
  std::array<VesselOutputs, kMaxVessels> vessels{};
  std::array<CraneOutputs, kMaxCranes> cranes{};
  std::array<PayloadOutputs, kMaxPayloads> payloads{};
  ContactOutputs contacts;
};

}  // namespace liftsim
