#pragma once
// Scratch memory of the step, created from the model before the run so that Step() never
// allocates. Its contents carry nothing from one step to the next (that is State's job; the
// collision world's Bullet objects are rebuilt from the poses at every query). Move-only.

#include <array>
#include <memory>

#include "liftsim/rt_core/capacity.h"
#include "liftsim/rt_core/contact/collision_world.h"
#include "liftsim/rt_core/contact/contact_solver.h"
#include "liftsim/rt_core/crane/crane_data.h"
#include "liftsim/rt_core/crane_control/hoist_control.h"
#include "liftsim/rt_core/crane_control/lmi.h"
#include "liftsim/rt_core/hydrostatics/pressure_wrench.h"
#include "liftsim/rt_core/payload/splash_zone_loads.h"
#include "liftsim/rt_core/rigging/monitors.h"
#include "liftsim/rt_core/spatial.h"
#include "liftsim/rt_core/station_keeping/dp_controller.h"
#include "liftsim/rt_core/waves/wave_field.h"

namespace liftsim {

struct Model;

struct Workspace {
  // Environment stage: the wave components' phasors at this step, and the surface at each vessel.
  WaveWorkspace waves{};
  std::array<WaveSurface, kMaxVessels> surface_at_vessel{};
  // cos and sin of each component's phase at one vessel's origin (reused vessel by vessel).
  std::array<double, kMaxWaveComponents> cos_theta{};
  std::array<double, kMaxWaveComponents> sin_theta{};
  // Apply-inputs stage: the hoist's control (mode, speed target) and the LMI.
  std::array<crane_control::HoistControl, kMaxCranes> hoist_control{};
  std::array<crane_control::LmiReading, kMaxCranes> lmi{};  // of the step's start state
  std::array<double, kMaxCranes> radius_m{};       // hook radius (slew axis to boom tip) [m]
  std::array<CraneCommand, kMaxCranes> command{};  // the command after the LMI's cut-outs
  // Kinematics stage.
  std::array<RigidTransform, kMaxCranes> X_WT{};    // boom tip pose in W (orientation = base)
  std::array<Vec3, kMaxCranes> v_WT_W{};            // boom tip velocity in W
  std::array<Quat, kMaxCranes> q_WB{};              // boom plane (rigging/monitors.h)
  std::array<crane::JointVector, kMaxCranes> q{};   // joint positions (slew, luff, jib)
  std::array<crane::JointVector, kMaxCranes> qd{};  // and speeds
  // Loads stage: the rigging of each crane (tensions, forces on tip, hook and payload).
  std::array<rigging::RiggingLoads, kMaxCranes> rigging{};
  std::array<Vec6, kMaxVessels> wrench_V{};      // total load on each vessel at V, in V
  std::array<Vec6, kMaxVessels> excitation_V{};  // of which the first-order wave excitation
  std::array<Vec6, kMaxVessels> radiation_V{};   // and the radiation memory force
  std::array<DpState, kMaxVessels> dp_next{};    // the DP state after this step
  std::array<DpOutput, kMaxVessels> dp_out{};    // thrust commanded this step
  HydrostaticsWorkspace hydrostatics{};          // nonlinear hydrostatics (vessel by vessel)
  std::array<Vec3, kMaxPayloads> force_L_W{};    // total force on each payload at its CoG, in W
  std::array<Vec3, kMaxPayloads> torque_L_L{};   // total torque about the CoG, in L
  std::array<SplashZoneLoads, kMaxPayloads> splash{};  // of which the water's (zero when dry)
  std::array<bool, kMaxPayloads> splash_active{};      // near or in the water this step
  // Accelerations stage. The cranes' recursive dynamics: each crane's joint accelerations this
  // step (its drives' speed changes / dt, set in stage 1), the hoist's pull at its tip as a body
  // force, and the algorithms' data (drive torques, the reaction on the base).
  std::array<crane::JointVector, kMaxCranes> qdd{};
  std::array<crane::BodyForces, kMaxCranes> crane_forces{};
  std::array<crane::CraneData, kMaxCranes> crane_data{};
  std::array<Vec6, kMaxVessels> a_WV_V{};
  std::array<Mat6, kMaxPayloads> payload_mass_L{};  // M_RB + A in the water (about the CoG, in L)
  std::array<Vec3, kMaxPayloads> a_WL_W{};
  std::array<Vec3, kMaxPayloads> alpha_WL_L{};
  // Contacts stage (when the model has contact pairs): Bullet's narrowphase, the bodies with
  // their predicted velocities, the impulses' velocity changes and pose corrections.
  std::unique_ptr<contact::CollisionWorld> collision_world;
  contact::ContactPointSet contact_points{};
  std::array<contact::ContactBody, kNumContactBodies> contact_bodies{};
  contact::ContactResult contact_result{};
  bool contacts_applied = false;  // contact_result holds this step's impulses
  // Monitors stage.
  std::array<rigging::RiggingMonitorOutputs, kMaxCranes> rigging_monitor{};
};

// Creates the scratch memory of a finalised model (its collision world too: FinalizeModel has
// validated the contact geometry).
Workspace MakeWorkspace(const Model& model);

}  // namespace liftsim
