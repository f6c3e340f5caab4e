// Cost of one simulation step of the shipped default scenario (a box OSV with linear
// hydrostatics, one crane, one payload on an elastic wire).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "liftsim/rt_core/step.h"
#include "liftsim/scenarios/loader.h"

namespace {

liftsim::Model LoadDefault() {
  const auto result =
      liftsim::scenarios::LoadScenarioFile(LIFTSIM_SCENARIO_DIR "/osv_lift_in_air.yaml");
  if (!result.ok()) {
    std::fprintf(stderr, "%s\n", liftsim::scenarios::FormatErrors(result.errors).c_str());
    std::abort();
  }
  return result.scenario->model;
}

void BM_StepDefaultScenario(benchmark::State& bench) {
  const liftsim::Model model = LoadDefault();
  liftsim::State state = liftsim::MakeInitialState(model);
  liftsim::Workspace ws = liftsim::MakeWorkspace(model);
  liftsim::Inputs inputs;
  liftsim::Outputs outputs;
  std::int64_t i = 0;
  for (auto _ : bench) {
    inputs.cranes[0].slew = std::sin(1e-3 * static_cast<double>(i++));
    liftsim::Step(model, inputs, &state, &outputs, &ws);
    benchmark::DoNotOptimize(outputs);
  }
}
BENCHMARK(BM_StepDefaultScenario);

}  // namespace
