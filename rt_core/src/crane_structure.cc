#include "liftsim/rt_core/crane_structure.h"

#include <utility>

#include "liftsim/rt_core/crane/dynamics.h"

namespace liftsim {

namespace {

crane::GantryCraneParams GantryParams(const CraneModel& crane) {
  const GantryGeometry& g = crane.gantry;
  crane::GantryCraneParams p;
  p.id = crane.id;
  p.X_VC = crane.X_VC;
  p.span_m = g.span_m;
  p.height_m = g.height_m;
  p.girder_mass_kg = g.girder_mass_kg;
  p.girder_width_m = g.girder_width_m;
  p.girder_depth_m = g.girder_depth_m;
  p.leg_mass_kg = g.leg_mass_kg;
  p.leg_width_m = g.leg_width_m;
  p.trolley.p_rail_m = Vec3(0.0, 0.0, g.height_m);
  p.trolley.body = g.trolley;
  p.trolley.p_hoist_m = g.p_hoist_m;
  return p;
}

crane::BoomCraneParams BoomParams(const CraneModel& crane) {
  const CraneStructure& s = crane.structure;
  crane::BoomCraneParams p;
  p.id = crane.id;
  p.X_VC = crane.X_VC;
  p.house = s.house;
  p.counterweight = s.counterweight;
  p.p_CF = crane.p_CF;
  p.boom = {crane.boom_length_m, s.boom_mass_kg, s.boom_width_m, s.boom_depth_m};
  p.has_jib = crane.has_jib;
  p.jib = {crane.jib_length_m, s.jib_mass_kg, s.jib_width_m, s.jib_depth_m};
  return p;
}

}  // namespace

std::string BuildCraneTree(CraneModel* crane) {
  const std::string e = crane->kind == CraneKind::kGantry
                            ? crane::BuildGantryCrane(GantryParams(*crane), &crane->tree)
                            : crane::BuildBoomCrane(BoomParams(*crane), &crane->tree);
  if (!e.empty()) return e;
  crane->hoist_site = crane::FindSite(crane->tree, "hoist");
  return crane->hoist_site < 0 ? "the crane's tree has no hoist site" : "";
}

const DriveLimits& CraneDriveLimits(const CraneModel& crane, int dof) noexcept {
  if (crane.kind == CraneKind::kGantry) return dof == kTravelDof ? crane.travel : crane.trolley;
  return dof == kSlewDof ? crane.slew : dof == kLuffDof ? crane.luff : crane.jib;
}

const DriveState& CraneDrive(const CraneModel& crane, const CraneState& state, int dof) noexcept {
  if (crane.kind == CraneKind::kGantry) return dof == kTravelDof ? state.travel : state.trolley;
  return dof == kSlewDof ? state.slew : dof == kLuffDof ? state.luff : state.jib;
}

DriveState& CraneDrive(const CraneModel& crane, CraneState* state, int dof) noexcept {
  return const_cast<DriveState&>(CraneDrive(crane, std::as_const(*state), dof));
}

double CraneDriveCommand(const CraneModel& crane, const CraneCommand& command, int dof) noexcept {
  if (crane.kind == CraneKind::kGantry) return dof == kTravelDof ? command.travel : command.trolley;
  return dof == kSlewDof ? command.slew : dof == kLuffDof ? command.luff : command.jib;
}

CraneState InitialCraneState(const InitialConditions::Crane& initial) noexcept {
  CraneState cs;
  cs.slew.position = initial.slew_rad;
  cs.luff.position = initial.luff_rad;
  cs.jib.position = initial.jib_rad;
  cs.travel.position = initial.travel_m;
  cs.trolley.position = initial.trolley_m;
  cs.rigging.winch.paid_out_m = initial.paid_out_m;
  return cs;
}

void CraneJointState(const CraneModel& crane, const CraneState& state, crane::JointVector* q,
                     crane::JointVector* qd) noexcept {
  const int n = crane.tree.num_dofs;
  q->resize(n);
  qd->resize(n);
  for (int dof = 0; dof < n; ++dof) {
    const DriveState& d = CraneDrive(crane, state, dof);
    (*q)[dof] = d.position;
    (*qd)[dof] = d.speed;
  }
}

crane::SpatialInertia CraneCompositeInertia(const CraneModel& crane, const CraneState& state,
                                            crane::CraneData* scratch) noexcept {
  crane::JointVector q, qd;
  CraneJointState(crane, state, &q, &qd);
  crane::ForwardKinematics(crane.tree, q, scratch);
  crane::SpatialInertia total;
  for (int i = 0; i < crane.tree.num_bodies; ++i)
    total = total + scratch->X_VB[i].Act(crane.tree.bodies[i].inertia);
  return total;
}

}  // namespace liftsim
