#pragma once
// State: the smallest value that determines the future. Plain value, fixed capacity, copyable:
// a copy is a snapshot.

#include <array>
#include <cstdint>

#include "liftsim/rt_core/capacity.h"
#include "liftsim/rt_core/contact/contact_solver.h"
#include "liftsim/rt_core/crane_control/crane_control_model.h"
#include "liftsim/rt_core/radiation/radiation_model.h"
#include "liftsim/rt_core/rigging/rigging_model.h"
#include "liftsim/rt_core/spatial.h"
#include "liftsim/rt_core/station_keeping/dp_controller.h"

namespace liftsim {

// A floating vessel: pose of V in W, and V's spatial velocity at its origin expressed in V
// (Fossen's nu: surge, sway, heave velocity; roll, pitch, yaw rate).
// The radiation filter states (the Cummins memory) belong to the state too.
struct VesselState {
  RigidTransform X_WV;
  Vec6 V_WV_V = Vec6::Zero();
  RadiationState radiation{};
  DpState dp{};  // the DP controller's filters, reference and integrator
};

struct DriveState {
  double position = 0.0;  // [rad] or [m]
  double speed = 0.0;     // [rad/s] or [m/s]
};

// The rigging holds the winch (paid-out length, line speed, brake), the hook block and the
// monitor latches of every element (tension, max, slack and snap events): updated in stage 8.
struct CraneState {
  DriveState slew;
  DriveState luff;
  DriveState jib;      // the knuckle jib (stays 0 without one)
  DriveState travel;   // a gantry crane's portal on its rails (stays 0 for a boom crane)
  DriveState trolley;  // a gantry crane's trolley across its girder
  rigging::RiggingState rigging;
  crane_control::CraneControlState control;  // LMI alarms, AHC and constant-tension states
};

// A free rigid body: pose of L in W (origin at the CoG); velocity of the CoG in W; angular
// velocity expressed in L.
struct PayloadState {
  RigidTransform X_WL;
  Vec3 v_WL_W = Vec3::Zero();
  Vec3 w_WL_L = Vec3::Zero();
};

struct State {
  std::int64_t step = 0;  // time is step * dt, never a running sum
  std::array<VesselState, kMaxVessels> vessels{};
  std::array<CraneState, kMaxCranes> cranes{};
  std::array<PayloadState, kMaxPayloads> payloads{};
  contact::ContactMemory contacts{};  // last step's contact points and impulses (warm start)
};

}  // namespace liftsim
