#include "liftsim/rt_core/model.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "liftsim/rt_core/capacity.h"
#include "liftsim/rt_core/contact/collision_world.h"
#include "liftsim/rt_core/crane_kinematics.h"
#include "liftsim/rt_core/crane_structure.h"
#include "liftsim/rt_core/hanging_statics.h"
#include "liftsim/rt_core/rigging/check.h"
#include "liftsim/rt_core/rigging/rigging_loads.h"

namespace liftsim {
namespace {

// M_RB at V's origin with the CoG at r = p_VG (linear first):
//   [ m I3      -m [r]x             ]
//   [ m [r]x    I_G - m [r]x [r]x   ]
Mat6 RigidBodyMassAtOrigin(double mass_kg, const Vec3& p_VG, const Mat3& I_G) {
  const Mat3 s = Skew(p_VG);
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = mass_kg * Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass_kg * s;
  m.bottomLeftCorner<3, 3>() = mass_kg * s;
  m.bottomRightCorner<3, 3>() = I_G - mass_kg * s * s;
  return m;
}

// The static tension in air of every rigging element (the DAF's reference, rigging/monitors.h):
// every payload hanging at rest from its cranes, their vessels level at their stations. A "just
// taut" start (paid out <= 0) of a crane rigged to a resting payload takes the length that is
// just taut at the payload's resting pose: the static shares are those of lifting it off from
// there (two hoists at different heights share it as the lever rule says). Without a resting
// payload such a start uses the upper hook limit's length.
void ComputeStaticTensions(Model* model) {
  State state;
  std::array<Vec3, kMaxCranes> p_WT{};
  const int nc = std::min(static_cast<int>(model->cranes.size()), kMaxCranes);
  for (int i = 0; i < nc; ++i) {
    const CraneModel& crane = model->cranes[i];
    CraneState& cs = state.cranes[i];
    cs = InitialCraneState(model->initial.cranes[i]);
    const Vec3 p_VT = crane.X_VC * HoistTipInBase(crane, cs).p_CT;
    p_WT[i] =
        crane.vessel_index < 0 ? p_VT : StationPose(model->vessels[crane.vessel_index]) * p_VT;
    const rigging::RiggingModel& rig = crane.rigging;
    const int j = crane.payload_index;
    double paid_out = std::max(model->initial.cranes[i].paid_out_m, rig.winch.min_paid_out_m);
    if (model->initial.cranes[i].paid_out_m <= 0.0 && j >= 0 &&
        j < static_cast<int>(model->initial.payloads.size()) &&
        model->initial.payloads[j].resting) {
      const InitialConditions::Payload& init = model->initial.payloads[j];
      const RigidTransform X_WL = init.vessel_index >= 0
                                      ? StationPose(model->vessels[init.vessel_index]) * init.X_PL
                                      : init.X_PL;
      const Vec3 p_W_end =
          rig.has_hook ? HookAboveRestingPayload(rig, X_WL, p_WT[i]) : X_WL * rig.p_LA;
      paid_out = JustTautPaidOut(rig, p_WT[i], p_W_end, model->gravity_mps2);
    }
    cs.rigging.winch.paid_out_m = paid_out;
  }
  std::array<bool, kMaxPayloads> hanging{};
  hanging.fill(true);
  SolveHangingStatics(*model, p_WT, hanging, &state);
  for (int i = 0; i < nc; ++i) {
    CraneModel& crane = model->cranes[i];
    rigging::PayloadMotion payload;
    if (crane.payload_index >= 0) payload.X_WL = state.payloads[crane.payload_index].X_WL;
    rigging::RiggingLoads loads;
    rigging::CalcRiggingLoads(crane.rigging, {p_WT[i], Vec3::Zero()}, state.cranes[i].rigging,
                              crane.payload_index >= 0 ? &payload : nullptr, model->gravity_mps2,
                              &loads);
    crane.rigging.monitor.static_tension_N = loads.tension_N;
  }
}

// A gantry whose trolley runs on another gantry's portal: that crane comes first and owns the
// portal (same rails and vessel, the same initial travel, the girder and legs counted once).
void CheckSharedPortal(const Model& model, int i, std::ostringstream& err) {
  const CraneModel& c = model.cranes[i];
  const int k = c.portal_crane;
  const auto fail = [&](const std::string& why) {
    err << "crane " << c.id << ": portal_crane " << k << ": " << why << "; ";
  };
  if (c.kind != CraneKind::kGantry) return fail("only a gantry crane runs on a portal");
  if (k >= i) return fail("the portal's owner must come before this crane");
  const CraneModel& owner = model.cranes[k];
  if (owner.kind != CraneKind::kGantry || owner.portal_crane >= 0) {
    return fail("the owner must be a gantry crane with its own portal");
  }
  if (owner.vessel_index != c.vessel_index || owner.X_VC.p_AB != c.X_VC.p_AB ||
      owner.X_VC.q_AB.coeffs() != c.X_VC.q_AB.coeffs() || owner.gantry.span_m != c.gantry.span_m) {
    return fail("the two trolleys' rails (vessel, X_VC, span) must be the same");
  }
  if (c.gantry.girder_mass_kg != 0.0 || c.gantry.leg_mass_kg != 0.0) {
    return fail("the portal's girder and legs are the owner's: this crane's must be massless");
  }
  if (i < static_cast<int>(model.initial.cranes.size()) &&
      model.initial.cranes[i].travel_m != model.initial.cranes[k].travel_m) {
    return fail("the initial travel must be the owner's");
  }
}

// The vessel's mass properties describe it with its cranes in their initial configuration; the
// cranes' bodies move with their own dynamics, so the hull keeps the rest:
//   M_hull = M_RB - sum_k I_C,k(q_0),   M_hull + A must stay positive definite.
void TakeCranesOutOfTheHulls(Model* model, std::ostringstream& err) {
  for (VesselModel& v : model->vessels) {
    v.crane_reference_inertia_V = crane::SpatialInertia{};
    v.num_cranes = 0;
  }
  const int nc = std::min(static_cast<int>(model->cranes.size()), kMaxCranes);
  const int nv = static_cast<int>(model->vessels.size());
  for (int i = 0; i < nc && i < static_cast<int>(model->initial.cranes.size()); ++i) {
    CraneModel& c = model->cranes[i];
    const CraneState cs = InitialCraneState(model->initial.cranes[i]);
    crane::CraneData scratch;
    c.reference_inertia =
        c.tree.num_bodies > 0 ? CraneCompositeInertia(c, cs, &scratch) : crane::SpatialInertia{};
    if (c.vessel_index >= 0 && c.vessel_index < nv) {
      VesselModel& v = model->vessels[c.vessel_index];
      v.crane_reference_inertia_V = v.crane_reference_inertia_V + c.reference_inertia;
      ++v.num_cranes;
    }
  }
  for (VesselModel& v : model->vessels) {
    v.hull_rigid_body_mass = v.rigid_body_mass - v.crane_reference_inertia_V.Matrix();
    v.hull_mass = v.hull_rigid_body_mass + v.added_mass;
    if (v.crane_reference_inertia_V.mass > 0.0) {
      const Mat6 hull = v.hull_rigid_body_mass;
      if (!(v.mass_kg > v.crane_reference_inertia_V.mass) ||
          Eigen::LLT<Mat6>(0.5 * (hull + hull.transpose())).info() != Eigen::Success) {
        err << "vessel " << v.id
            << ": its cranes' masses and inertias exceed the vessel's own (the vessel's mass "
               "properties include its cranes); ";
      }
    }
  }
}

}  // namespace

RigidTransform StationPose(const VesselModel& vessel) {
  return {QuatFromRollPitchYaw({0.0, 0.0, vessel.yaw_station_rad}),
          Vec3(vessel.p_WV_station.x(), vessel.p_WV_station.y(), 0.0)};
}

std::string FinalizeModel(Model* model) {
  std::ostringstream err;
  if (!(model->dt_s > 0.0)) err << "dt_s must be positive; ";
  if (static_cast<int>(model->vessels.size()) > kMaxVessels) {
    err << "more than " << kMaxVessels << " vessels; ";
  }
  if (static_cast<int>(model->cranes.size()) > kMaxCranes) {
    err << "more than " << kMaxCranes << " cranes; ";
  }
  if (static_cast<int>(model->payloads.size()) > kMaxPayloads) {
    err << "more than " << kMaxPayloads << " payloads; ";
  }
  if (const std::string sea = ValidateSeaState(model->sea); !sea.empty()) {
    err << "sea state: " << sea << "; ";
  }
  if (model->sea.gravity_mps2 != model->gravity_mps2 ||
      model->sea.water_density_kgpm3 != model->water_density_kgpm3) {
    err << "the sea state was built with another gravity or water density than the model's; ";
  }
  if (model->initial.cranes.size() != model->cranes.size()) {
    err << "initial conditions must be given for every crane; ";
  }
  for (VesselModel& v : model->vessels) {
    if (!(v.mass_kg > 0.0)) err << "vessel " << v.id << ": mass must be positive; ";
    v.rigid_body_mass = RigidBodyMassAtOrigin(v.mass_kg, v.p_VG, v.I_G_V);
    const Eigen::FullPivLU<Mat6> lu(v.rigid_body_mass + v.added_mass);
    if (!lu.isInvertible()) {
      err << "vessel " << v.id << ": mass matrix is singular; ";
    } else {
      v.total_mass_inverse = lu.inverse();
    }
    if (v.dp.enabled) {
      const Mat6 total = v.rigid_body_mass + v.added_mass;
      v.dp_tuning.mass = Vec3(total(0, 0), total(1, 1), total(5, 5));
      v.dp_tuning.linear_damping = Vec3(v.damping(0, 0), v.damping(1, 1), v.damping(5, 5));
      v.dp_tuning.stiffness = Vec3(v.restoring(0, 0), v.restoring(1, 1), v.restoring(5, 5));
      v.dp.mass = v.dp_tuning.mass;
      v.dp.gains = DpGainsFromTuning(v.dp_tuning);
      if (!(v.dp.max_thrust.minCoeff() > 0.0)) {
        err << "vessel " << v.id << ": DP needs positive thrust limits; ";
      }
    }
    v.station_restoring = Mat6::Zero();
    for (int i : {0, 1, 5})
      for (int j : {0, 1, 5})
        v.station_restoring(i, j) = v.restoring(i, j);
    if (v.nonlinear_hydrostatics && v.database) {
      err << "vessel " << v.id
          << ": nonlinear hydrostatics with a database's force RAOs would count Froude-Krylov "
             "twice; ";
    }
    v.radiation = RadiationModel{};
    if (v.radiation_system.num_states() > kMaxRadiationStates) {
      err << "vessel " << v.id << ": " << v.radiation_system.num_states()
          << " radiation states, more than this build's " << kMaxRadiationStates << "; ";
    } else if (!v.radiation_system.pairs.empty() && model->dt_s > 0.0) {
      const std::string e = DiscretiseRadiation(v.radiation_system, model->dt_s,
                                                RadiationHold::kFirstOrder, &v.radiation);
      if (!e.empty()) err << "vessel " << v.id << ": radiation: " << e << "; ";
    }
    v.excitation = WaveExcitationModel{};
    if (v.database && !v.database->excitation.empty() && !model->sea.components.empty()) {
      const std::string e = BuildWaveExcitation(*v.database, model->sea, &v.excitation);
      if (!e.empty()) err << "vessel " << v.id << ": wave excitation: " << e << "; ";
    }
  }
  for (CraneModel& c : model->cranes) {
    if (c.vessel_index >= static_cast<int>(model->vessels.size())) {
      err << "crane " << c.id << ": vessel index out of range; ";
    }
    if (c.payload_index >= static_cast<int>(model->payloads.size())) {
      err << "crane " << c.id << ": payload index out of range; ";
    }
    if (c.kind == CraneKind::kBoom && !(c.boom_length_m > 0.0)) {
      err << "crane " << c.id << ": boom length must be positive; ";
    }
    if (c.kind == CraneKind::kGantry && c.has_jib) {
      err << "crane " << c.id << ": a gantry crane has no jib; ";
    }
    if (c.portal_crane >= 0)
      CheckSharedPortal(*model, static_cast<int>(&c - model->cranes.data()), err);
    const rigging::WinchModel& w = c.rigging.winch;
    c.hoist = {w.max_line_speed_mps, w.max_accel_mps2, w.min_paid_out_m, w.max_paid_out_m, true};
    const double payload_mass =
        c.payload_index >= 0 && c.payload_index < static_cast<int>(model->payloads.size())
            ? model->payloads[c.payload_index].mass_kg
            : 0.0;
    if (const std::string e = rigging::CheckRiggingModel(c.rigging, payload_mass, model->dt_s);
        !e.empty()) {
      err << "crane " << c.id << ": " << e << "; ";
    }
    if (const std::string e = crane_control::CheckCraneControlModel(c.control); !e.empty()) {
      err << "crane " << c.id << ": " << e << "; ";
    }
    if (c.has_jib && !(c.jib_length_m > 0.0)) {
      err << "crane " << c.id << ": jib length must be positive; ";
    }
    if (const std::string e = BuildCraneTree(&c); !e.empty()) {
      err << "crane " << c.id << ": " << e << "; ";
    }
  }
  TakeCranesOutOfTheHulls(model, err);
  if (!model->initial.payloads.empty() &&
      model->initial.payloads.size() != model->payloads.size()) {
    err << "initial payload poses must be given for every payload or none; ";
  }
  if (!model->contacts.pairs.empty()) {
    std::string e = contact::ValidateContactGeometry(model->contacts);
    for (const contact::ShapeDesc& shape : model->contacts.shapes) {
      const int b = shape.body;
      const bool vessel = b >= VesselContactBody(0) && b < PayloadContactBody(0);
      const bool payload = b >= PayloadContactBody(0) && b < kNumContactBodies;
      if ((vessel && b - VesselContactBody(0) >= static_cast<int>(model->vessels.size())) ||
          (payload && b - PayloadContactBody(0) >= static_cast<int>(model->payloads.size())) ||
          b < 0 || b >= kNumContactBodies) {
        e += (e.empty() ? "" : "; ") + std::string("shape '") + shape.name +
             "' is on a body the model does not have";
      }
    }
    if (e.empty() && !contact::CollisionWorld::Create(model->contacts, &e)) {
      if (e.empty()) e = "Bullet could not build the collision world";
    }
    if (!e.empty()) err << "contacts: " << e << "; ";
  }
  // Hs = 4 sqrt(m0), m0 = sum a^2 / 2 over the realised components.
  model->wave_amplitude_sum_m = 0.0;
  double m0 = 0.0;
  for (const WaveComponent& c : model->sea.components) {
    model->wave_amplitude_sum_m += std::abs(c.amplitude_m);
    m0 += 0.5 * c.amplitude_m * c.amplitude_m;
  }
  model->significant_wave_height_m = 4.0 * std::sqrt(m0);
  for (PayloadModel& p : model->payloads) {
    if (!(p.mass_kg > 0.0)) err << "payload " << p.id << ": mass must be positive; ";
    if (p.splash_zone && p.mass_kg > 0.0) {
      const std::string e = MakeSplashZoneModel(p.shape, p.splash_params, p.mass_kg,
                                                model->water_density_kgpm3, &p.splash);
      if (!e.empty()) err << "payload " << p.id << ": splash zone: " << e << "; ";
    }
    // One seabed: the contact stage's when it pairs a world shape with this payload.
    const int body = PayloadContactBody(static_cast<int>(&p - model->payloads.data()));
    const int num_shapes = static_cast<int>(model->contacts.shapes.size());
    for (const contact::PairDesc& pair : model->contacts.pairs) {
      if (pair.shape_a < 0 || pair.shape_a >= num_shapes || pair.shape_b < 0 ||
          pair.shape_b >= num_shapes) {
        continue;  // (reported by the contact checks above)
      }
      const int a = model->contacts.shapes[pair.shape_a].body;
      const int b = model->contacts.shapes[pair.shape_b].body;
      if ((a == kWorldContactBody && b == body) || (b == kWorldContactBody && a == body)) {
        p.splash.seabed_contact = false;
      }
    }
    const Eigen::FullPivLU<Mat3> lu(p.I_L);
    if (!lu.isInvertible()) {
      err << "payload " << p.id << ": rotational inertia is singular; ";
    } else {
      p.I_L_inverse = lu.inverse();
    }
  }
  std::string s = err.str();
  if (s.empty()) ComputeStaticTensions(model);
  if (s.size() >= 2) s.resize(s.size() - 2);
  return s;
}

}  // namespace liftsim
