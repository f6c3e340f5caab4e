#pragma once
// A CraneModel's rigid-body structure as a kinematic tree (crane/kinematic_tree.h), for the
// recursive dynamics of the step: the drives' torques and the crane's reaction on its vessel.
// The tree's dofs are the crane's drives, in the order slew, luff, jib (or travel, trolley); its
// base frame is the crane's base (V for a crane on a vessel, W for a fixed one).

#include <string>

#include "liftsim/rt_core/crane/crane_data.h"
#include "liftsim/rt_core/inputs.h"
#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/state.h"

namespace liftsim {

// Dof indices of the crane's drives in its tree: a boom crane's slew, luff and jib, a gantry
// crane's travel and trolley.
inline constexpr int kSlewDof = 0;
inline constexpr int kLuffDof = 1;
inline constexpr int kJibDof = 2;
inline constexpr int kTravelDof = 0;
inline constexpr int kTrolleyDof = 1;

// Build time (FinalizeModel): crane->tree and crane->hoist_site from the crane's geometry
// (X_VC, p_CF, boom and jib lengths, or the gantry's) and its structure (masses, sections).
// Empty on success, else what is wrong.
std::string BuildCraneTree(CraneModel* crane);

// The crane's drives by tree dof (0 <= dof < crane.tree.num_dofs): their limits, states and the
// operator's command for each (slew, luff, jib; or travel, trolley).
const DriveLimits& CraneDriveLimits(const CraneModel& crane, int dof) noexcept;
DriveState& CraneDrive(const CraneModel& crane, CraneState* state, int dof) noexcept;
const DriveState& CraneDrive(const CraneModel& crane, const CraneState& state, int dof) noexcept;
double CraneDriveCommand(const CraneModel& crane, const CraneCommand& command, int dof) noexcept;
// Whether the drive of this dof is another crane's: a second trolley's travel rides its owner's
// portal (CraneModel::portal_crane), whose drive state the step copies.
inline bool DriveIsTheOwnersPortal(const CraneModel& crane, int dof) noexcept {
  return dof == kTravelDof && crane.portal_crane >= 0;
}

// The initial drive positions and paid-out length the scenario gives (the rest of the crane's
// state starts at zero).
CraneState InitialCraneState(const InitialConditions::Crane& initial) noexcept;

// The crane's joint positions and speeds in the tree's dof order.
void CraneJointState(const CraneModel& crane, const CraneState& state, crane::JointVector* q,
                     crane::JointVector* qd) noexcept;

// The whole crane as one rigid body in its base frame, in this configuration:
//   I_C = sum_i X_VB,i I_i (each body's inertia expressed in the base frame, summed).
crane::SpatialInertia CraneCompositeInertia(const CraneModel& crane, const CraneState& state,
                                            crane::CraneData* scratch) noexcept;

}  // namespace liftsim
