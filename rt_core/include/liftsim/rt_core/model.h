#pragma once
// Model: everything that does not change during a run. Built once (by `scenarios`), finalised
// with FinalizeModel(), then used as `const`. May allocate; State, Inputs and Outputs may not.

#include <memory>
#include <string>
#include <vector>

#include "liftsim/rt_core/capacity.h"
#include "liftsim/rt_core/contact/contact_geometry.h"
#include "liftsim/rt_core/crane/crane_builders.h"
#include "liftsim/rt_core/crane_control/crane_control_model.h"
#include "liftsim/rt_core/hydro_database.h"
#include "liftsim/rt_core/payload/splash_zone_model.h"
#include "liftsim/rt_core/radiation/radiation_model.h"
#include "liftsim/rt_core/rigging/rigging_model.h"
#include "liftsim/rt_core/spatial.h"
#include "liftsim/rt_core/station_keeping/dp_controller.h"
#include "liftsim/rt_core/vessel/wave_excitation.h"
#include "liftsim/rt_core/waves/sea_state.h"

namespace liftsim {

struct NonlinearHydrostatics;  // vessel/nonlinear_hydrostatics.h

// A rectangular barge-like hull. V's origin is midship, on the centreline, at the waterline.
struct BoxHull {
  double length_m = 0.0;
  double beam_m = 0.0;
  double draft_m = 0.0;
  double depth_m = 0.0;  // keel to deck
};

// A floating vessel. Its equation of motion at V's origin, in V (Cummins, linear hydrodynamics
// with the rigid body's own nonlinear terms, see vessel_dynamics.h):
//   (M_RB + A) dnu/dt + C_RB(nu) nu + mu + B nu + B_q |nu| nu + C eta = tau_wave + tau_other
// where A is the infinite-frequency added mass when a database gives the radiation memory mu
// (else a constant low-frequency estimate), and the restoring C eta balances gravity and
// buoyancy about the waterline the vessel floats at (no separate weight).
struct VesselModel {
  std::string id;
  BoxHull hull;          // main dimensions (the box's own hydrodynamics unless a database is given)
  double mass_kg = 0.0;  // rigid-body mass
  Vec3 p_VG = Vec3::Zero();        // centre of gravity in V [m]
  Mat3 I_G_V = Mat3::Zero();       // rotational inertia about G, expressed in V [kg m^2]
  Mat6 added_mass = Mat6::Zero();  // A at V's origin, in V [kg, kg m, kg m^2]
  Mat6 restoring = Mat6::Zero();   // linear hydrostatic + mooring restoring at V's origin
  Mat6 damping = Mat6::Zero();     // additional linear damping at V's origin [N s/m, N m s/rad]
  Vec6 quadratic_damping = Vec6::Zero();  // B_q per DOF [N s^2/m^2, N m s^2/rad^2]
  // Station: where the vessel starts and what its surge, sway and yaw restoring (mooring) pull it
  // back to: V's origin at (x, y) in W (z is ignored: heave, roll and pitch refer to the still
  // water level) with heading yaw.
  Vec3 p_WV_station = Vec3::Zero();
  double yaw_station_rad = 0.0;
  // Dynamic positioning (station_keeping/dp_controller.h) holding the station: enabled with
  // dp.enabled, its limits and filter set by the scenario; FinalizeModel fills dp.mass and
  // dp.gains from dp_tuning and the vessel's (M_RB + A), damping and mooring.
  DpModel dp;
  DpTuning dp_tuning;

  // Frequency-domain database (optional, shared between models): the wave excitation is built
  // from it for the model's sea. The radiation memory, identified from its B(w) at build time
  // (radiation_model.h), is empty for a vessel without one.
  std::shared_ptr<const HydroDatabase> database;
  RadiationSystem radiation_system;
  // Nonlinear hydrostatics and Froude-Krylov (optional, vessel/nonlinear_hydrostatics.h): when
  // set, the pressure over this hull mesh under the incident waves and the weight at G replace
  // the linear restoring of heave, roll and pitch (`restoring` still gives the initial statics).
  std::shared_ptr<const NonlinearHydrostatics> nonlinear_hydrostatics;

  // Derived by FinalizeModel().
  Mat6 rigid_body_mass = Mat6::Zero();  // M_RB at V's origin (includes the CoG offset)
  // The hull alone: M_RB less the composite inertia of the cranes on board in their initial
  // configuration (the cranes' bodies move with their own dynamics, crane/dynamics.h), and
  // that plus the added mass. Equal to the above for a vessel without crane masses.
  Mat6 hull_rigid_body_mass = Mat6::Zero();
  Mat6 hull_mass = Mat6::Zero();
  // Those cranes' composite inertia in V in the initial configuration: the restoring C eta
  // balances their weight there; the step adds back the weight of that configuration so that
  // only their moves (slewing a heavy boom) heel and trim the vessel.
  crane::SpatialInertia crane_reference_inertia_V;
  int num_cranes = 0;                      // cranes on board
  Mat6 total_mass_inverse = Mat6::Zero();  // (M_RB + A)^-1
  Mat6 station_restoring = Mat6::Zero();   // the surge, sway and yaw rows and columns of restoring
  RadiationModel radiation;                // radiation_system discretised at the model's dt
  WaveExcitationModel excitation;          // the database's force RAOs for the model's sea
};

// Rate- and position-limited drive of one crane function. Normalised command c in [-1, 1] sets
// the speed target c * max_speed; the speed moves towards it at no more than max_accel; the
// position stays in [min, max] when `limited`.
struct DriveLimits {
  double max_speed = 0.0;  // [rad/s] or [m/s]
  double max_accel = 0.0;  // [rad/s^2] or [m/s^2]
  double min = 0.0;        // [rad] or [m]
  double max = 0.0;        // [rad] or [m]
  bool limited = true;
};

// Tension-only elastic wire. Tension T = EA/L0 (l - L0) + CA/L0 (dl/dt - dL0/dt) when l > L0,
// else 0, where L0 is the unstretched (paid-out) length and l the distance tip to attachment.
// (The crane's hoist wire is rigging::ReevingModel; this is the papers' plain wire, wire.h.)
struct WireModel {
  double ea_N = 0.0;   // axial stiffness E*A [N]
  double ca_Ns = 0.0;  // axial damping C*A [N s] (strain-rate damping)
};

// The crane's structure as rigid bodies (crane/crane_builders.h): the machinery house and the
// counterweight slew with the pedestal bearing; the boom (and jib) are uniform beams of the given
// section. All masses zero (the default): a massless crane, whose drives carry only the hoist's
// load and whose base feels only the hoist's pull. The vessel's mass properties include the
// crane in its initial configuration (FinalizeModel takes the crane's share out of the hull's).
struct CraneStructure {
  crane::BoxPart house;          // centre in C [kg, m]
  crane::BoxPart counterweight;  // centre in C (0 kg: none)
  double boom_mass_kg = 0.0;
  double boom_width_m = 0.0;  // section, across the boom plane
  double boom_depth_m = 0.0;  // section, in the boom plane
  double jib_mass_kg = 0.0;
  double jib_width_m = 0.0;
  double jib_depth_m = 0.0;
};

// What a crane is: a slewing, luffing boom crane (optionally with a knuckle jib), or a gantry
// (goliath) crane whose portal travels on rails and whose trolley runs across its girder.
enum class CraneKind { kBoom, kGantry };

// A gantry crane's portal and trolley (crane/crane_builders.h, BuildGantryCrane). Its base frame
// C is the rail frame: x along the rails, z up, origin at rail level mid-span at travel 0. The
// portal (a girder across the span at height_m, on two legs) travels along x_C; the trolley runs
// along y_C on the girder, its frame's origin on the girder's centre line at height_m; the hoist
// rope leaves the trolley at p_hoist. Masses may be zero (a massless structure, as for
// CraneStructure).
struct GantryGeometry {
  double span_m = 0.0;    // between the legs' centre lines
  double height_m = 0.0;  // rail level to the trolley's frame
  double girder_mass_kg = 0.0;
  double girder_width_m = 0.0;  // along the rails
  double girder_depth_m = 0.0;  // vertical
  double leg_mass_kg = 0.0;     // each of the two legs
  double leg_width_m = 0.0;
  crane::BoxPart trolley;         // the trolley's body, centre in the trolley frame
  Vec3 p_hoist_m = Vec3::Zero();  // where the hoist rope leaves the trolley, in its frame
};

// A crane with its hoist rigging, mounted on a vessel (or on the world when vessel_index < 0).
// Boom crane (kind kBoom): C is the crane base (on deck, z up, x along the boom at slew 0); the
// boom foot is at p_CF; the boom tip is at boom_length along the boom from the foot, at the luff
// angle above C's x-y plane, after slewing about C's z axis. With a jib, the jib is hinged at the
// boom tip (about the same axis as the boom) and the jib angle is measured from the boom's line,
// positive folding up: the hoist's tip T is at jib_length along the direction luff + jib.
// Without one, T is the boom tip. Gantry crane (kind kGantry): see GantryGeometry; its drives
// are travel and trolley (slew, luff, jib and the boom's members are unused), T is the trolley's
// hoist point.
struct CraneModel {
  std::string id;
  CraneKind kind = CraneKind::kBoom;
  int vessel_index = -1;
  RigidTransform X_VC;       // crane base in the vessel frame (or in W for a fixed crane)
  Vec3 p_CF = Vec3::Zero();  // boom foot pivot in C at slew 0 [m]
  double boom_length_m = 0.0;
  DriveLimits slew;  // slew angle about z_C [rad], positive counter-clockwise
  DriveLimits luff;  // boom angle above horizontal [rad]
  bool has_jib = false;
  double jib_length_m = 0.0;
  DriveLimits jib;  // jib angle relative to the boom line [rad]
  CraneStructure structure;
  // A gantry crane's portal and trolley, and its drives: the portal's travel along the rails
  // (x_C) and the trolley's position across the girder (y_C, 0 at mid-span) [m].
  GantryGeometry gantry;
  DriveLimits travel;
  DriveLimits trolley;
  // A goliath's second trolley (with its own hoist): the index of the gantry crane whose portal
  // this gantry's trolley runs on, -1 for its own. That crane comes first in the model, owns the
  // portal (its rails X_VC, vessel and initial travel are this one's; this one's girder and legs
  // are massless) and its travel drive moves both: this one's travel command and limits are
  // unused, and the portal's travel force (outputs) is reported on the owner, including the
  // share of this trolley and its load.
  int portal_crane = -1;
  // Winch (speed, power, brake, hook limits), n-fall reeved hoist wire, hook block and slings to
  // the payload's padeyes, or the single wire to its attachment point (rigging/rigging_model.h).
  rigging::RiggingModel rigging;
  // Load chart, LMI, AOPS, MOPS, AHC, constant tension (crane_control/crane_control_model.h).
  crane_control::CraneControlModel control;
  int payload_index = -1;  // the payload hanging from the hook, -1 for none

  // Derived by FinalizeModel(): the hoist as a rate-limited drive of the paid-out length (from
  // the winch), as the crane control laws take it.
  DriveLimits hoist;
  // Derived by FinalizeModel(): the kinematic tree (crane/kinematic_tree.h; dofs slew, luff and
  // jib, or travel and trolley), the site where the hoist rope leaves the tip, and the crane's
  // composite rigid-body inertia in its base frame (V, or W) in the initial configuration.
  crane::CraneTree tree;
  int hoist_site = -1;
  crane::SpatialInertia reference_inertia;
};

// A rigid payload. L's origin is at its centre of gravity.
struct PayloadModel {
  std::string id;
  Vec3 size_m = Vec3::Zero();  // box dimensions along L's axes [m]
  double mass_kg = 0.0;
  Mat3 I_L = Mat3::Zero();  // rotational inertia about the CoG, in L [kg m^2]
  // Splash-zone loads (payload/splash_zone_loads.h): buoyancy under the incident waves, added
  // mass growing with submergence, drag on the relative velocity, slamming, seabed contact.
  bool splash_zone = true;
  PayloadShape shape;  // MakeBoxPayload: the box of size_m
  SplashZoneParams splash_params;

  // Derived by FinalizeModel().
  Mat3 I_L_inverse = Mat3::Zero();
  SplashZoneModel splash;
};

// Initial values of the state that a scenario sets; the rest follows from statics.
struct InitialConditions {
  struct Crane {
    double slew_rad = 0.0;
    double luff_rad = 0.0;
    double paid_out_m = 0.0;
    double jib_rad = 0.0;    // a crane with a knuckle jib
    double travel_m = 0.0;   // a gantry crane: the portal's position on the rails
    double trolley_m = 0.0;  // a gantry crane: the trolley's position across the girder
  };
  std::vector<Crane> cranes;  // one per CraneModel
  // A payload given a pose starts there at rest (on a deck, held by contacts), with the hook of
  // each crane straight below its boom tip, 1 cm below where its slings would go taut; the
  // others hang at rest below their boom tips (hanging_statics.h). A paid-out length <= 0 of a
  // crane rigged to a resting payload means "just taut": the rope carrying the hook block alone.
  struct Payload {
    bool resting = false;
    int vessel_index = -1;  // the pose is in this vessel's frame V (its weight loads it), or in W
    RigidTransform X_PL;    // P = V or W
  };
  std::vector<Payload> payloads;  // empty, or one per PayloadModel
};

// Contacts (contact/contact_geometry.h): the shapes' bodies are numbered
//   0 the world (fixed: seabed, quays), 1 + k vessel k, 1 + kMaxVessels + j payload j,
// whatever the counts, so a scenario's shapes keep their body when bodies are added.
inline constexpr int kWorldContactBody = 0;
inline constexpr int VesselContactBody(int k) {
  return 1 + k;
}
inline constexpr int PayloadContactBody(int j) {
  return 1 + kMaxVessels + j;
}
inline constexpr int kNumContactBodies = 1 + kMaxVessels + kMaxPayloads;

struct Model {
  std::string name;
  double dt_s = 1e-3;
  double gravity_mps2 = 9.80665;
  double water_density_kgpm3 = 1025.0;
  SeaState sea;  // the realised sea (components fixed at build time from the scenario's seed)
  double wave_amplitude_sum_m = 0.0;       // derived: sum of the amplitudes, a bound on any crest
  double significant_wave_height_m = 0.0;  // derived: 4 sqrt(m0) of the realised sea (derating)
  std::vector<VesselModel> vessels;
  std::vector<CraneModel> cranes;
  std::vector<PayloadModel> payloads;
  // Collision shapes on the bodies above, the pairs that may touch (restitution, friction) and
  // the solver's parameters. No pairs: no contact stage.
  contact::ContactGeometry contacts;
  InitialConditions initial;
};

// The vessel at its station, level at the still water level: X_WV (the start of its statics).
RigidTransform StationPose(const VesselModel& vessel);

// Computes the derived members of each vessel (also the radiation and excitation models, so it
// is called again after a change of dt or of the sea). Returns an empty string on success, else a
// description of what is inconsistent (counts over capacity, bad indices, non-positive masses).
std::string FinalizeModel(Model* model);

}  // namespace liftsim
