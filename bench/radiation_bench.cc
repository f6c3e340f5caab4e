// One real-time update of a 6-DOF radiation state-space model (RadiationForce + AdvanceRadiation,
// first-order hold, dt = 1 ms) with the state counts of the ITI barge fits (48 states at the 3 %
// default target, 81 at the 1 % target used in validation) and 30 states as barge.ss.

#include <benchmark/benchmark.h>

#include <cmath>

#include "liftsim/rt_core/radiation/radiation_model.h"

namespace {

// The barge's pair layout (11, 15, 51, 22, 24, 42, 33, 44, 55, 66), `states` spread over it in
// complex pairs (one real pole when odd).
liftsim::RadiationModel MakeModel(int states) {
  const int pairs[10][2] = {{0, 0}, {0, 4}, {4, 0}, {1, 1}, {1, 3},
                            {3, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}};
  liftsim::RadiationSystem sys;
  for (const auto& p : pairs)
    sys.pairs.push_back({p[0], p[1], {}});
  for (int s = 0, k = 0; s < states; ++k) {
    liftsim::RationalModel& m = sys.pairs[k % 10].k;
    const double w = 0.3 + 0.1 * k;
    if (states - s == 1) {
      m.terms.push_back({-w, 0.0, 1e5, 0.0});
      s += 1;
    } else {
      m.terms.push_back({-0.3 * w, w, 1e5, -2e4});
      s += 2;
    }
  }
  liftsim::RadiationModel model;
  liftsim::DiscretiseRadiation(sys, 1e-3, liftsim::RadiationHold::kFirstOrder, &model);
  return model;
}

void BM_RadiationUpdate(benchmark::State& bench) {
  const liftsim::RadiationModel model = MakeModel(static_cast<int>(bench.range(0)));
  liftsim::RadiationState state;
  liftsim::Vec6 nu_begin = liftsim::Vec6::Zero();
  std::int64_t i = 0;
  for (auto _ : bench) {
    liftsim::Vec6 nu_end;
    const double t = 1e-3 * static_cast<double>(++i);
    nu_end << 0.1 * std::sin(t), 0.0, 0.2 * std::cos(t), 0.01, 0.02 * std::sin(t), 0.0;
    const liftsim::Vec6 force = liftsim::RadiationForce(model, state);
    benchmark::DoNotOptimize(force);
    liftsim::AdvanceRadiation(model, nu_begin, nu_end, &state);
    nu_begin = nu_end;
    benchmark::ClobberMemory();
  }
  bench.counters["states"] = model.num_states;
}
BENCHMARK(BM_RadiationUpdate)->Arg(30)->Arg(48)->Arg(81)->Arg(192);

}  // namespace
