#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "liftsim/rt_core/crane_structure.h"
#include "liftsim/rt_core/hanging_statics.h"
#include "liftsim/rt_core/rigging/monitors.h"
#include "liftsim/rt_core/rigging/rigging_loads.h"
#include "liftsim/rt_core/step.h"

namespace liftsim {
namespace {

bool Resting(const Model& model, int j) {
  return j >= 0 && j < static_cast<int>(model.initial.payloads.size()) &&
         model.initial.payloads[j].resting;
}

// The static loads on vessel k as a wrench about V's origin, expressed in W: the rigging's pull
// on its cranes' boom tips, and the weight of the payloads resting on it less what their rigging
// carries. The loads act at the tips and CoGs as they are at this attitude, exactly as the
// dynamics see them (a hung load raises the effective KG).
Vec6 StaticLoadWrench_W(const Model& model, int k, const Workspace& ws, const State& state) {
  Vec6 w = Vec6::Zero();
  const Vec3& p_WV = state.vessels[k].X_WV.p_AB;
  auto add = [&](const Vec3& f_W, const Vec3& p_W) {
    w.head<3>() += f_W;
    w.tail<3>() += (p_W - p_WV).cross(f_W);
  };
  for (std::size_t i = 0; i < model.cranes.size(); ++i) {
    if (model.cranes[i].vessel_index == k) add(ws.rigging[i].f_tip_W, ws.X_WT[i].p_AB);
  }
  for (std::size_t j = 0; j < model.payloads.size(); ++j) {
    if (!Resting(model, static_cast<int>(j)) || model.initial.payloads[j].vessel_index != k) {
      continue;
    }
    Vec3 f = Vec3(0.0, 0.0, -model.payloads[j].mass_kg * model.gravity_mps2);
    for (std::size_t i = 0; i < model.cranes.size(); ++i) {
      if (model.cranes[i].payload_index == static_cast<int>(j)) f += ws.rigging[i].f_payload_W;
    }
    add(f, state.payloads[j].X_WL.p_AB);
  }
  return w;
}

// Resting payloads at their given poses; the hooks of their cranes above them, and a paid-out
// length <= 0 made "just taut".
void PlaceRestingPayloads(const Model& model, const Workspace& ws, State* state) {
  for (std::size_t j = 0; j < model.payloads.size(); ++j) {
    if (!Resting(model, static_cast<int>(j))) continue;
    const InitialConditions::Payload& init = model.initial.payloads[j];
    PayloadState& ps = state->payloads[j];
    ps.X_WL =
        init.vessel_index >= 0 ? state->vessels[init.vessel_index].X_WV * init.X_PL : init.X_PL;
    ps.v_WL_W.setZero();
    ps.w_WL_L.setZero();
  }
  for (std::size_t i = 0; i < model.cranes.size(); ++i) {
    const CraneModel& crane = model.cranes[i];
    if (!Resting(model, crane.payload_index)) continue;
    const rigging::RiggingModel& rig = crane.rigging;
    const PayloadState& ps = state->payloads[crane.payload_index];
    const Vec3 p_W_end =
        rig.has_hook ? HookAboveRestingPayload(rig, ps.X_WL, ws.X_WT[i].p_AB) : ps.X_WL * rig.p_LA;
    CraneState& cs = state->cranes[i];
    if (rig.has_hook) cs.rigging.hook = {p_W_end, Vec3::Zero()};
    if (model.initial.cranes[i].paid_out_m <= 0.0) {
      cs.rigging.winch.paid_out_m =
          JustTautPaidOut(rig, ws.X_WT[i].p_AB, p_W_end, model.gravity_mps2);
    }
  }
}

}  // namespace

// Two coupled statics problems, solved in turns until neither changes:
//  - each vessel heaves, heels and trims until C [z roll pitch] balances the static loads on it
//    (StaticLoadWrench_W): a fixed-point iteration, as the tips and the load directions move
//    with the attitude; it contracts by about W z_tip / C44 per pass (well below 1 for a stable
//    vessel);
//  - hooks and hanging payloads at rest under the boom tips (SolveHangingStatics), resting
//    payloads at their poses on the decks.
State MakeInitialState(const Model& model) {
  State state;
  for (std::size_t i = 0; i < model.cranes.size(); ++i) {
    state.cranes[i] = InitialCraneState(model.initial.cranes[i]);
  }
  for (std::size_t k = 0; k < model.vessels.size(); ++k)
    state.vessels[k].X_WV = StationPose(model.vessels[k]);
  std::array<bool, kMaxPayloads> hanging{};
  for (std::size_t j = 0; j < model.payloads.size() && j < hanging.size(); ++j)
    hanging[j] = !Resting(model, static_cast<int>(j));
  Workspace ws = MakeWorkspace(model);
  Outputs scratch;
  const Inputs neutral;
  for (int pass = 0; pass < 200; ++pass) {
    CalcOutputs(model, state, neutral, &scratch, &ws);
    PlaceRestingPayloads(model, ws, &state);
    std::array<Vec3, kMaxCranes> p_WT{};
    for (std::size_t i = 0; i < model.cranes.size(); ++i)
      p_WT[i] = ws.X_WT[i].p_AB;
    SolveHangingStatics(model, p_WT, hanging, &state);
    CalcOutputs(model, state, neutral, &scratch, &ws);
    double change = 0.0;
    for (std::size_t k = 0; k < model.vessels.size(); ++k) {
      const VesselModel& vessel = model.vessels[k];
      const Vec6 load = StaticLoadWrench_W(model, static_cast<int>(k), ws, state);
      // The moments in the station's yaw-aligned frame H (RestoringWrench's).
      const double yaw = vessel.yaw_station_rad;
      const Vec3 m_H = Eigen::AngleAxisd(-yaw, Vec3::UnitZ()) * Vec3(load.tail<3>());
      const Eigen::Matrix3d c = vessel.restoring.block<3, 3>(2, 2);
      const Eigen::Vector3d rhs(load(2), m_H.x(), m_H.y());
      const Eigen::Vector3d zrp = c.fullPivLu().solve(rhs);
      const RollPitchYaw rpy{zrp(1), zrp(2), yaw};
      const RigidTransform X_WV{QuatFromRollPitchYaw(rpy),
                                Vec3(vessel.p_WV_station.x(), vessel.p_WV_station.y(), zrp(0))};
      change = std::max({change, (X_WV.p_AB - state.vessels[k].X_WV.p_AB).norm(),
                         X_WV.q_AB.angularDistance(state.vessels[k].X_WV.q_AB)});
      state.vessels[k].X_WV = X_WV;
    }
    if (change < 1e-13) break;
  }
  CalcOutputs(model, state, neutral, &scratch, &ws);
  PlaceRestingPayloads(model, ws, &state);
  CalcOutputs(model, state, neutral, &scratch, &ws);
  for (std::size_t i = 0; i < model.cranes.size(); ++i) {
    rigging::RiggingState& rs = state.cranes[i].rigging;
    rigging::InitRiggingMonitors(model.cranes[i].rigging, ws.rigging[i], &rs);
    for (int e = 0; e < rigging::kNumElements; ++e)
      rs.monitor[e].max_tension_N = ws.rigging[i].tension_N[e];
  }
  return state;
}

}  // namespace liftsim
