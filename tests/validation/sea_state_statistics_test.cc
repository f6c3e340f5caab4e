// Irregular sea statistics over a 3 h realised record at a fixed point (issue 3 acceptance,
// "Irregular sea"): 4 std(eta) within 5 % of Hs; m0 and Tz = 2 pi sqrt(m0 / m2) of the record
// within 3 % of the spectrum's; and the record does not repeat within 3 h.
//
// The record is produced by the real-time path (InitWaveWorkspace, AdvanceWaves, WaveSurfaceAt)
// with the workspace's step set to the sampling interval, 0.25 s: t = n * 0.25 s. m2 is the
// variance of the sampled deta/dt (exact in time, no finite differences). The spectrum's
// moments are over (0, inf) (SpectralMoment(s, n)), i.e. including what the realisation's
// frequency range [0.5 wp, 8 wp] leaves out.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "liftsim/rt_core/waves/det_math.h"
#include "liftsim/rt_core/waves/sea_state.h"
#include "liftsim/rt_core/waves/spectrum.h"
#include "liftsim/rt_core/waves/wave_field.h"

namespace liftsim {
namespace {

constexpr double kDuration = 3.0 * 3600.0;
constexpr double kSampleDt = 0.25;
constexpr int kSamples = static_cast<int>(kDuration / kSampleDt);

struct Record {
  std::vector<double> eta;  // mean removed
  double m0 = 0.0;
  double m2 = 0.0;
  double tz_crossing = 0.0;  // duration / number of zero up-crossings
  double Hs4() const { return 4.0 * std::sqrt(m0); }
  double Tz() const { return kTwoPi * std::sqrt(m0 / m2); }
};

Record RealisedRecord(const SeaState& sea, double x, double y) {
  auto ws = std::make_unique<WaveWorkspace>();
  InitWaveWorkspace(sea, kSampleDt, ws.get());
  Record r;
  r.eta.resize(kSamples);
  std::vector<double> rate(kSamples);
  double mean = 0.0;
  double mean_rate = 0.0;
  for (int n = 0; n < kSamples; ++n) {
    AdvanceWaves(n, ws.get());
    const WaveSurface s = WaveSurfaceAt(*ws, x, y);
    r.eta[n] = s.eta_m;
    rate[n] = s.deta_dt_mps;
    mean += s.eta_m;
    mean_rate += s.deta_dt_mps;
  }
  mean /= kSamples;
  mean_rate /= kSamples;
  int upcrossings = 0;
  for (int n = 0; n < kSamples; ++n) {
    r.eta[n] -= mean;
    r.m0 += r.eta[n] * r.eta[n];
    r.m2 += (rate[n] - mean_rate) * (rate[n] - mean_rate);
    if (n > 0 && r.eta[n - 1] < 0.0 && r.eta[n] >= 0.0) ++upcrossings;
  }
  r.m0 /= kSamples;
  r.m2 /= kSamples;
  r.tz_crossing = kDuration / upcrossings;
  return r;
}

// Analytic autocorrelation of the realisation (the infinite-record limit of the time average):
// R(tau) = sum_j a_j^2 / 2 cos(omega_j tau) / m0.
double Autocorrelation(const SeaState& sea, double tau) {
  double r = 0.0;
  for (const WaveComponent& c : sea.components) {
    r += 0.5 * c.amplitude_m * c.amplitude_m * DetCos(c.omega_radps * tau);
  }
  return r / SeaStateMoment(sea, 0);
}

// Sample autocorrelation of the record at a lag of `lag` samples.
double RecordAutocorrelation(const Record& r, int lag) {
  double s = 0.0;
  const int n = kSamples - lag;
  for (int i = 0; i < n; ++i)
    s += r.eta[i] * r.eta[i + lag];
  return s / n / r.m0;
}

void ExpectStatistics(const std::string& name, const WaveSpectrum& spectrum, const SeaState& sea,
                      double x, double y) {
  const Record r = RealisedRecord(sea, x, y);
  const double m0 = SpectralMoment(spectrum, 0);
  const double tz = SpectralTz(spectrum);
  const double hs = spectrum.kind == SpectrumKind::kTable ? 4.0 * std::sqrt(m0) : spectrum.hs_m;
  std::printf(
      "%-34s Hs %.4f  4std %.4f (%+.2f %%)  m0 %.5f / %.5f (%+.2f %%)  Tz %.4f / %.4f (%+.2f %%)  "
      "Tz(crossings) %.4f (%+.2f %%)\n",
      name.c_str(), hs, r.Hs4(), 100 * (r.Hs4() / hs - 1), r.m0, m0, 100 * (r.m0 / m0 - 1), r.Tz(),
      tz, 100 * (r.Tz() / tz - 1), r.tz_crossing, 100 * (r.tz_crossing / tz - 1));
  EXPECT_NEAR(r.Hs4(), hs, 0.05 * hs) << name;
  EXPECT_NEAR(r.m0, m0, 0.03 * m0) << name;
  EXPECT_NEAR(r.Tz(), tz, 0.03 * tz) << name;
  // Rice: the zero up-crossing period of a Gaussian record is Tz (sampling at 0.25 s misses a few
  // crossings of the shortest riding waves).
  EXPECT_NEAR(r.tz_crossing, tz, 0.05 * tz) << name;
}

SeaState Build(const IrregularSea& spec, double depth = std::numeric_limits<double>::infinity()) {
  SeaEnvironment env;
  env.water_depth_m = depth;
  SeaState sea = MakeCalmSea(env);
  EXPECT_EQ(AddIrregularSea(spec, &sea), "");
  EXPECT_EQ(ValidateSeaState(sea), "");
  return sea;
}

TEST(SeaStateStatistics, JonswapCheckCaseLongCrested) {
  // REFERENCE.md check case: Hs 2.5 m, Tp 7 s, default gamma 1.9323.
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL, 20240601ULL, 0xdeadbeefULL}) {
    IrregularSea spec;
    spec.spectrum = JonswapSpectrum(2.5, 7.0);
    spec.spreading = LongCrested(kPi);
    spec.num_frequencies = 200;
    spec.seed = seed;
    ExpectStatistics("JONSWAP 2.5/7 LC seed " + std::to_string(seed), spec.spectrum, Build(spec),
                     0.0, 0.0);
  }
}

TEST(SeaStateStatistics, PiersonMoskowitzShortCrestedFiniteDepth) {
  IrregularSea spec;
  spec.spectrum = PiersonMoskowitzSpectrum(4.0, 10.0);
  spec.spreading = Cos2sSpreading(0.25 * kPi, 10.0, 9);
  spec.spreading.half_width_rad = 0.5 * kPi;
  spec.num_frequencies = 50;  // 450 components
  spec.seed = 77;
  ExpectStatistics("PM 4/10 cos-2s s=10 h=60 m", spec.spectrum, Build(spec, 60.0), 150.0, -80.0);
}

TEST(SeaStateStatistics, JonswapPeakyCosN) {
  IrregularSea spec;
  spec.spectrum = JonswapSpectrum(1.5, 9.0, 5.0);
  spec.spreading = CosNSpreading(-0.5 * kPi, 4.0, 7);
  spec.num_frequencies = 70;  // 490 components
  spec.seed = 5;
  ExpectStatistics("JONSWAP 1.5/9 g=5 cos^4", spec.spectrum, Build(spec), -30.0, 12.0);
}

TEST(SeaStateStatistics, BimodalTableSpectrum) {
  // Swell (Tp 14 s) plus wind sea (Tp 6 s) as a user table.
  std::vector<double> w;
  std::vector<double> s;
  for (double omega = 0.25; omega <= 3.5 + 1e-9; omega += 0.025) {
    w.push_back(omega);
    s.push_back(JonswapDensity(omega, 1.2, 14.0, 6.0) + JonswapDensity(omega, 2.0, 6.0, 2.0));
  }
  IrregularSea spec;
  spec.spectrum = TableSpectrum(w, s);
  spec.num_frequencies = 250;
  spec.seed = 9;
  ExpectStatistics("table: swell 1.2/14 + wind 2.0/6", spec.spectrum, Build(spec), 0.0, 0.0);
}

// Velocity spectrum at depth: long-crested deep water, var(u_h) = var(w) = sum a^2/2 omega^2
// e^{2 k z}, and against the continuous spectrum int omega^2 e^{2 omega^2 z / g} S domega.
TEST(SeaStateStatistics, SubsurfaceVelocityVarianceMatchesTheSpectrum) {
  IrregularSea spec;
  spec.spectrum = JonswapSpectrum(2.5, 7.0);
  spec.spreading = LongCrested(0.3);
  spec.seed = 4;
  const SeaState sea = Build(spec);
  const double z = -6.0;
  auto ws = std::make_unique<WaveWorkspace>();
  InitWaveWorkspace(sea, kSampleDt, ws.get());
  double var_u = 0.0;
  double var_w = 0.0;
  for (int n = 0; n < kSamples; ++n) {
    AdvanceWaves(n, ws.get());
    const WaveKinematics k = WaveKinematicsAt(*ws, Vec3(0.0, 0.0, z));
    if (!k.in_water) continue;
    var_u += k.v_WF_W.head<2>().squaredNorm();
    var_w += k.v_WF_W.z() * k.v_WF_W.z();
  }
  var_u /= kSamples;
  var_w /= kSamples;
  double expected = 0.0;
  const double g = sea.gravity_mps2;
  const int panels = 200000;
  const double lo = 0.05;
  const double hi = 30.0;
  for (int i = 0; i < panels; ++i) {
    const double omega = lo + (i + 0.5) * (hi - lo) / panels;
    expected += omega * omega * std::exp(2.0 * omega * omega * z / g) *
                SpectralDensity(spec.spectrum, omega) * (hi - lo) / panels;
  }
  std::printf("velocity variance at z = %.1f m: u_h %.5f w %.5f spectrum %.5f\n", z, var_u, var_w,
              expected);
  // Wheeler stretching changes the profile slightly (z' = z - eta): second order, ~1 %.
  EXPECT_NEAR(var_u, expected, 0.05 * expected);
  EXPECT_NEAR(var_w, expected, 0.05 * expected);
}

// The record does not repeat: beyond the first few periods the autocorrelation stays well below
// 1 at every lag up to 3 h, at the level of a sum of random-phase terms: for lags much longer than
// the bin widths' reciprocals R(tau) behaves like a zero-mean random sum with standard deviation
// 1 / sqrt(2 N_eff), N_eff = (sum E_j)^2 / sum E_j^2 (E_j = a_j^2 / 2), whose maximum over the
// ~10^4 independent lags of 3 h is about 4 standard deviations. Negative control: a uniform
// frequency grid with the same amplitudes repeats exactly after 2 pi / dw and the check catches it.
TEST(SeaStateStatistics, RecordDoesNotRepeatWithinThreeHours) {
  IrregularSea spec;
  spec.spectrum = JonswapSpectrum(2.5, 7.0);
  spec.spreading = LongCrested(0.0);
  spec.num_frequencies = 200;
  spec.seed = 1;
  const SeaState sea = Build(spec);
  const double tp = 7.0;
  double sum_e = 0.0;
  double sum_e2 = 0.0;
  for (const WaveComponent& c : sea.components) {
    const double e = 0.5 * c.amplitude_m * c.amplitude_m;
    sum_e += e;
    sum_e2 += e * e;
  }
  const double n_eff = sum_e * sum_e / sum_e2;
  const double sigma = 1.0 / std::sqrt(2.0 * n_eff);
  double worst_analytic = 0.0;
  double worst_lag = 0.0;
  double sum_r2 = 0.0;
  int lags = 0;
  for (int n = static_cast<int>(10 * tp / kSampleDt); n <= kSamples; ++n) {
    const double r = std::fabs(Autocorrelation(sea, n * kSampleDt));
    sum_r2 += r * r;
    ++lags;
    if (r > worst_analytic) {
      worst_analytic = r;
      worst_lag = n * kSampleDt;
    }
  }
  const double rms = std::sqrt(sum_r2 / lags);
  // From the record itself, at every 4th lag up to 1.5 h (so at least 1.5 h of overlap).
  const Record rec = RealisedRecord(sea, 0.0, 0.0);
  double worst_record = 0.0;
  for (int lag = static_cast<int>(10 * tp / kSampleDt); lag <= kSamples / 2; lag += 4) {
    worst_record = std::fmax(worst_record, std::fabs(RecordAutocorrelation(rec, lag)));
  }
  std::printf(
      "70 s <= tau <= 3 h: max |R| %.3f (at %.0f s), rms %.4f, random-sum level 1/sqrt(2 N_eff) "
      "%.4f (N_eff %.0f); record, to 1.5 h: max %.3f\n",
      worst_analytic, worst_lag, rms, sigma, n_eff, worst_record);
  EXPECT_LT(worst_analytic, 0.4);
  EXPECT_LT(worst_analytic, 6.0 * sigma);
  EXPECT_LT(rms, 1.3 * sigma);
  EXPECT_LT(worst_record, 0.4);

  // Negative control: omega_i = (43 + i) dw with dw = 2 pi / 600 s (from 0.45 rad/s).
  SeaState grid = sea;
  const double dw = kTwoPi / 600.0;
  for (std::size_t j = 0; j < grid.components.size(); ++j) {
    grid.components[j].omega_radps = (43.0 + j) * dw;
  }
  EXPECT_GT(Autocorrelation(grid, 600.0), 0.999);
  const Record grid_rec = RealisedRecord(grid, 0.0, 0.0);
  EXPECT_GT(RecordAutocorrelation(grid_rec, static_cast<int>(600.0 / kSampleDt)), 0.99);
}

}  // namespace
}  // namespace liftsim
