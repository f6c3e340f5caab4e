// Cost of one simulation step: the shipped default scenario (a box OSV with linear hydrostatics,
// one crane, one payload on an elastic wire), a vessel from a hydrodynamic database in a
// 200-component sea (issue 3's linear vessel-step benchmark), the nonlinear box hull in the same
// sea, the full OSV lift and the two-body scenario.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "liftsim/rt_core/box_hull.h"
#include "liftsim/rt_core/model_contacts.h"
#include "liftsim/rt_core/rigging/rigging_builders.h"
#include "liftsim/rt_core/step.h"
#include "liftsim/rt_core/vessel/database_vessel.h"
#include "liftsim/rt_core/vessel/nonlinear_hydrostatics.h"
#include "liftsim/scenarios/hydro/database_loader.h"
#include "liftsim/scenarios/loader.h"

namespace {

liftsim::Model LoadScenario(const char* path) {
  const auto result = liftsim::scenarios::LoadScenarioFile(path);
  if (!result.ok()) {
    std::fprintf(stderr, "%s\n", liftsim::scenarios::FormatErrors(result.errors).c_str());
    std::abort();
  }
  return result.scenario->model;
}

liftsim::Model LoadDefault() {
  return LoadScenario(LIFTSIM_SCENARIO_DIR "/osv_lift_in_air.yaml");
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

// The supply vessel from its VERES database (107 radiation states, force RAOs), 5 % roll
// damping, in a short-crested JONSWAP sea (Hs 2.5 m, Tp 7 s, 10 directions of which 8 are kept)
// of `num_frequencies` frequencies, dt 1 ms.
liftsim::Model SupplyVesselInJonswap(int num_frequencies) {
  namespace hydro = liftsim::scenarios::hydro;
  auto loaded = hydro::LoadHydroDatabase(LIFTSIM_SCENARIO_DIR "/data/hydro/supply_osv/supply");
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().ToString().c_str());
    std::abort();
  }
  liftsim::DatabaseVesselSpec spec;
  spec.id = "supply";
  spec.hull = {82.8, 19.2, 6.0, 8.0};
  spec.database = std::make_shared<liftsim::HydroDatabase>(loaded->database);
  spec.radiation.rational.target_error = 0.005;
  spec.radiation.omega_max_radps = 2.0;
  spec.damping_ratio[3] = 0.05;
  liftsim::Model model;
  model.dt_s = 1e-3;
  model.sea = liftsim::MakeCalmSea({});
  liftsim::IrregularSea sea;
  sea.spectrum = liftsim::JonswapSpectrum(2.5, 7.0);
  sea.spreading = liftsim::Cos2sSpreading(3.1416, 10.0, 10);
  sea.num_frequencies = num_frequencies;
  sea.seed = 1;
  liftsim::VesselModel vessel;
  if (!liftsim::AddIrregularSea(sea, &model.sea).empty() ||
      !liftsim::MakeDatabaseVessel(spec, &vessel).empty()) {
    std::abort();
  }
  model.vessels.push_back(vessel);
  return model;
}

// The supply vessel (VERES database: radiation memory, A_inf, force RAOs on 37 headings) alone
// in a short-crested JONSWAP sea of about 200 components (25 frequencies x 10 directions, 8 of them
// kept), at 1 ms. part: 0 everything, 1 without the wave excitation, 2 without the radiation memory
// (the cost breakdown in docs/performance.md).
void BM_StepDatabaseVessel200Components(benchmark::State& bench) {
  const int part = static_cast<int>(bench.range(0));
  liftsim::Model model = SupplyVesselInJonswap(25);
  if (!liftsim::FinalizeModel(&model).empty()) std::abort();
  if (part == 1) model.vessels[0].excitation = liftsim::WaveExcitationModel{};
  if (part == 2) model.vessels[0].radiation = liftsim::RadiationModel{};
  liftsim::State state{};
  liftsim::Workspace ws = liftsim::MakeWorkspace(model);
  liftsim::Inputs inputs;
  liftsim::Outputs outputs;
  for (auto _ : bench) {
    liftsim::Step(model, inputs, &state, &outputs, &ws);
    benchmark::DoNotOptimize(outputs);
  }
  bench.counters["components"] = static_cast<double>(model.sea.components.size());
  bench.counters["radiation_states"] = model.vessels[0].radiation.num_states;
}
BENCHMARK(BM_StepDatabaseVessel200Components)->Arg(0)->Arg(1)->Arg(2);

// Issue 3's nonlinear vessel step: the 82.8 m box OSV without a database, its hydrostatics and
// Froude-Krylov from the pressure over the wetted hull mesh (the recommended 530-vertex box, 4 m
// pressure grid) under the 200-component short-crested JONSWAP sea of the database vessel's
// benchmark (Hs 2.5 m, Tp 7 s, 25 frequencies x 8 kept directions), 5 % roll damping, soft
// mooring, at 1 ms: the whole Step, waves and integration included.
void BM_StepNonlinearBoxVessel200Components(benchmark::State& bench) {
  liftsim::Model model;
  model.dt_s = 1e-3;
  model.sea = liftsim::MakeCalmSea({});
  liftsim::IrregularSea sea;
  sea.spectrum = liftsim::JonswapSpectrum(2.5, 7.0);
  sea.spreading = liftsim::Cos2sSpreading(3.1416, 10.0, 10);
  sea.num_frequencies = 25;
  sea.seed = 1;
  if (!liftsim::AddIrregularSea(sea, &model.sea).empty()) std::abort();
  liftsim::BoxVesselSpec s;
  s.id = "box";
  s.hull = {82.8, 19.2, 6.0, 8.0};
  s.p_VG = liftsim::Vec3(0.0, 0.0, 1.3);
  s.radii_of_gyration_m = liftsim::Vec3(6.72, 20.7, 20.7);
  s.damping_ratio[3] = 0.05;
  s.mooring_stiffness = liftsim::Vec3(5e4, 5e4, 5e8);
  liftsim::VesselModel vessel = liftsim::MakeBoxVessel(s, 1025.0, 9.80665);
  vessel.nonlinear_hydrostatics = liftsim::MakeBoxNonlinearHydrostatics(s.hull);
  model.vessels.push_back(vessel);
  if (const std::string e = liftsim::FinalizeModel(&model); !e.empty()) {
    std::fprintf(stderr, "%s\n", e.c_str());
    std::abort();
  }
  liftsim::State state = liftsim::MakeInitialState(model);
  liftsim::Workspace ws = liftsim::MakeWorkspace(model);
  liftsim::Inputs inputs;
  liftsim::Outputs outputs;
  for (auto _ : bench) {
    liftsim::Step(model, inputs, &state, &outputs, &ws);
    benchmark::DoNotOptimize(outputs);
  }
  bench.counters["components"] = static_cast<double>(model.sea.components.size());
}
BENCHMARK(BM_StepNonlinearBoxVessel200Components);

// Issue 4's full OSV lift: the supply vessel from its VERES database (radiation memory, force
// RAOs), about 100 wave components (13 frequencies x 8 directions of a JONSWAP Hs 2.5 m, Tp 7 s
// short-crested sea), a 30 m pedestal crane (its house, counterweight and boom as rigid bodies
// whose driven dynamics load the vessel) with a 2-fall hook block and four slings to a 25 t
// box, contacts (box vs the hull's deck and sides) at 1 ms. arg 0: the box hanging 15 m above
// the deck (the contact pair is far: only its bounding-box test runs); arg 1: the box resting
// on the deck, slings just taut (4 Bullet points solved every step).
void BM_StepFullOsvLift(benchmark::State& bench) {
  const bool resting = bench.range(0) == 1;
  liftsim::Model model = SupplyVesselInJonswap(13);  // 8 of 10 directions kept: 104
  liftsim::CraneModel crane;
  crane.id = "main";
  crane.vessel_index = 0;
  crane.X_VC.p_AB = liftsim::Vec3(-5.0, -4.0, 2.0);
  crane.p_CF = liftsim::Vec3(1.5, 0.0, 4.0);
  crane.boom_length_m = 30.0;
  crane.slew = {0.1, 0.1, 0.0, 0.0, false};
  crane.luff = {0.05, 0.05, 0.1, 1.5, true};
  crane.structure.house = {30e3, liftsim::Vec3(8.0, 6.0, 5.0), liftsim::Vec3(-1.0, 0.0, 2.5)};
  crane.structure.counterweight = {20e3, liftsim::Vec3(2.0, 5.0, 3.0),
                                   liftsim::Vec3(-5.0, 0.0, 2.0)};
  crane.structure.boom_mass_kg = 20e3;
  crane.structure.boom_width_m = 2.0;
  crane.structure.boom_depth_m = 2.5;
  const liftsim::Vec3 size(4.0, 4.0, 2.0);
  crane.rigging = liftsim::rigging::MakeFourSlingRigging(
      liftsim::rigging::MakeWinch(0.5, 0.5, 2.0, 200.0), 2.6e8, 0.02 * 2.6e8, 2, 2000.0, size, 6.0,
      5e7, 0.02 * 5e7);
  crane.payload_index = 0;
  model.cranes.push_back(crane);
  model.payloads.push_back(liftsim::MakeBoxPayload("box", size, 25e3));
  const double kPi = 3.14159265358979323846;
  // Slewed aft over the deck: the tip at x = -21.5 m, y = -4 m.
  model.initial.cranes.push_back({kPi, kPi / 3.0, resting ? 0.0 : 10.0});
  if (resting) {
    model.initial.payloads.push_back(
        {true, 0, {liftsim::Quat::Identity(), liftsim::Vec3(-21.5, -4.0, 3.0)}});
  }
  model.contacts = liftsim::MakeModelContacts(model, {0.2, 0.3});
  if (const std::string e = liftsim::FinalizeModel(&model); !e.empty()) {
    std::fprintf(stderr, "%s\n", e.c_str());
    std::abort();
  }
  liftsim::State state = liftsim::MakeInitialState(model);
  liftsim::Workspace ws = liftsim::MakeWorkspace(model);
  liftsim::Inputs inputs;
  liftsim::Outputs outputs;
  for (int i = 0; i < 2000; ++i)  // past the start (first contacts, Bullet's manifolds)
    liftsim::Step(model, inputs, &state, &outputs, &ws);
  for (auto _ : bench) {
    liftsim::Step(model, inputs, &state, &outputs, &ws);
    benchmark::DoNotOptimize(outputs);
  }
  bench.counters["components"] = static_cast<double>(model.sea.components.size());
  bench.counters["radiation_states"] = model.vessels[0].radiation.num_states;
  bench.counters["contact_points"] = outputs.contacts.num_points;
}
BENCHMARK(BM_StepFullOsvLift)->Arg(0)->Arg(1);

// scenarios/osv_barge_alongside.yaml: two database vessels (VERES OSV, WAMIT barge), 100 wave
// components, a crane with its payload.
void BM_StepOsvBargeAlongside(benchmark::State& bench) {
  const liftsim::Model model = LoadScenario(LIFTSIM_SCENARIO_DIR "/osv_barge_alongside.yaml");
  liftsim::State state = liftsim::MakeInitialState(model);
  liftsim::Workspace ws = liftsim::MakeWorkspace(model);
  liftsim::Inputs inputs;
  liftsim::Outputs outputs;
  for (auto _ : bench) {
    liftsim::Step(model, inputs, &state, &outputs, &ws);
    benchmark::DoNotOptimize(outputs);
  }
}
BENCHMARK(BM_StepOsvBargeAlongside);

}  // namespace
