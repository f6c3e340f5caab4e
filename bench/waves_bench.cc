// Per-step cost of the sea-state kinematics (rt_core/waves): advancing the phasor cache and
// evaluating elevation + velocity + acceleration (+ dynamic pressure) at 1 and 8 points, for a
// short-crested JONSWAP sea of 200 components (the vessel-step benchmarks use 200) and of
// 500 (near the 512 capacity), in 80 m of water.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "liftsim/rt_core/waves/sea_state.h"
#include "liftsim/rt_core/waves/wave_field.h"

namespace {

using liftsim::Vec3;

liftsim::SeaState MakeSea(int components) {
  liftsim::SeaEnvironment env;
  env.water_depth_m = 80.0;
  liftsim::SeaState sea = liftsim::MakeCalmSea(env);
  liftsim::IrregularSea spec;
  spec.spectrum = liftsim::JonswapSpectrum(2.5, 7.0);
  spec.spreading = liftsim::Cos2sSpreading(0.5, 8.0, components / 100);
  spec.spreading.half_width_rad = 1.5;
  spec.num_frequencies = 100;
  spec.seed = 1;
  const std::string err = liftsim::AddIrregularSea(spec, &sea);
  if (!err.empty() || static_cast<int>(sea.components.size()) != components) {
    std::fprintf(stderr, "sea state: %s (%zu components)\n", err.c_str(), sea.components.size());
    std::abort();
  }
  return sea;
}

std::unique_ptr<liftsim::WaveWorkspace> MakeWorkspace(int components) {
  auto ws = std::make_unique<liftsim::WaveWorkspace>();
  liftsim::InitWaveWorkspace(MakeSea(components), 1e-3, ws.get());
  return ws;
}

// Points on a payload / hull near the surface (some in crests above z = 0).
const std::array<Vec3, 8> kPoints = {
    Vec3(0.0, 0.0, -1.0), Vec3(6.0, 0.0, -1.0), Vec3(0.0, 6.0, -1.0), Vec3(6.0, 6.0, -1.0),
    Vec3(0.0, 0.0, -7.0), Vec3(6.0, 0.0, -7.0), Vec3(0.0, 6.0, -7.0), Vec3(6.0, 6.0, 0.5)};

// Steady state of the real-time loop: one rotation per step, a direct sincos every 256th.
void BM_WavesAdvance(benchmark::State& bench) {
  auto ws = MakeWorkspace(static_cast<int>(bench.range(0)));
  std::int64_t n = 0;
  for (auto _ : bench) {
    liftsim::AdvanceWaves(n++, ws.get());
    benchmark::DoNotOptimize(ws->cos_a[0]);
  }
}
BENCHMARK(BM_WavesAdvance)->Arg(200)->Arg(500);

// The anchor steps alone: direct sincos of omega t + phi for every component.
void BM_WavesAdvanceAnchor(benchmark::State& bench) {
  auto ws = MakeWorkspace(static_cast<int>(bench.range(0)));
  std::int64_t n = 0;
  for (auto _ : bench) {
    n += liftsim::kWaveAnchorSteps;
    liftsim::AdvanceWaves(n, ws.get());
    benchmark::DoNotOptimize(ws->cos_a[0]);
  }
}
BENCHMARK(BM_WavesAdvanceAnchor)->Arg(200)->Arg(500);

// Worst case after a jump (restart or rewind): anchor + 255 rotations.
void BM_WavesAdvanceJump(benchmark::State& bench) {
  auto ws = MakeWorkspace(static_cast<int>(bench.range(0)));
  std::int64_t n = liftsim::kWaveAnchorSteps - 1;
  for (auto _ : bench) {
    n += 2 * liftsim::kWaveAnchorSteps;
    liftsim::AdvanceWaves(n, ws.get());
    benchmark::DoNotOptimize(ws->cos_a[0]);
  }
}
BENCHMARK(BM_WavesAdvanceJump)->Arg(200)->Arg(500);

void BM_WavesElevation1(benchmark::State& bench) {
  auto ws = MakeWorkspace(static_cast<int>(bench.range(0)));
  liftsim::AdvanceWaves(12345, ws.get());
  for (auto _ : bench) {
    benchmark::DoNotOptimize(liftsim::WaveSurfaceAt(*ws, 3.0, 4.0));
  }
}
BENCHMARK(BM_WavesElevation1)->Arg(200)->Arg(500);

void BM_WavesKinematics1(benchmark::State& bench) {
  auto ws = MakeWorkspace(static_cast<int>(bench.range(0)));
  liftsim::AdvanceWaves(12345, ws.get());
  for (auto _ : bench) {
    benchmark::DoNotOptimize(liftsim::WaveKinematicsAt(*ws, kPoints[0]));
  }
}
BENCHMARK(BM_WavesKinematics1)->Arg(200)->Arg(500);

void BM_WavesKinematics8(benchmark::State& bench) {
  auto ws = MakeWorkspace(static_cast<int>(bench.range(0)));
  liftsim::AdvanceWaves(12345, ws.get());
  std::array<liftsim::WaveKinematics, 8> out;
  for (auto _ : bench) {
    liftsim::WaveKinematicsAt(*ws, kPoints, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_WavesKinematics8)->Arg(200)->Arg(500);

// The same with the baseline (SSE2) build of the kernels, as on a CPU without AVX2.
void BM_WavesKinematics8Baseline(benchmark::State& bench) {
  auto ws = MakeWorkspace(static_cast<int>(bench.range(0)));
  ws->use_avx2 = false;
  liftsim::AdvanceWaves(12345, ws.get());
  std::array<liftsim::WaveKinematics, 8> out;
  for (auto _ : bench) {
    liftsim::WaveKinematicsAt(*ws, kPoints, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_WavesKinematics8Baseline)->Arg(200)->Arg(500);

// One real-time step's worth: advance, then kinematics at 8 points.
void BM_WavesStepAdvancePlus8Points(benchmark::State& bench) {
  auto ws = MakeWorkspace(static_cast<int>(bench.range(0)));
  std::array<liftsim::WaveKinematics, 8> out;
  std::int64_t n = 0;
  for (auto _ : bench) {
    liftsim::AdvanceWaves(n++, ws.get());
    liftsim::WaveKinematicsAt(*ws, kPoints, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_WavesStepAdvancePlus8Points)->Arg(200)->Arg(500);

}  // namespace
