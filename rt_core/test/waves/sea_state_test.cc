#include "liftsim/rt_core/waves/sea_state.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "liftsim/rt_core/waves/det_math.h"
#include "liftsim/rt_core/waves/dispersion.h"

namespace liftsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

IrregularSea Jonswap200(std::uint64_t seed) {
  IrregularSea spec;
  spec.spectrum = JonswapSpectrum(2.5, 7.0);
  spec.spreading = LongCrested(0.25);
  spec.num_frequencies = 200;
  spec.seed = seed;
  return spec;
}

TEST(SeaState, RegularWaveIsOneAiryComponent) {
  SeaEnvironment env;
  env.water_depth_m = 30.0;
  SeaState sea = MakeCalmSea(env);
  ASSERT_EQ(AddRegularWave({2.0, 9.0, 0.5 * kPi, 0.3}, &sea), "");
  ASSERT_EQ(sea.components.size(), 1u);
  const WaveComponent& c = sea.components[0];
  EXPECT_EQ(c.amplitude_m, 1.0);
  EXPECT_EQ(c.omega_radps, kTwoPi / 9.0);
  EXPECT_EQ(c.k_radpm, WaveNumber(kTwoPi / 9.0, 30.0, env.gravity_mps2));
  EXPECT_NEAR(c.cos_beta, 0.0, 1e-16);
  EXPECT_EQ(c.sin_beta, 1.0);
  EXPECT_EQ(c.phase_rad, 0.3);
  EXPECT_EQ(ValidateSeaState(sea), "");
  EXPECT_NE(AddRegularWave({1.0, 0.0, 0.0, 0.0}, &sea).find("period"), std::string::npos);
  EXPECT_EQ(sea.components.size(), 1u);
}

TEST(SeaState, IrregularSeaCarriesTheSpectrumsVarianceExactly) {
  SeaState sea = MakeCalmSea({});
  const IrregularSea spec = Jonswap200(11);
  ASSERT_EQ(AddIrregularSea(spec, &sea), "");
  ASSERT_EQ(sea.components.size(), 200u);
  EXPECT_EQ(ValidateSeaState(sea), "");
  const FrequencyRange r = DefaultFrequencyRange(spec.spectrum);
  const double m0 = SpectralMoment(spec.spectrum, 0, r.lo_radps, r.hi_radps);
  EXPECT_NEAR(SeaStateMoment(sea, 0), m0, 1e-6 * m0);
  // Frequencies ascending bin by bin, all inside the range; balanced bins are at most
  // 2 (hi - lo) / N wide and carry at most 2 m0 / N.
  double prev = 0.0;
  for (const WaveComponent& c : sea.components) {
    EXPECT_LE(0.5 * c.amplitude_m * c.amplitude_m, 2.0 * m0 / 200 * (1 + 1e-12));
    EXPECT_GT(c.omega_radps, prev);
    EXPECT_LT(c.omega_radps, r.hi_radps);
    EXPECT_GE(c.phase_rad, 0.0);
    EXPECT_LT(c.phase_rad, kTwoPi);
    EXPECT_NEAR(c.cos_beta, std::cos(0.25), 1e-15);
    prev = c.omega_radps;
  }
  EXPECT_GT(sea.components[0].omega_radps, r.lo_radps);
  // m2 is sampled (stratified, sampling std 0.07 %): close to the spectrum's over the same range.
  const double m2 = SpectralMoment(spec.spectrum, 2, r.lo_radps, r.hi_radps);
  EXPECT_NEAR(SeaStateMoment(sea, 2), m2, 0.005 * m2);
}

TEST(SeaState, EqualEnergyBinsGiveEqualAmplitudes) {
  SeaState sea = MakeCalmSea({});
  IrregularSea spec = Jonswap200(8);
  spec.bins = FrequencyBins::kEqualEnergy;
  ASSERT_EQ(AddIrregularSea(spec, &sea), "");
  ASSERT_EQ(sea.components.size(), 200u);
  const FrequencyRange r = DefaultFrequencyRange(spec.spectrum);
  const double m0 = SpectralMoment(spec.spectrum, 0, r.lo_radps, r.hi_radps);
  double prev = 0.0;
  for (const WaveComponent& c : sea.components) {
    EXPECT_NEAR(c.amplitude_m, std::sqrt(2.0 * m0 / 200), 1e-6 * c.amplitude_m);
    EXPECT_GT(c.omega_radps, prev);
    prev = c.omega_radps;
  }
  // The stratified m2 scatters more with equal-energy bins (std 2.8 %).
  const double m2 = SpectralMoment(spec.spectrum, 2, r.lo_radps, r.hi_radps);
  EXPECT_NEAR(SeaStateMoment(sea, 2), m2, 0.1 * m2);
}

TEST(SeaState, EqualWidthBinsKeepOneComponentPerBin) {
  SeaState sea = MakeCalmSea({});
  IrregularSea spec = Jonswap200(5);
  spec.bins = FrequencyBins::kEqualWidth;
  spec.num_frequencies = 100;
  spec.omega_min_radps = 0.4;
  spec.omega_max_radps = 4.4;
  ASSERT_EQ(AddIrregularSea(spec, &sea), "");
  ASSERT_EQ(sea.components.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    EXPECT_GE(sea.components[i].omega_radps, 0.4 + 0.04 * i - 1e-12);
    EXPECT_LE(sea.components[i].omega_radps, 0.4 + 0.04 * (i + 1) + 1e-12);
  }
  const double m0 = SpectralMoment(spec.spectrum, 0, 0.4, 4.4);
  EXPECT_NEAR(SeaStateMoment(sea, 0), m0, 1e-6 * m0);
}

TEST(SeaState, SameSeedSameSeaDifferentSeedDifferentPhases) {
  SeaState a = MakeCalmSea({});
  SeaState b = MakeCalmSea({});
  SeaState c = MakeCalmSea({});
  ASSERT_EQ(AddIrregularSea(Jonswap200(99), &a), "");
  ASSERT_EQ(AddIrregularSea(Jonswap200(99), &b), "");
  ASSERT_EQ(AddIrregularSea(Jonswap200(100), &c), "");
  int same_phase = 0;
  for (std::size_t j = 0; j < a.components.size(); ++j) {
    EXPECT_EQ(a.components[j].omega_radps, b.components[j].omega_radps);
    EXPECT_EQ(a.components[j].phase_rad, b.components[j].phase_rad);
    EXPECT_EQ(a.components[j].k_radpm, b.components[j].k_radpm);
    same_phase += a.components[j].phase_rad == c.components[j].phase_rad;
  }
  EXPECT_EQ(same_phase, 0);
}

// The realisation is part of the recording format: these bits must not change across platforms,
// compilers or refactorings (a change means recorded irregular seas no longer re-simulate).
TEST(SeaState, RealisationIsPinned) {
  SeaState sea = MakeCalmSea({});
  ASSERT_EQ(AddIrregularSea(Jonswap200(20240601), &sea), "");
  // The first phase is the second draw of the stream pinned in prng_test, times 2 pi (checked
  // independently); the rest pins the cumulative-spectrum inversion and the dispersion solver.
  EXPECT_EQ(sea.components[0].phase_rad, 0x1.8caae1e7a19f8p+1);
  EXPECT_EQ(sea.components[0].omega_radps, 0x1.027ad7ae9559p-1);
  EXPECT_EQ(sea.components[117].omega_radps, 0x1.f0da728f6e36ap+0);
  EXPECT_EQ(sea.components[117].k_radpm, 0x1.89542afebd8dcp-2);
  EXPECT_EQ(sea.components[117].amplitude_m, 0x1.bf54bdb82b92ap-5);
  // Short-crested: pins the order of the directions within a bin as well.
  SeaEnvironment env;
  env.water_depth_m = 40.0;
  SeaState sc = MakeCalmSea(env);
  IrregularSea spec;
  spec.spectrum = JonswapSpectrum(3.0, 8.0, 3.3);
  spec.spreading = Cos2sSpreading(kPi, 8.0, 9);
  spec.spreading.half_width_rad = 0.5 * kPi;
  spec.num_frequencies = 50;
  spec.seed = 3;
  ASSERT_EQ(AddIrregularSea(spec, &sc), "");
  ASSERT_EQ(sc.components.size(), 450u);
  EXPECT_EQ(sc.components[0].omega_radps, 0x1.15f150f0ae60ap-1);
  EXPECT_EQ(sc.components[4].omega_radps, 0x1.13c6ee9d7445ep-1);
  EXPECT_EQ(sc.components[200].omega_radps, 0x1.0828a2dfad029p+0);
  EXPECT_EQ(sc.components[200].phase_rad, 0x1.666683ae5f1b9p+1);
  EXPECT_EQ(sc.components[200].amplitude_m, 0x1.fab3af23ffb76p-5);
}

TEST(SeaState, ShortCrestedSeaSplitsTheEnergyOverDirections) {
  SeaEnvironment env;
  env.water_depth_m = 40.0;
  SeaState sea = MakeCalmSea(env);
  IrregularSea spec;
  spec.spectrum = JonswapSpectrum(3.0, 8.0, 3.3);
  spec.spreading = Cos2sSpreading(kPi, 8.0, 9);
  spec.spreading.half_width_rad = 0.5 * kPi;
  spec.num_frequencies = 50;
  spec.seed = 3;
  ASSERT_EQ(AddIrregularSea(spec, &sea), "");
  std::vector<DirectionBin> bins;
  ASSERT_EQ(DiscretiseSpreading(spec.spreading, &bins), "");
  ASSERT_EQ(sea.components.size(), 50 * bins.size());
  EXPECT_EQ(ValidateSeaState(sea), "");
  const FrequencyRange r = DefaultFrequencyRange(spec.spectrum);
  const double m0 = SpectralMoment(spec.spectrum, 0, r.lo_radps, r.hi_radps);
  EXPECT_NEAR(SeaStateMoment(sea, 0), m0, 1e-6 * m0);
  // Energy per direction bin = weight * m0.
  for (std::size_t k = 0; k < bins.size(); ++k) {
    double e = 0.0;
    for (std::size_t i = 0; i < 50; ++i) {
      const WaveComponent& c = sea.components[i * bins.size() + k];
      e += 0.5 * c.amplitude_m * c.amplitude_m;
      EXPECT_NEAR(std::atan2(c.sin_beta, c.cos_beta), std::remainder(bins[k].direction_rad, kTwoPi),
                  1e-12);
    }
    EXPECT_NEAR(e, bins[k].weight * m0, 1e-9 * m0);
  }
  // Every component has its own frequency.
  std::vector<double> w;
  for (const WaveComponent& c : sea.components)
    w.push_back(c.omega_radps);
  std::sort(w.begin(), w.end());
  EXPECT_EQ(std::adjacent_find(w.begin(), w.end()), w.end());
}

// Stratified sampling: every component owns a slice of the cumulative spectrum F (frequency bin
// i, then within it one sub-slice per direction, energy E_i w_k, in random order) and its
// frequency lies inside its slice. So, sorted by frequency, the energy before a component is
// F(omega_j) up to its own energy.
TEST(SeaState, EveryComponentSamplesItsOwnSliceOfTheSpectrum) {
  for (int directions : {1, 7}) {
    SeaState sea = MakeCalmSea({});
    IrregularSea spec;
    spec.spectrum = JonswapSpectrum(2.0, 9.0, 3.3);
    spec.spreading = directions == 1 ? LongCrested(0.0) : CosNSpreading(0.0, 2.0, directions);
    spec.num_frequencies = 60;
    spec.seed = 31;
    ASSERT_EQ(AddIrregularSea(spec, &sea), "");
    const FrequencyRange r = DefaultFrequencyRange(spec.spectrum);
    // F on a fine grid (trapezoid), linearly interpolated.
    const int n = 400000;
    const double h = (r.hi_radps - r.lo_radps) / n;
    std::vector<double> cum(n + 1, 0.0);
    for (int g = 1; g <= n; ++g) {
      cum[g] = cum[g - 1] + 0.5 * h *
                                (SpectralDensity(spec.spectrum, r.lo_radps + (g - 1) * h) +
                                 SpectralDensity(spec.spectrum, r.lo_radps + g * h));
    }
    const auto F = [&](double w) {
      const double pos = (w - r.lo_radps) / h;
      const int g = std::min(static_cast<int>(pos), n - 1);
      return cum[g] + (pos - g) * (cum[g + 1] - cum[g]);
    };
    std::vector<WaveComponent> sorted = sea.components;
    std::sort(sorted.begin(), sorted.end(), [](const WaveComponent& a, const WaveComponent& b) {
      return a.omega_radps < b.omega_radps;
    });
    double before = 0.0;
    const double tol = 1e-6 * cum[n];
    for (const WaveComponent& c : sorted) {
      const double e = 0.5 * c.amplitude_m * c.amplitude_m;
      const double f = F(c.omega_radps);
      EXPECT_GE(f, before - tol);
      EXPECT_LE(f, before + e + tol);
      before += e;
    }
  }
}

TEST(SeaState, WindSeaPlusSwellAppends) {
  SeaState sea = MakeCalmSea({});
  ASSERT_EQ(AddIrregularSea(Jonswap200(1), &sea), "");
  IrregularSea swell;
  swell.spectrum = JonswapSpectrum(1.0, 14.0, 6.0);
  swell.spreading = LongCrested(kPi);
  swell.num_frequencies = 60;
  swell.seed = 2;
  ASSERT_EQ(AddIrregularSea(swell, &sea), "");
  EXPECT_EQ(sea.components.size(), 260u);
  EXPECT_EQ(ValidateSeaState(sea), "");
}

TEST(SeaState, CapacityIsEnforcedAndTheSeaIsUnchangedOnError) {
  SeaState sea = MakeCalmSea({});
  IrregularSea spec = Jonswap200(1);
  spec.spreading = CosNSpreading(0.0, 2.0, 3);
  const std::string err = AddIrregularSea(spec, &sea);  // 600 > 512
  EXPECT_NE(err.find("512"), std::string::npos) << err;
  EXPECT_TRUE(sea.components.empty());
  spec.spreading = LongCrested(0.0);
  ASSERT_EQ(AddIrregularSea(spec, &sea), "");
  spec.num_frequencies = 313;
  EXPECT_NE(AddIrregularSea(spec, &sea).find("512"), std::string::npos);
  EXPECT_EQ(sea.components.size(), 200u);
  spec.num_frequencies = 312;
  EXPECT_EQ(AddIrregularSea(spec, &sea), "");
  EXPECT_EQ(sea.components.size(), 512u);
  EXPECT_NE(AddRegularWave({1.0, 8.0, 0.0, 0.0}, &sea).find("512"), std::string::npos);
}

TEST(SeaState, ValidationCatchesInconsistentData) {
  SeaEnvironment env;
  env.water_depth_m = 20.0;
  SeaState sea = MakeCalmSea(env);
  ASSERT_EQ(AddRegularWave({1.0, 8.0, 0.0, 0.0}, &sea), "");
  EXPECT_EQ(ValidateSeaState(sea), "");
  SeaState other_gravity = sea;
  other_gravity.gravity_mps2 = 9.81;
  EXPECT_NE(ValidateSeaState(other_gravity).find("dispersion"), std::string::npos);
  SeaState deep = sea;
  deep.water_depth_m = kInf;
  EXPECT_NE(ValidateSeaState(deep).find("dispersion"), std::string::npos);
  SeaState vertical = sea;
  vertical.current_W_mps = Vec3(0.5, 0.0, 0.1);
  EXPECT_NE(ValidateSeaState(vertical).find("horizontal"), std::string::npos);
  SeaState bad = sea;
  bad.components[0].omega_radps = -1.0;
  EXPECT_NE(ValidateSeaState(bad).find("omega"), std::string::npos);
  SeaState too_many = sea;
  too_many.components.resize(kMaxWaveComponents + 1, sea.components[0]);
  EXPECT_NE(ValidateSeaState(too_many).find("more than"), std::string::npos);
  SeaState bad_depth = sea;
  bad_depth.water_depth_m = 0.0;
  EXPECT_NE(ValidateSeaState(bad_depth).find("depth"), std::string::npos);
  IrregularSea spec = Jonswap200(1);
  spec.omega_min_radps = 3.0;
  spec.omega_max_radps = 2.0;
  EXPECT_NE(AddIrregularSea(spec, &sea).find("range"), std::string::npos);
  spec.spectrum = TableSpectrum({0.0, 1.0}, {1.0, 1.0});
  spec.omega_min_radps = 0.0;
  spec.omega_max_radps = 0.0;
  EXPECT_NE(AddIrregularSea(spec, &sea).find("0 < min"), std::string::npos);
  spec.spectrum = TableSpectrum({0.5, 1.0}, {1.0, 1.0});
  spec.omega_min_radps = 2.0;
  spec.omega_max_radps = 3.0;
  EXPECT_NE(AddIrregularSea(spec, &sea).find("no energy"), std::string::npos);
}

}  // namespace
}  // namespace liftsim
