#pragma once
// A CraneModel's rigid-body structure as a kinematic tree (crane/kinematic_tree.h), for the
// recursive dynamics of the step: the drives' torques and the crane's reaction on its vessel.
// The tree's dofs are the crane's drives, in the order slew, luff, jib; its base frame is the
// crane's base (V for a crane on a vessel, W for a fixed one).

#include <string>

#include "liftsim/rt_core/crane/crane_data.h"
#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/state.h"

namespace liftsim {

// Dof indices of the crane's drives in its tree.
inline constexpr int kSlewDof = 0;
inline constexpr int kLuffDof = 1;
inline constexpr int kJibDof = 2;

// Build time (FinalizeModel): crane->tree and crane->hoist_site from the crane's geometry
// (X_VC, p_CF, boom and jib lengths) and its structure (masses, sections). Empty on success,
// else what is wrong.
std::string BuildCraneTree(CraneModel* crane);

// The crane's joint positions and speeds in the tree's dof order.
void CraneJointState(const CraneModel& crane, const CraneState& state, crane::JointVector* q,
                     crane::JointVector* qd) noexcept;

// The whole crane as one rigid body in its base frame, in this configuration:
//   I_C = sum_i X_VB,i I_i (each body's inertia expressed in the base frame, summed).
crane::SpatialInertia CraneCompositeInertia(const CraneModel& crane, const CraneState& state,
                                            crane::CraneData* scratch) noexcept;

}  // namespace liftsim
