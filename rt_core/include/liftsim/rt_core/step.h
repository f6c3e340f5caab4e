#pragma once
// One fixed step of the simulation, as named stages (DESIGN.md "One step, in order"):
//   1 ApplyInputs  2 Kinematics  3 Environment  4 Loads  5 Accelerations  6 Contacts
//   7 Integrate    8 Monitors
// Deterministic, no allocation, no I/O, no exceptions, no clock. Bit-identical results for the
// same build, model, initial state and inputs.

#include "liftsim/rt_core/inputs.h"
#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/outputs.h"
#include "liftsim/rt_core/state.h"
#include "liftsim/rt_core/workspace.h"

namespace liftsim {

// Advances *state by one step of model.dt_s under `inputs`, and fills *outputs for the new state.
void Step(const Model& model, const Inputs& inputs, State* state, Outputs* outputs,
          Workspace* workspace) noexcept;

// Fills *outputs from *state without advancing it (the step's last stage, usable on its own, e.g.
// for the initial state). `applied` is the command that the drives follow.
void CalcOutputs(const Model& model, const State& state, const Inputs& applied, Outputs* outputs,
                 Workspace* workspace) noexcept;

// The initial state of a finalised model: cranes at their initial joint values, payloads hanging
// at rest in static equilibrium below the boom tip, vessels in static equilibrium under the hung
// loads (linear hydrostatics).
State MakeInitialState(const Model& model);

}  // namespace liftsim
