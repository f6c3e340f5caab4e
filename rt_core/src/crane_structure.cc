#include "liftsim/rt_core/crane_structure.h"

#include "liftsim/rt_core/crane/dynamics.h"

namespace liftsim {

std::string BuildCraneTree(CraneModel* crane) {
  const CraneStructure& s = crane->structure;
  crane::BoomCraneParams p;
  p.id = crane->id;
  p.X_VC = crane->X_VC;
  p.house = s.house;
  p.counterweight = s.counterweight;
  p.p_CF = crane->p_CF;
  p.boom = {crane->boom_length_m, s.boom_mass_kg, s.boom_width_m, s.boom_depth_m};
  p.has_jib = crane->has_jib;
  p.jib = {crane->jib_length_m, s.jib_mass_kg, s.jib_width_m, s.jib_depth_m};
  if (std::string e = crane::BuildBoomCrane(p, &crane->tree); !e.empty()) return e;
  crane->hoist_site = crane::FindSite(crane->tree, "hoist");
  return crane->hoist_site < 0 ? "the crane's tree has no hoist site" : "";
}

void CraneJointState(const CraneModel& crane, const CraneState& state, crane::JointVector* q,
                     crane::JointVector* qd) noexcept {
  const int n = crane.tree.num_dofs;
  q->resize(n);
  qd->resize(n);
  (*q)[kSlewDof] = state.slew.position;
  (*q)[kLuffDof] = state.luff.position;
  (*qd)[kSlewDof] = state.slew.speed;
  (*qd)[kLuffDof] = state.luff.speed;
  if (n > kJibDof) {
    (*q)[kJibDof] = state.jib.position;
    (*qd)[kJibDof] = state.jib.speed;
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
