#pragma once
// A finalised model with its state, workspace and I/O, stepped through rt_core's Step: the
// harness of the validation tests that run the whole step.

#include <gtest/gtest.h>

#include "liftsim/rt_core/step.h"

namespace liftsim::validation {

struct StepSim {
  explicit StepSim(Model m) : model(std::move(m)) {
    EXPECT_EQ(FinalizeModel(&model), "");
    state = MakeInitialState(model);
    ws = MakeWorkspace(model);
  }
  void StepOnce() { Step(model, inputs, &state, &out, &ws); }
  void Run(int steps) {
    for (int i = 0; i < steps; ++i)
      StepOnce();
  }
  double time() const { return out.time_s; }
  Model model;
  State state;
  Inputs inputs;
  Outputs out;
  Workspace ws;
};

}  // namespace liftsim::validation
