#include "liftsim/rt_core/step.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cstdlib>
#include <string>

#include "liftsim/rt_core/contact/rigid_body_inverse_mass.h"
#include "liftsim/rt_core/crane/dynamics.h"
#include "liftsim/rt_core/crane_control/ahc.h"
#include "liftsim/rt_core/crane_control/hoist_control.h"
#include "liftsim/rt_core/crane_control/lmi.h"
#include "liftsim/rt_core/crane_control/load_chart.h"
#include "liftsim/rt_core/crane_kinematics.h"
#include "liftsim/rt_core/crane_structure.h"
#include "liftsim/rt_core/drive.h"
#include "liftsim/rt_core/rigging/monitors.h"
#include "liftsim/rt_core/rigging/rigging_loads.h"
#include "liftsim/rt_core/rigging/winch.h"
#include "liftsim/rt_core/vessel/nonlinear_hydrostatics.h"
#include "liftsim/rt_core/vessel_dynamics.h"

namespace liftsim {
namespace {

int Count(std::size_t n, int cap) {
  return std::min(static_cast<int>(n), cap);
}

// The boom tip's height and vertical velocity in W, as the heave compensation measures it (the
// vessel's true motion as the MRU's).
crane_control::TipVerticalMotion TipVertical(const CraneModel& crane, const State& state,
                                             const CraneState& cs) noexcept {
  if (crane.vessel_index >= 0) {
    const VesselState& vs = state.vessels[crane.vessel_index];
    return crane_control::MeasureTipVerticalMotion(vs.X_WV, vs.V_WV_V, crane, cs);
  }
  const TipKinematics tip = HoistTipInBase(crane, cs);
  return {(crane.X_VC * tip.p_CT).z(), (crane.X_VC.q_AB * tip.v_CT_C).z()};
}

// Stage 1: operator commands -> LMI cut-outs -> drive speed targets (through acceleration limits);
// the hoist's target from the control systems (AHC, constant tension, AOPS) and the winch (power
// limit, brake, render). The tensions are those the previous step's monitors latched in State.
void ApplyInputs(const Model& model, const Inputs& inputs, State* state, Workspace* ws) noexcept {
  const int nc = Count(model.cranes.size(), kMaxCranes);
  for (int i = 0; i < nc; ++i) {
    const CraneModel& crane = model.cranes[i];
    const rigging::RiggingModel& rig = crane.rigging;
    CraneState& cs = state->cranes[i];
    CraneCommand cmd = inputs.cranes[i];
    cmd.ahc_enabled = cmd.ahc_enabled && crane.control.has_ahc;
    cmd.constant_tension_enabled =
        cmd.constant_tension_enabled && crane.control.has_constant_tension;
    cmd.mops_triggered = cmd.mops_triggered && crane.control.has_mops && !cmd.emergency_stop;
    const double rope_tension = cs.rigging.monitor[rigging::kWireElement].tension_N;
    const Vec3 p_CT = HoistTipInBase(crane, cs).p_CT;
    ws->radius_m[i] = crane_control::HookRadiusOfTip(crane, p_CT);
    ws->lmi[i] = crane_control::LmiReading{};
    if (!crane.control.charts.empty()) {
      const double swl = crane_control::SafeWorkingLoad(crane.control, ws->radius_m[i],
                                                        model.significant_wave_height_m);
      ws->lmi[i] = crane_control::UpdateLmi(crane.control.lmi, rig.wire.n_falls * rope_tension, swl,
                                            &cs.control.lmi);
      if (crane.kind == CraneKind::kGantry) {
        crane_control::ApplyGantryLmiCutouts(ws->lmi[i], p_CT.y(), &cmd);
      } else {
        crane_control::ApplyLmiCutouts(ws->lmi[i], &cmd);
      }
    }
    // The drives follow their commands kinematically; their speed change over the step is the
    // joint acceleration the crane's dynamics (stage 5) take as prescribed.
    crane::JointVector& qdd = ws->qdd[i];
    qdd.resize(crane.tree.num_dofs);
    for (int dof = 0; dof < crane.tree.num_dofs; ++dof) {
      DriveState& d = CraneDrive(crane, &cs, dof);
      if (DriveIsTheOwnersPortal(crane, dof)) {  // (the owner, a lower index, comes first)
        d = state->cranes[crane.portal_crane].travel;
        qdd[dof] = ws->qdd[crane.portal_crane][kTravelDof];
        continue;
      }
      const double before = d.speed;
      UpdateDriveSpeed(CraneDriveLimits(crane, dof), CraneDriveCommand(crane, cmd, dof),
                       cmd.emergency_stop, model.dt_s, &d);
      qdd[dof] = (d.speed - before) / model.dt_s;
    }
    crane_control::HoistMeasurement m;
    m.tip = TipVertical(crane, *state, cs);
    m.paid_out_m = cs.rigging.winch.paid_out_m;
    m.paid_out_rate_mps = cs.rigging.winch.speed_mps;
    m.line_tension_N = rope_tension;
    ws->hoist_control[i] = crane_control::HoistSpeedTarget(
        crane.control, crane.hoist, cmd, cmd.mops_triggered, m, model.dt_s, &cs.control);
    // The winch's command hoists for > 0: the opposite of the paid-out rate's.
    rigging::UpdateWinchSpeed(rig.winch, rig.wire, -ws->hoist_control[i].drive_command,
                              cmd.emergency_stop, rope_tension, model.dt_s, &cs.rigging.winch);
    ws->command[i] = cmd;
  }
}

// Stage 2: vessel poses -> crane bases -> boom tips and boom planes.
void Kinematics(const Model& model, const State& state, Workspace* ws) noexcept {
  const int nc = Count(model.cranes.size(), kMaxCranes);
  for (int i = 0; i < nc; ++i) {
    const CraneModel& crane = model.cranes[i];
    const TipKinematics tip = HoistTipInBase(crane, state.cranes[i]);
    const Vec3 p_VT = crane.X_VC * tip.p_CT;
    const Vec3 v_VT_V = crane.X_VC.q_AB * tip.v_CT_C;  // relative to V
    if (crane.vessel_index < 0) {
      ws->X_WT[i] = {crane.X_VC.q_AB, p_VT};
      ws->v_WT_W[i] = v_VT_V;
    } else {
      const VesselState& vs = state.vessels[crane.vessel_index];
      const Vec3 v_WV_V = vs.V_WV_V.head<3>();
      const Vec3 w_WV_V = vs.V_WV_V.tail<3>();
      ws->X_WT[i] = {vs.X_WV.q_AB * crane.X_VC.q_AB, vs.X_WV * p_VT};
      ws->v_WT_W[i] = vs.X_WV.q_AB * (v_WV_V + w_WV_V.cross(p_VT) + v_VT_V);
    }
    // A gantry's "boom plane" is its rails' vertical plane (offlead along the rails).
    const double slew = crane.kind == CraneKind::kGantry ? 0.0 : state.cranes[i].slew.position;
    ws->q_WB[i] = rigging::BoomPlaneRotation(ws->X_WT[i].q_AB, slew);
    CraneJointState(crane, state.cranes[i], &ws->q[i], &ws->qd[i]);
  }
}

// Stage 3: the incident waves at this step, where they are needed.
void Environment(const Model& model, const State& state, Workspace* ws) noexcept {
  AdvanceWaves(state.step, &ws->waves);
  const int nv = Count(model.vessels.size(), kMaxVessels);
  for (int k = 0; k < nv; ++k) {
    const Vec3& p = state.vessels[k].X_WV.p_AB;
    ws->surface_at_vessel[k] = WaveSurfaceAt(ws->waves, p.x(), p.y());
  }
}

// Stage 4a: the rigging of each crane: rope and sling tensions, forces on tip, hook, payload.
void RiggingLoads(const Model& model, const State& state, Workspace* ws) noexcept {
  const int nc = Count(model.cranes.size(), kMaxCranes);
  for (int i = 0; i < nc; ++i) {
    const CraneModel& crane = model.cranes[i];
    rigging::PayloadMotion payload;
    if (crane.payload_index >= 0) {
      const PayloadState& ps = state.payloads[crane.payload_index];
      payload = {ps.X_WL, ps.v_WL_W, ps.w_WL_L};
    }
    rigging::CalcRiggingLoads(
        crane.rigging, {ws->X_WT[i].p_AB, ws->v_WT_W[i]}, state.cranes[i].rigging,
        crane.payload_index >= 0 ? &payload : nullptr, model.gravity_mps2, &ws->rigging[i]);
  }
}

// Stage 4: all loads on vessels and payloads.
void Loads(const Model& model, const State& state, Workspace* ws) noexcept {
  RiggingLoads(model, state, ws);
  const int nv = Count(model.vessels.size(), kMaxVessels);
  for (int k = 0; k < nv; ++k) {
    const VesselModel& vessel = model.vessels[k];
    const VesselState& vs = state.vessels[k];
    Vec6 w = -vessel.damping * vs.V_WV_V + QuadraticDampingWrench(vessel, vs.V_WV_V);
    if (vessel.nonlinear_hydrostatics) {
      // Pressure over the wetted hull and the weight; the mooring stays linear.
      w += NonlinearHydrostaticWrench(vessel, vs.X_WV, model.gravity_mps2, ws->waves,
                                      &ws->hydrostatics) +
           RestoringWrench(vessel, vessel.station_restoring, vs.X_WV);
    } else {
      w += RestoringWrench(vessel, vs.X_WV);
    }
    ws->excitation_V[k].setZero();
    if (!vessel.excitation.empty()) {
      const Vec3& p = vs.X_WV.p_AB;
      const double yaw = RollPitchYawFromQuat(vs.X_WV.q_AB).yaw_rad;
      WaveComponentPhasesAt(ws->waves, p.x(), p.y(), ws->cos_theta, ws->sin_theta);
      ws->excitation_V[k] = YawFrameWrenchToV(
          WaveExcitationH(vessel.excitation, ws->cos_theta, ws->sin_theta, yaw), vs.X_WV.q_AB, yaw);
      w += ws->excitation_V[k];
    }
    ws->radiation_V[k].setZero();
    if (!vessel.radiation.empty()) {
      ws->radiation_V[k] = RadiationForce(vessel.radiation, vs.radiation);
      w += ws->radiation_V[k];
    }
    ws->dp_out[k] = DpOutput{};
    if (vessel.dp.enabled) {
      // DP holds the station (instructor set points come with the instructor commands).
      DpCommand command;
      command.set_point_W =
          Vec3(vessel.p_WV_station.x(), vessel.p_WV_station.y(), vessel.yaw_station_rad);
      DpStep(vessel.dp, command, vs.X_WV, vs.V_WV_V, model.dt_s, vs.dp, &ws->dp_next[k],
             &ws->dp_out[k]);
      w += DpThrustWrenchV(ws->dp_out[k].thrust);
    }
    ws->wrench_V[k] = w;
  }
  const int np = Count(model.payloads.size(), kMaxPayloads);
  for (int j = 0; j < np; ++j) {
    const PayloadModel& pm = model.payloads[j];
    const PayloadState& ps = state.payloads[j];
    ws->force_L_W[j] = Vec3(0.0, 0.0, -pm.mass_kg * model.gravity_mps2);
    ws->torque_L_L[j].setZero();
    // The water's loads, when the payload can reach the water: its lowest point at or below the
    // highest possible crest (the sum of the amplitudes), or a seabed within reach.
    const double lowest_z = ps.X_WL.p_AB.z() - pm.splash.bounding_radius_m -
                            (pm.splash.X_LS * pm.splash.volume_S.p_LC).norm();
    ws->splash_active[j] = pm.splash_zone && lowest_z <= model.wave_amplitude_sum_m;
    if (ws->splash_active[j]) {
      ComputeSplashZoneLoads(pm.splash, ws->waves, ps, model.dt_s, &ws->splash[j]);
      Vec3 f_W, tau_L;
      SplashZoneForceTorque(ws->splash[j], ps.X_WL, &f_W, &tau_L);
      ws->force_L_W[j] += f_W;
      ws->torque_L_L[j] += tau_L;
    } else {
      ws->splash[j] = SplashZoneLoads{};
    }
  }
  const int nc = Count(model.cranes.size(), kMaxCranes);
  for (int i = 0; i < nc; ++i) {
    const CraneModel& crane = model.cranes[i];
    const rigging::RiggingLoads& r = ws->rigging[i];
    if (crane.payload_index >= 0) {
      ws->force_L_W[crane.payload_index] += r.f_payload_W;
      ws->torque_L_L[crane.payload_index] += r.tau_payload_L;
    }
  }
}

// Gravity in a crane's base frame: R_WV^T g_W for a crane on a vessel, g_W for a fixed one.
Vec3 GravityInBase(const Model& model, const State& state, const CraneModel& crane) noexcept {
  const Vec3 g_W(0.0, 0.0, -model.gravity_mps2);
  if (crane.vessel_index < 0) return g_W;
  return state.vessels[crane.vessel_index].X_WV.q_AB.conjugate() * g_W;
}

// Stage 5a: each crane's part in its vessel's motion (crane/dynamics.h, driven joints): the
// composite inertia IC and the base force f0 it needs at a'_0 = 0. A fixed crane's base does
// not move: its inverse dynamics give the torques at once.
void CraneContributions(const Model& model, const State& state, Workspace* ws) noexcept {
  const int nc = Count(model.cranes.size(), kMaxCranes);
  for (int i = 0; i < nc; ++i) {
    const CraneModel& crane = model.cranes[i];
    // The rigging pulls the hoist tip: a force on the crane's outermost body, which the
    // dynamics carry to the drives and the base.
    const Quat q_BW = crane.vessel_index >= 0
                          ? state.vessels[crane.vessel_index].X_WV.q_AB.conjugate()
                          : Quat::Identity();
    crane::BodyForces& f = ws->crane_forces[i];
    f.fill(crane::Force::Zero());
    crane::ForwardKinematics(crane.tree, ws->q[i], &ws->crane_data[i]);
    crane::AddSiteForce(crane.tree, ws->crane_data[i], crane.hoist_site,
                        q_BW * ws->rigging[i].f_tip_W, &f);
    const Vec3 g_B = GravityInBase(model, state, crane);
    if (crane.vessel_index < 0) {
      const crane::BaseMotion fixed{crane::Motion::Zero(), crane::Motion::Zero(), g_B};
      crane::InverseDynamics(crane.tree, fixed, ws->q[i], ws->qd[i], ws->qdd[i],
                             &ws->crane_forces[i], &ws->crane_data[i]);
      continue;
    }
    const crane::Motion v_V = crane::Motion::FromVector(state.vessels[crane.vessel_index].V_WV_V);
    crane::CraneBaseContribution(crane.tree, v_V, g_B, ws->q[i], ws->qd[i], ws->qdd[i],
                                 &ws->crane_forces[i], &ws->crane_data[i]);
  }
}

// Stage 5b: a vessel with cranes on board, as the floating base of their trees:
//   (M_hull + A + sum_k IC_k) a'_0 = w - C_hull(nu) nu - (M_hull + A) a_g - sum_k f0_k
// with w every other load and the weight of the cranes' initial configuration given back
// (the restoring C eta balances it already): w += -[m g_V ; c x m g_V] of I_C(q_0).
Vec6 VesselWithCranesAcceleration(const Model& model, const State& state, int k,
                                  Workspace* ws) noexcept {
  const VesselModel& vessel = model.vessels[k];
  const VesselState& vs = state.vessels[k];
  const Vec3 g_V = vs.X_WV.q_AB.conjugate() * Vec3(0.0, 0.0, -model.gravity_mps2);
  const crane::Motion v_V = crane::Motion::FromVector(vs.V_WV_V);
  const crane::SpatialInertia& I0 = vessel.crane_reference_inertia_V;
  const Vec3 weight0 = I0.mass * g_V;
  crane::FloatingBase base;
  base.inertia = vessel.hull_mass;
  base.bias = crane::RigidBodyBias(vessel.hull_rigid_body_mass, v_V);
  base.wrench =
      crane::Force::FromVector(ws->wrench_V[k]) - crane::Force{weight0, I0.com.cross(weight0)};
  std::array<const crane::CraneData*, kMaxCranes> on_board{};
  int n = 0;
  const int nc = Count(model.cranes.size(), kMaxCranes);
  for (int i = 0; i < nc; ++i)
    if (model.cranes[i].vessel_index == k) on_board[n++] = &ws->crane_data[i];
  const crane::Motion a = crane::SolveBaseAcceleration(base, g_V, on_board.data(), n);
  for (int i = 0; i < nc; ++i)
    if (model.cranes[i].vessel_index == k)
      crane::CraneDrivenTorques(model.cranes[i].tree, a, g_V, &ws->crane_data[i]);
  return a.ToVector();
}

// Stage 5: accelerations.
void Accelerations(const Model& model, const State& state, Workspace* ws) noexcept {
  CraneContributions(model, state, ws);
  const int nv = Count(model.vessels.size(), kMaxVessels);
  for (int k = 0; k < nv; ++k) {
    ws->a_WV_V[k] =
        model.vessels[k].num_cranes > 0
            ? VesselWithCranesAcceleration(model, state, k, ws)
            : VesselAcceleration(model.vessels[k], state.vessels[k].V_WV_V, ws->wrench_V[k]);
  }
  const int np = Count(model.payloads.size(), kMaxPayloads);
  for (int j = 0; j < np; ++j) {
    const PayloadModel& pm = model.payloads[j];
    const Vec3& w = state.payloads[j].w_WL_L;
    if (ws->splash_active[j] && ws->splash[j].submerged_volume_m3 > 0.0) {
      // With added mass (6x6 about the CoG, in L, for [v_L; w_L]), solved implicitly: a flat
      // body's added mass can exceed its own.
      //   (M_RB + A) [a_L; alpha] = [R^T F_W; tau_L - w x I w]
      const Quat& q_WL = state.payloads[j].X_WL.q_AB;
      Mat6& m6 = ws->payload_mass_L[j];
      m6 = ws->splash[j].added_mass_L;
      m6.topLeftCorner<3, 3>() += pm.mass_kg * Mat3::Identity();
      m6.bottomRightCorner<3, 3>() += pm.I_L;
      Vec6 rhs;
      rhs.head<3>() = q_WL.conjugate() * ws->force_L_W[j];
      rhs.tail<3>() = ws->torque_L_L[j] - w.cross(pm.I_L * w);
      const Vec6 a = m6.ldlt().solve(rhs);
      ws->a_WL_W[j] = q_WL * Vec3(a.head<3>());
      ws->alpha_WL_L[j] = a.tail<3>();
      continue;
    }
    ws->a_WL_W[j] = ws->force_L_W[j] / pm.mass_kg;
    // Euler's equations in L: I dw/dt = tau - w x I w (I^-1 computed once, by FinalizeModel).
    ws->alpha_WL_L[j] = pm.I_L_inverse * (ws->torque_L_L[j] - w.cross(pm.I_L * w));
  }
}

// Stage 6: contacts. With the velocities the accelerations predict for the end of the step,
// V* = V + A dt, the impulses (contact/contact_solver.h) give each body a velocity change dV
// such that no contact point approaches (or it rebounds by the restitution law), and a pose
// correction dX that removes penetration without adding velocity. Bodies are numbered as
// VesselContactBody / PayloadContactBody; a vessel's inverse mass includes its added mass, and
// so does a payload's while it is in the water (the splash zone's added mass of this step: a
// box landing on the seabed or a submerged deck moves water with it).
void Contacts(const Model& model, State* state, Workspace* ws) noexcept {
  ws->contact_points.count = 0;
  ws->contact_result.num_points = 0;
  ws->contact_result.num_events = 0;
  ws->contact_result.events_dropped = 0;
  ws->contacts_applied = false;
  if (!ws->collision_world) return;
  const int nv = Count(model.vessels.size(), kMaxVessels);
  const int np = Count(model.payloads.size(), kMaxPayloads);
  std::array<RigidTransform, kNumContactBodies> X_WB{};
  for (int k = 0; k < nv; ++k)
    X_WB[VesselContactBody(k)] = state->vessels[k].X_WV;
  for (int j = 0; j < np; ++j)
    X_WB[PayloadContactBody(j)] = state->payloads[j].X_WL;
  ws->collision_world->Detect(X_WB, &ws->contact_points);
  // Nothing touches now nor did last step: no impulses, no events (the usual case in the air).
  if (ws->contact_points.count == 0 && state->contacts.count == 0) return;
  const double dt = model.dt_s;
  for (int k = 0; k < nv; ++k) {
    const VesselState& vs = state->vessels[k];
    contact::ContactBody& b = ws->contact_bodies[VesselContactBody(k)];
    const Vec6 nu = vs.V_WV_V + ws->a_WV_V[k] * dt;
    b.X_WB = vs.X_WV;
    b.V_WB_W << vs.X_WV.q_AB * nu.head<3>(), vs.X_WV.q_AB * nu.tail<3>();
    b.Minv_W = contact::ExpressMassInWorld(model.vessels[k].total_mass_inverse, vs.X_WV.q_AB);
  }
  for (int j = 0; j < np; ++j) {
    const PayloadModel& pm = model.payloads[j];
    const PayloadState& ps = state->payloads[j];
    contact::ContactBody& b = ws->contact_bodies[PayloadContactBody(j)];
    const Mat3 R = ps.X_WL.q_AB.toRotationMatrix();
    b.X_WB = ps.X_WL;
    b.V_WB_W << ps.v_WL_W + ws->a_WL_W[j] * dt, R * (ps.w_WL_L + ws->alpha_WL_L[j] * dt);
    if (ws->splash_active[j] && ws->splash[j].submerged_volume_m3 > 0.0) {
      b.Minv_W =
          contact::ExpressMassInWorld(contact::InverseMass(ws->payload_mass_L[j]), ps.X_WL.q_AB);
      continue;
    }
    b.Minv_W.setZero();
    b.Minv_W.topLeftCorner<3, 3>() = Mat3::Identity() / pm.mass_kg;
    b.Minv_W.bottomRightCorner<3, 3>() = R * pm.I_L_inverse * R.transpose();
  }
  contact::SolveContacts(model.contacts, ws->contact_points, ws->contact_bodies, dt,
                         &state->contacts, &ws->contact_result);
  ws->contacts_applied = true;
}

// Stage 7: semi-implicit (symplectic) Euler: velocities first (with the contacts' velocity
// changes), then positions with the new velocities, then the contacts' pose corrections.
// Energy-stable for the oscillators of this model at dt << their periods.
void Integrate(const Model& model, const Workspace& ws, State* state) noexcept {
  const double dt = model.dt_s;
  const bool contacts = ws.contacts_applied;
  const int nv = Count(model.vessels.size(), kMaxVessels);
  for (int k = 0; k < nv; ++k) {
    VesselState& vs = state->vessels[k];
    const Vec6 nu_begin = vs.V_WV_V;
    vs.V_WV_V += ws.a_WV_V[k] * dt;
    if (contacts) {
      const Vec6& dV = ws.contact_result.dV_W[VesselContactBody(k)];
      const Quat q_VW = vs.X_WV.q_AB.conjugate();
      vs.V_WV_V.head<3>() += q_VW * dV.head<3>();
      vs.V_WV_V.tail<3>() += q_VW * dV.tail<3>();
    }
    vs.X_WV.p_AB += vs.X_WV.q_AB * vs.V_WV_V.head<3>() * dt;
    vs.X_WV.q_AB = IntegrateRotation(vs.X_WV.q_AB, vs.V_WV_V.tail<3>(), dt);
    if (contacts) {
      contact::ApplyPoseCorrection(ws.contact_result.dX_W[VesselContactBody(k)], &vs.X_WV);
    }
    // The radiation filter sees the velocity over the step (first-order hold between them).
    const RadiationModel& radiation = model.vessels[k].radiation;
    if (!radiation.empty()) AdvanceRadiation(radiation, nu_begin, vs.V_WV_V, &vs.radiation);
    if (model.vessels[k].dp.enabled) vs.dp = ws.dp_next[k];
  }
  const int np = Count(model.payloads.size(), kMaxPayloads);
  for (int j = 0; j < np; ++j) {
    PayloadState& ps = state->payloads[j];
    ps.v_WL_W += ws.a_WL_W[j] * dt;
    ps.w_WL_L += ws.alpha_WL_L[j] * dt;
    if (contacts) {
      const Vec6& dV = ws.contact_result.dV_W[PayloadContactBody(j)];
      ps.v_WL_W += dV.head<3>();
      ps.w_WL_L += ps.X_WL.q_AB.conjugate() * dV.tail<3>();
    }
    ps.X_WL.p_AB += ps.v_WL_W * dt;
    ps.X_WL.q_AB = IntegrateRotation(ps.X_WL.q_AB, ps.w_WL_L, dt);
    if (contacts) {
      contact::ApplyPoseCorrection(ws.contact_result.dX_W[PayloadContactBody(j)], &ps.X_WL);
    }
  }
  const int nc = Count(model.cranes.size(), kMaxCranes);
  for (int i = 0; i < nc; ++i) {
    CraneState& cs = state->cranes[i];
    const CraneModel& crane = model.cranes[i];
    for (int dof = 0; dof < crane.tree.num_dofs; ++dof) {
      if (DriveIsTheOwnersPortal(crane, dof)) {
        cs.travel = state->cranes[crane.portal_crane].travel;  // (integrated first)
        continue;
      }
      IntegrateDrive(CraneDriveLimits(crane, dof), dt, &CraneDrive(crane, &cs, dof));
    }
    rigging::IntegrateWinch(crane.rigging.winch, dt, &cs.rigging.winch);
    rigging::IntegrateHook(crane.rigging, ws.rigging[i], dt, &cs.rigging.hook);
  }
  ++state->step;
}

// Stage 8: monitors (latches in State), from the rigging loads of the new state.
void Monitors(const Model& model, State* state, Workspace* ws) noexcept {
  const int nc = Count(model.cranes.size(), kMaxCranes);
  for (int i = 0; i < nc; ++i) {
    rigging::UpdateRiggingMonitors(model.cranes[i].rigging, ws->rigging[i], ws->q_WB[i],
                                   state->step, model.dt_s, &state->cranes[i].rigging,
                                   &ws->rigging_monitor[i]);
  }
}

// The monitor outputs of a state without updating its latches (CalcOutputs): no events.
void MonitorReadings(const Model& model, const State& state, Workspace* ws) noexcept {
  const int nc = Count(model.cranes.size(), kMaxCranes);
  for (int i = 0; i < nc; ++i) {
    const rigging::RiggingModel& rig = model.cranes[i].rigging;
    rigging::RiggingMonitorOutputs& o = ws->rigging_monitor[i];
    o = rigging::RiggingMonitorOutputs{};
    for (int e = 0; e < rigging::NumElements(rig); ++e) {
      const double t = ws->rigging[i].tension_N[e];
      const double t_static = rig.monitor.static_tension_N[e];
      o.tension_N[e] = t;
      o.slack[e] = !(t > 0.0);
      o.daf[e] = t_static > 0.0
                     ? std::max(state.cranes[i].rigging.monitor[e].max_tension_N, t) / t_static
                     : 0.0;
    }
    o.lead = rigging::CalcLeadAngles(ws->q_WB[i], ws->rigging[i].u_wire_W);
  }
}

HoistModeOutput ToOutput(crane_control::HoistMode mode) noexcept {
  switch (mode) {
    case crane_control::HoistMode::kAhc:
      return HoistModeOutput::kAhc;
    case crane_control::HoistMode::kConstantTension:
      return HoistModeOutput::kConstantTension;
    case crane_control::HoistMode::kMops:
      return HoistModeOutput::kMops;
    case crane_control::HoistMode::kOperator:
      break;
  }
  return HoistModeOutput::kOperator;
}

void FillOutputs(const Model& model, const State& state, const Workspace& ws,
                 Outputs* out) noexcept {
  out->step = state.step;
  out->time_s = static_cast<double>(state.step) * model.dt_s;
  out->num_vessels = Count(model.vessels.size(), kMaxVessels);
  out->num_cranes = Count(model.cranes.size(), kMaxCranes);
  out->num_payloads = Count(model.payloads.size(), kMaxPayloads);
  for (int k = 0; k < out->num_vessels; ++k) {
    const VesselState& vs = state.vessels[k];
    VesselOutputs& o = out->vessels[k];
    o.X_WV = vs.X_WV;
    o.rpy_WV = RollPitchYawFromQuat(vs.X_WV.q_AB);
    o.v_WV_W = vs.X_WV.q_AB * vs.V_WV_V.head<3>();
    o.w_WV_W = vs.X_WV.q_AB * vs.V_WV_V.tail<3>();
    o.wave_elevation_m = ws.surface_at_vessel[k].eta_m;
    o.dp_thrust = ws.dp_out[k].thrust;
    o.dp_saturated = ws.dp_out[k].any_saturated;
  }
  for (int i = 0; i < out->num_cranes; ++i) {
    const CraneState& cs = state.cranes[i];
    const CraneModel& crane = model.cranes[i];
    const rigging::RiggingModel& rig = crane.rigging;
    const rigging::RiggingLoads& loads = ws.rigging[i];
    const rigging::RiggingMonitorOutputs& mon = ws.rigging_monitor[i];
    CraneOutputs& o = out->cranes[i];
    o.slew_rad = cs.slew.position;
    o.slew_rate_radps = cs.slew.speed;
    o.luff_rad = cs.luff.position;
    o.luff_rate_radps = cs.luff.speed;
    o.jib_rad = cs.jib.position;
    o.jib_rate_radps = cs.jib.speed;
    o.travel_m = cs.travel.position;
    o.travel_rate_mps = cs.travel.speed;
    o.trolley_m = cs.trolley.position;
    o.trolley_rate_mps = cs.trolley.speed;
    const crane::CraneData& cd = ws.crane_data[i];
    if (crane.kind == CraneKind::kGantry) {
      // A portal's travel force is reported on its owner: the travel dofs of the trees of all
      // the trolleys on it are one joint, so their forces add (a second trolley reports 0).
      o.travel_force_N = 0.0;
      if (crane.portal_crane < 0) {
        for (int k = 0; k < out->num_cranes; ++k)
          if (k == i || model.cranes[k].portal_crane == i)
            o.travel_force_N += ws.crane_data[k].tau[kTravelDof];
      }
      o.trolley_force_N = cd.tau[kTrolleyDof];
    } else {
      o.slew_torque_Nm = cd.tau[kSlewDof];
      o.luff_torque_Nm = cd.tau[kLuffDof];
      o.jib_torque_Nm = crane.has_jib ? cd.tau[kJibDof] : 0.0;
    }
    const crane::Force base_C =
        crane::SpatialTransform::FromRigidTransform(crane.X_VC).ActInv(cd.wrench_on_base);
    o.base_force_C = base_C.linear;
    o.base_moment_C = base_C.angular;
    o.paid_out_m = cs.rigging.winch.paid_out_m;
    o.paid_out_rate_mps = cs.rigging.winch.speed_mps;
    o.tension_N = loads.tension_N[rigging::kWireElement];
    o.hook_load_N = loads.hook_load_N;
    o.max_tension_N =
        std::max(cs.rigging.monitor[rigging::kWireElement].max_tension_N, o.tension_N);
    o.static_load_N = rig.monitor.static_tension_N[rigging::kWireElement];
    o.daf = mon.daf[rigging::kWireElement];
    o.slack = mon.slack[rigging::kWireElement];
    o.num_slings = rig.has_hook ? rig.num_slings : 0;
    o.slack_events = 0;
    o.snap_events = 0;
    for (int e = 0; e < rigging::NumElements(rig); ++e) {
      o.slack_events += cs.rigging.monitor[e].slack_events;
      o.snap_events += cs.rigging.monitor[e].snap_events;
    }
    for (int s = 0; s < rigging::kMaxSlings; ++s) {
      const bool used = s < o.num_slings;
      o.sling_tension_N[s] = used ? mon.tension_N[rigging::SlingElement(s)] : 0.0;
      o.sling_slack[s] = used && mon.slack[rigging::SlingElement(s)];
    }
    o.offlead_rad = mon.lead.offlead_rad;
    o.sidelead_rad = mon.lead.sidelead_rad;
    o.brake_engaged = cs.rigging.winch.brake_engaged;
    o.brake_slipping = cs.rigging.winch.slipping;
    o.rendering = cs.rigging.winch.rendering || ws.hoist_control[i].aops_rendering;
    o.hoist_mode = ToOutput(ws.hoist_control[i].mode);
    o.ahc_at_stroke_limit = ws.hoist_control[i].ahc_at_stroke_limit;
    o.radius_m = ws.radius_m[i];
    o.swl_N = ws.lmi[i].swl_N;
    o.utilisation = ws.lmi[i].utilisation;
    o.lmi_alarm = ws.lmi[i].alarm;
    o.lmi_cutout = ws.lmi[i].cutout;
    o.p_WT = ws.X_WT[i].p_AB;
    o.p_WA = o.p_WT + loads.wire_length_m * loads.u_wire_W;
    o.command = ws.command[i];
  }
  for (int j = 0; j < out->num_payloads; ++j) {
    const PayloadState& ps = state.payloads[j];
    PayloadOutputs& o = out->payloads[j];
    o.X_WL = ps.X_WL;
    o.rpy_WL = RollPitchYawFromQuat(ps.X_WL.q_AB);
    o.v_WL_W = ps.v_WL_W;
    o.w_WL_W = ps.X_WL.q_AB * ps.w_WL_L;
    o.submerged_fraction = ws.splash[j].submerged_fraction;
    o.water_force_W = ws.splash[j].total_W.head<3>();
    o.slamming_force_N = ws.splash[j].slamming_force_N;
    o.contact_force_W = ws.contacts_applied
                            ? Vec3(ws.contact_result.wrench_W[PayloadContactBody(j)].head<3>())
                            : Vec3::Zero();
    o.in_contact = false;
  }
  const contact::ContactResult& cr = ws.contact_result;
  for (int p = 0; p < ws.contact_points.count; ++p) {
    const contact::PairDesc& pair = model.contacts.pairs[ws.contact_points.points[p].pair];
    for (int shape : {pair.shape_a, pair.shape_b}) {
      const int body = model.contacts.shapes[shape].body;
      const int j = body - PayloadContactBody(0);
      if (j >= 0 && j < out->num_payloads) out->payloads[j].in_contact = true;
    }
  }
  out->contacts.num_points = ws.contact_points.count;
  out->contacts.num_events = cr.num_events;
  for (int e = 0; e < cr.num_events; ++e)  // (the rest of the array is stale)
    out->contacts.events[e] = cr.events[e];
  out->contacts.events_dropped = cr.events_dropped;
}

}  // namespace

void Step(const Model& model, const Inputs& inputs, State* state, Outputs* outputs,
          Workspace* ws) noexcept {
  ApplyInputs(model, inputs, state, ws);  // 1
  Kinematics(model, *state, ws);          // 2
  Environment(model, *state, ws);         // 3
  Loads(model, *state, ws);               // 4
  Accelerations(model, *state, ws);       // 5
  Contacts(model, state, ws);             // 6
  Integrate(model, *ws, state);           // 7
  // 8: the monitors and the outputs describe the new state.
  Kinematics(model, *state, ws);
  Environment(model, *state, ws);
  RiggingLoads(model, *state, ws);
  Monitors(model, state, ws);
  FillOutputs(model, *state, *ws, outputs);
}

void CalcOutputs(const Model& model, const State& state, const Inputs& applied, Outputs* outputs,
                 Workspace* ws) noexcept {
  Kinematics(model, state, ws);
  Environment(model, state, ws);
  // The loads and accelerations of this state with the drives at constant speed (the drive
  // torques and base loads; nothing of it changes the state).
  const int nc = Count(model.cranes.size(), kMaxCranes);
  for (int i = 0; i < nc; ++i)
    ws->qdd[i].setZero(model.cranes[i].tree.num_dofs);
  Loads(model, state, ws);
  Accelerations(model, state, ws);
  MonitorReadings(model, state, ws);
  ws->command = applied.cranes;
  FillOutputs(model, state, *ws, outputs);
}

Workspace MakeWorkspace(const Model& model) {
  Workspace ws{};
  InitWaveWorkspace(model.sea, model.dt_s, &ws.waves);
  for (contact::ContactBody& b : ws.contact_bodies)
    b = contact::ContactBody{};
  // (Eigen's vectors are not zeroed by value-initialisation: the scratch starts at zero, so that
  // nothing of it, even read by mistake before it is written, depends on the heap.)
  ws.contact_result.dV_W.fill(Vec6::Zero());
  ws.contact_result.dX_W.fill(Vec6::Zero());
  ws.contact_result.wrench_W.fill(Vec6::Zero());
  ws.contact_result.impulse_W.fill(Vec3::Zero());
  ws.q_WB.fill(Quat::Identity());
  for (auto* a : {&ws.v_WT_W, &ws.force_L_W, &ws.torque_L_L, &ws.a_WL_W, &ws.alpha_WL_L})
    a->fill(Vec3::Zero());
  for (auto* a : {&ws.wrench_V, &ws.excitation_V, &ws.radiation_V, &ws.a_WV_V})
    a->fill(Vec6::Zero());
  ws.payload_mass_L.fill(Mat6::Zero());
  for (crane::CraneData& d : ws.crane_data)
    d.IA.fill(Mat6::Zero());
  if (!model.contacts.pairs.empty()) {
    std::string error;
    ws.collision_world = contact::CollisionWorld::Create(model.contacts, &error);
    // FinalizeModel validated the geometry: a failure here is a programming error.
    if (!ws.collision_world) std::abort();
  }
  return ws;
}

}  // namespace liftsim
