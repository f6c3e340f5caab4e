#pragma once
// The splash-zone description of one payload: its shape mesh and the hydrodynamic coefficients of
// DNV-RP-H103 (dnv_coefficients.h), built once from a PayloadShape, then const. Plain fixed-size
// data (trivially copyable), read by ComputeSplashZoneLoads on the real-time thread.
//
// Frames: L the payload frame (origin at the CoG), S the shape frame placed in L by X_LS. The
// coefficients are per axis of S (z is the shape's vertical: heave, slamming on the S-bottom).
//
// Defaults (a value <= 0 in SplashZoneParams selects the default):
//   - added mass, fully submerged, per S axis: box -> BoxAddedMass, cylinder ->
//     CylinderAddedMass, convex mesh -> BoxAddedMass of its bounding box in S;
//   - rotational added inertia (an estimate, DNV gives no 3D table for it): each translational
//     added mass spread uniformly over the body's extent across the rotation axis,
//       box / mesh: J_x = A_z ly^2/12 + A_y lz^2/12 (cyclic); cylinder: J_x = J_y = A_z R^2/4 +
//       A_x H^2/12, J_z = 0 (no added inertia about the symmetry axis in potential flow);
//   - drag coefficients per S axis: BoxDragCoefficients / CylinderDragCoefficients (mesh: of its
//     bounding box);
//   - rotational drag (a simple stated damping term): the strip drag of the surface,
//       tau_i = -rho c_i |w_i| w_i,  c_i = (1/4) Cd_rot,i int_S |((e_i x r) . n)|^3 dA,
//     r from the shape's centroid; the closed-surface integral meets every strip twice (its
//     advancing and its trailing side), hence 1/4 instead of 1/2; Cd_rot,i the mean of the drag
//     coefficients of the two other axes; integrated at build time over each triangle
//     (32 x 32 sub-triangles, centroid rule: 0.15 % for a box);
//   - slamming coefficient C_s = 5.0 (kSlammingCoefficientFlat), slamming area A_s = the body's
//     area projected along S's z (the bottom of a box or cylinder);
//   - slamming rise depth h_r = A_plate / (rho C_s A_s), A_plate the deep-water added mass of the
//     bottom as a plate (rectangle / disc): the slamming impulse 0.5 rho C_s A_s v h_r then equals
//     2 x (A_plate / 2) v, twice the momentum of the one-sided (surface) plate added mass after
//     von Karman, i.e. the DNV peak force held for the time the bottom needs to build that added
//     mass (slamming.h);
//   - seabed contact points (L): box corners; cylinder: 16 points on each rim; mesh: its vertices
//     (at most kMaxSeabedContactPoints, evenly subsampled); per-point stiffness so that half of the
//     points in contact carry the body at f = 2 Hz: k_p = m (2 pi f)^2 / (n / 2); damping ratio
//     0.5 on the mass share m / (n / 2); friction 0.5 (regularised below 0.01 m/s).

#include <array>
#include <string>

#include "liftsim/rt_core/payload/payload_shape.h"
#include "liftsim/rt_core/payload/seabed_contact.h"
#include "liftsim/rt_core/spatial.h"

namespace liftsim {

struct SplashZoneParams {
  Vec3 added_mass_kg = Vec3::Zero();                   // fully submerged, per S axis
  Vec3 rotational_added_inertia_kgm2 = -Vec3::Ones();  // per S axis; < 0 entries: default
  Vec3 drag_coefficient = Vec3::Zero();                // per S axis
  Vec3 rotational_drag_coefficient = Vec3::Zero();
  double slamming_coefficient = 0.0;
  double slam_rise_depth_m = 0.0;
  bool slamming = true;
  double seabed_frequency_hz = 2.0;
  double seabed_damping_ratio = 0.5;
  double seabed_friction = 0.5;
  double seabed_slip_velocity_mps = 0.01;
};

struct SplashZoneModel {
  PayloadMesh mesh_S;                                   // the shape in S
  MeshVolume volume_S;                                  // its volume and centroid in S
  RigidTransform X_LS;                                  // placement of S in L
  Vec3 added_mass_S_kg = Vec3::Zero();                  // fully submerged, along S's axes
  Vec3 rotational_added_inertia_S_kgm2 = Vec3::Zero();  // about S's axes through B
  Vec3 drag_coefficient_S = Vec3::Zero();
  Vec3 rotational_drag_S_m5 = Vec3::Zero();  // c_i (without rho) [m^5]
  double slamming_coefficient = 0.0;
  double slamming_area_m2 = 0.0;
  double slam_rise_depth_m = 0.0;
  bool slamming = true;
  Vec3 bottom_size_m = Vec3::Zero();  // S-bottom extents (x, y); round: diameter in x
  bool bottom_round = false;
  double footprint_radius_m = 0.0;  // horizontal half-extent in S about the centroid's axis
  double bounding_radius_m = 0.0;   // largest distance of a vertex from the centroid
  SeabedContactParams seabed;
  // The penalty seabed of load 8 (splash_zone_loads.h). FinalizeModel turns it off when the
  // model's contact stage has the seabed (a world shape paired with this payload): one seabed.
  bool seabed_contact = true;
  int num_contact_points = 0;
  std::array<Vec3, kMaxSeabedContactPoints> p_LP{};  // contact points in L
};

// Build time: fills *model from the shape, the overrides and the payload's mass. "" on success,
// else what is wrong (bad shape, negative overrides, non-positive mass or density).
std::string MakeSplashZoneModel(const PayloadShape& shape, const SplashZoneParams& params,
                                double mass_kg, double water_density_kgpm3, SplashZoneModel* model);

}  // namespace liftsim
