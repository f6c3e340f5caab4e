#pragma once
// The sea-state realisation: plain data that goes into Model (built once, then const).
//
// Linear (Airy) superposition of long-crested components j travelling in direction beta_j (from
// +x of W counter-clockwise, DESIGN.md), W with z up and the still water level at z = 0:
//   eta(x, y, t) = sum_j a_j cos(theta_j),
//   theta_j = omega_j t - k_j (x cos beta_j + y sin beta_j) + phi_j,
//   omega_j^2 = g k_j tanh(k_j h),
// plus a uniform, steady, horizontal current added to the particle velocity. The kinematics are
// in wave_field.h. Components are in the earth-fixed frame: omega_j is the absolute frequency
// (no Doppler shift or wave-current interaction).
//
// Irregular seas use the double summation over frequency bins i and direction bins k, each pair
// its own component:
//   a_ik = sqrt(2 E_i w_k),  E_i = int_{bin i} S(omega) domega,  w_k = int_{bin k} D(beta) dbeta,
// so sum a^2 / 2 = m0 over the discretised range exactly (the "S(w_j) dw_j D(beta_j) dbeta_j" of
// the textbook formula with each product replaced by its bin integral). Frequencies:
//   - bin edges (FrequencyBins): balanced (default: equal steps of
//     G(omega) = (F(omega) / m0 + (omega - lo) / (hi - lo)) / 2, F the cumulative spectrum, so a
//     bin holds at most 2/N of the variance and is at most 2 (hi - lo) / N wide), equal-energy
//     (F / m0 in equal steps) or equal-width;
//   - stratified sampling: bin i is the slice [F_i, F_i + E_i) of the cumulative spectrum; it is
//     cut into one sub-slice per direction, of energy E_i w_k, in a random order of the
//     directions; each component's frequency is F^-1 at a uniform random level inside its own
//     sub-slice. Every component thus has its own frequency, each direction gets its share of
//     every bin, and E[omega^n] over a slice is the slice's spectral moment. (Sub-slicing keeps
//     the directions of one bin from drawing nearly equal frequencies, whose slow beating makes
//     the 3 h variance at a point scatter: 2.9 % -> 0.8 % for the PM cos-2s case of the
//     validation test.) The scatter of the realised m2 (hence Tz) comes from the widest
//     energetic bins: for JONSWAP Hs 2.5 m, Tp 7 s, 200 bins its standard deviation is 2.8 % of
//     m2 with equal-energy bins (the last bin spans 4.2 to 8 wp), 0.3 % with equal-width and
//     0.07 % with balanced bins;
//   - with no common period the record does not repeat: its autocorrelation
//     sum_j a_j^2/2 cos(omega_j tau) / m0 decays within a few peak periods to the level
//     ~1/sqrt(N) of a sum of N random-phase terms and stays there for every lag (a uniform grid
//     omega_i = i dw repeats exactly after 2 pi / dw: 600 s for bins of 0.0105 rad/s);
//   - phases phi_ik uniform in [0, 2 pi).
// Random numbers: one xoshiro256** stream per AddIrregularSea call, seeded by IrregularSea::seed
// (SplitMix64 expansion), drawn in this order: for each frequency bin i ascending, first
// K - 1 draws for the order of its K kept direction bins (Fisher-Yates from the last position
// down, position s takes ((draw >> 32) * (s + 1)) >> 32), then for each sub-slice in order two
// draws: u_frequency, then u_phase. Empty slices still consume theirs; long-crested seas draw no
// order. Components are stored bin by bin, directions ascending within a bin. The order is part
// of the recording format: changing it changes every recorded irregular sea.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "liftsim/rt_core/spatial.h"
#include "liftsim/rt_core/waves/spectrum.h"
#include "liftsim/rt_core/waves/spreading.h"

namespace liftsim {

// Compile-time capacity of the per-step cache (WaveWorkspace). Sea states with more components
// are rejected when they are built. 512 covers 200 frequencies long-crested, or e.g.
// 50 frequencies x 9 directions short-crested.
inline constexpr int kMaxWaveComponents = 512;

struct WaveComponent {
  double amplitude_m = 0.0;  // a_j
  double omega_radps = 0.0;  // omega_j (absolute, earth-fixed)
  double k_radpm = 0.0;      // wave number k_j from the dispersion relation at the sea's depth
  double cos_beta = 1.0;     // direction of travel beta_j
  double sin_beta = 0.0;
  double phase_rad = 0.0;  // phi_j
};

// Treatment of the kinematics between the mean level and the instantaneous surface.
enum class WaveStretching {
  // Wheeler: the linear profile evaluated at z' = (z - eta) h / (h + eta) (deep: z' = z - eta)
  // for -h <= z <= eta, so the surface value is the linear value at z = 0 and the seabed keeps
  // w = 0. Default.
  kWheeler,
  // No stretching: linear theory evaluated at z itself up to z = eta (extrapolated above z = 0).
  // Satisfies Laplace's equation exactly; for tests and comparisons.
  kNone,
};

struct SeaState {
  double water_depth_m = std::numeric_limits<double>::infinity();  // h; inf = deep water
  double gravity_mps2 = 9.80665;        // must equal Model::gravity_mps2 (k_j depend on it)
  double water_density_kgpm3 = 1025.0;  // must equal Model::water_density_kgpm3 (pressure)
  Vec3 current_W_mps = Vec3::Zero();    // uniform, steady, horizontal (z component zero)
  WaveStretching stretching = WaveStretching::kWheeler;
  std::vector<WaveComponent> components;  // at most kMaxWaveComponents
};

// Where the sea is: depth, gravity, density, current, stretching. Builders start from it.
struct SeaEnvironment {
  double water_depth_m = std::numeric_limits<double>::infinity();
  double gravity_mps2 = 9.80665;
  double water_density_kgpm3 = 1025.0;
  Vec3 current_W_mps = Vec3::Zero();
  WaveStretching stretching = WaveStretching::kWheeler;
};

// A sea state with no waves (current only, if any).
SeaState MakeCalmSea(const SeaEnvironment& environment);

// A regular Airy wave eta = H/2 cos(omega t - k (x cos beta + y sin beta) + phi), omega = 2pi/T.
struct RegularWave {
  double height_m = 0.0;       // H, crest to trough
  double period_s = 0.0;       // T
  double direction_rad = 0.0;  // beta
  double phase_rad = 0.0;      // phi
};

// An irregular sea from a spectrum and a spreading function.
enum class FrequencyBins { kBalanced, kEqualEnergy, kEqualWidth };

struct IrregularSea {
  WaveSpectrum spectrum;
  DirectionalSpreading spreading;  // long-crested by default (its mean direction is the heading)
  int num_frequencies = 200;       // frequency bins; components = bins x kept direction bins
  FrequencyBins bins = FrequencyBins::kBalanced;
  double omega_min_radps = 0.0;  // 0: DefaultFrequencyRange(spectrum)
  double omega_max_radps = 0.0;  // 0: DefaultFrequencyRange(spectrum)
  std::uint64_t seed = 0;        // from the scenario; recorded with it
};

// Append components to *sea (so wind sea + swell = two calls with their own seeds). Return an
// empty string on success, else what is wrong; on error *sea is unchanged.
std::string AddRegularWave(const RegularWave& wave, SeaState* sea);
std::string AddIrregularSea(const IrregularSea& spec, SeaState* sea);

// Empty when *sea is consistent: positive depth (or inf), gravity and density; horizontal, finite
// current; at most kMaxWaveComponents; each component finite, a >= 0, omega > 0, unit direction,
// and k satisfying the dispersion relation at the sea's depth and gravity (to 1e-9).
std::string ValidateSeaState(const SeaState& sea);

// The sea's discrete moments sum_j a_j^2 / 2 omega_j^n (n = 0: the variance of eta at any point).
double SeaStateMoment(const SeaState& sea, int n);

}  // namespace liftsim
