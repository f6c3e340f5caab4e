#include "liftsim/rt_core/waves/sea_state.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <utility>

#include "liftsim/rt_core/waves/det_math.h"
#include "liftsim/rt_core/waves/dispersion.h"
#include "liftsim/rt_core/waves/prng.h"

namespace liftsim {
namespace {

// Segments of the fine grid on which the cumulative spectrum is tabulated.
constexpr int kCumulativeSegments = 16384;

// The cumulative spectrum F(omega) = int_lo^omega S on a uniform grid (trapezoid rule, i.e. the
// exact cumulative of the piecewise-linear interpolant of S), linearly interpolated between nodes.
class CumulativeSpectrum {
 public:
  CumulativeSpectrum(const WaveSpectrum& spectrum, double lo, double hi)
      : lo_(lo), h_((hi - lo) / kCumulativeSegments), f_(kCumulativeSegments + 1, 0.0) {
    double prev = SpectralDensity(spectrum, lo);
    for (int g = 1; g <= kCumulativeSegments; ++g) {
      const double s = SpectralDensity(spectrum, lo + g * h_);
      f_[g] = f_[g - 1] + 0.5 * h_ * (prev + s);
      prev = s;
    }
  }
  double Total() const { return f_.back(); }
  double At(double omega) const {
    const double pos = (omega - lo_) / h_;
    if (pos <= 0.0) return 0.0;
    if (pos >= kCumulativeSegments) return Total();
    const int g = static_cast<int>(pos);
    return f_[g] + (pos - g) * (f_[g + 1] - f_[g]);
  }
  // omega at which the balanced measure G = (F / Total + (omega - lo) / (hi - lo)) / 2 reaches
  // `level` in [0, 1]; G is linear inside each grid cell, so this is exact on the grid.
  double InverseBalanced(double level) const {
    const double total = Total();
    const auto g = [&](int i) {
      return 0.5 * (f_[i] / total + static_cast<double>(i) / kCumulativeSegments);
    };
    if (!(level > 0.0)) return lo_;
    if (!(level < 1.0)) return lo_ + kCumulativeSegments * h_;
    int lo = 0;
    int hi = kCumulativeSegments;  // invariant: g(lo) <= level < g(hi)
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      if (g(mid) <= level) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    const double frac = (level - g(lo)) / (g(lo + 1) - g(lo));
    return lo_ + (lo + frac) * h_;
  }
  // omega with F(omega) = level, for 0 <= level < Total().
  double Inverse(double level) const {
    int lo = 0;
    int hi = kCumulativeSegments;  // invariant: f_[lo] <= level < f_[hi]
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      if (f_[mid] <= level) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    const double frac = (level - f_[lo]) / (f_[lo + 1] - f_[lo]);
    return lo_ + (lo + frac) * h_;
  }

 private:
  double lo_;
  double h_;
  std::vector<double> f_;
};

std::string ValidateEnvironment(const SeaState& sea) {
  std::ostringstream err;
  if (!(sea.water_depth_m > 0.0)) err << "sea state: water depth must be positive (or inf); ";
  if (!(sea.gravity_mps2 > 0.0) || !std::isfinite(sea.gravity_mps2)) {
    err << "sea state: gravity must be positive; ";
  }
  if (!(sea.water_density_kgpm3 > 0.0) || !std::isfinite(sea.water_density_kgpm3)) {
    err << "sea state: water density must be positive; ";
  }
  if (!sea.current_W_mps.allFinite() || sea.current_W_mps.z() != 0.0) {
    err << "sea state: the current must be finite and horizontal; ";
  }
  return err.str();
}

WaveComponent MakeComponent(const SeaState& sea, double amplitude_m, double omega_radps,
                            double direction_rad, double phase_rad) {
  WaveComponent c;
  c.amplitude_m = amplitude_m;
  c.omega_radps = omega_radps;
  c.k_radpm = WaveNumber(omega_radps, sea.water_depth_m, sea.gravity_mps2);
  DetSinCos(direction_rad, &c.sin_beta, &c.cos_beta);
  c.phase_rad = phase_rad;
  return c;
}

}  // namespace

SeaState MakeCalmSea(const SeaEnvironment& environment) {
  SeaState sea;
  sea.water_depth_m = environment.water_depth_m;
  sea.gravity_mps2 = environment.gravity_mps2;
  sea.water_density_kgpm3 = environment.water_density_kgpm3;
  sea.current_W_mps = environment.current_W_mps;
  sea.stretching = environment.stretching;
  return sea;
}

std::string AddRegularWave(const RegularWave& wave, SeaState* sea) {
  std::ostringstream err;
  err << ValidateEnvironment(*sea);
  if (!(wave.height_m >= 0.0) || !std::isfinite(wave.height_m)) {
    err << "regular wave: height must be finite and >= 0; ";
  }
  if (!(wave.period_s > 0.0) || !std::isfinite(wave.period_s)) {
    err << "regular wave: period must be positive; ";
  }
  if (!std::isfinite(wave.direction_rad) || !std::isfinite(wave.phase_rad)) {
    err << "regular wave: direction and phase must be finite; ";
  }
  if (static_cast<int>(sea->components.size()) + 1 > kMaxWaveComponents) {
    err << "sea state: more than " << kMaxWaveComponents << " wave components; ";
  }
  if (!err.str().empty()) return err.str();
  sea->components.push_back(MakeComponent(*sea, 0.5 * wave.height_m, kTwoPi / wave.period_s,
                                          wave.direction_rad, wave.phase_rad));
  return {};
}

std::string AddIrregularSea(const IrregularSea& spec, SeaState* sea) {
  std::ostringstream err;
  err << ValidateEnvironment(*sea) << ValidateSpectrum(spec.spectrum);
  std::vector<DirectionBin> directions;
  err << DiscretiseSpreading(spec.spreading, &directions);
  if (spec.num_frequencies < 1) err << "irregular sea: needs at least one frequency; ";
  if (!err.str().empty()) return err.str();

  const FrequencyRange def = DefaultFrequencyRange(spec.spectrum);
  const double lo = spec.omega_min_radps > 0.0 ? spec.omega_min_radps : def.lo_radps;
  const double hi = spec.omega_max_radps > 0.0 ? spec.omega_max_radps : def.hi_radps;
  if (!(hi > lo) || !std::isfinite(hi) || !(lo > 0.0)) {
    err << "irregular sea: frequency range must satisfy 0 < min < max (a table starting at 0 "
           "needs omega_min_radps); ";
    return err.str();
  }
  const long long requested =
      static_cast<long long>(spec.num_frequencies) * static_cast<long long>(directions.size()) +
      static_cast<long long>(sea->components.size());
  if (requested > kMaxWaveComponents) {
    err << "irregular sea: " << spec.num_frequencies << " frequencies x " << directions.size()
        << " directions (+ " << sea->components.size() << " already) exceeds " << kMaxWaveComponents
        << " wave components; ";
    return err.str();
  }
  const CumulativeSpectrum cumulative(spec.spectrum, lo, hi);
  const double total = cumulative.Total();
  if (!(total > 0.0)) {
    err << "irregular sea: the spectrum has no energy in [" << lo << ", " << hi << "] rad/s; ";
    return err.str();
  }

  std::vector<WaveComponent> added;
  added.reserve(static_cast<std::size_t>(requested));
  Xoshiro256StarStar rng(spec.seed);
  const int nf = spec.num_frequencies;
  const double width = (hi - lo) / nf;
  // Upper edge of bin i (i = nf - 1 ends at hi, i.e. at the total energy).
  const auto upper_level = [&](int i) {
    if (i + 1 == nf) return total;
    switch (spec.bins) {
      case FrequencyBins::kEqualEnergy:
        return total * (i + 1) / nf;
      case FrequencyBins::kEqualWidth:
        return cumulative.At(lo + (i + 1) * width);
      case FrequencyBins::kBalanced:
        break;
    }
    return cumulative.At(cumulative.InverseBalanced(static_cast<double>(i + 1) / nf));
  };
  const int nd = static_cast<int>(directions.size());
  std::vector<int> order(nd);          // direction bin of each sub-interval
  std::vector<WaveComponent> bin(nd);  // this frequency bin's components, by direction
  std::vector<bool> filled(nd);
  double f1 = 0.0;
  for (int i = 0; i < nf; ++i) {
    // Bin i: cumulative levels [f0, f0 + energy).
    const double f0 = f1;
    f1 = upper_level(i);
    const double energy = f1 - f0;
    // Random order of the directions along the bin (Fisher-Yates; Lemire's multiply-shift on the
    // top 32 bits maps a draw to [0, s]).
    for (int k = 0; k < nd; ++k)
      order[k] = k;
    for (int s = nd - 1; s > 0; --s) {
      const std::uint64_t r = ((rng.Next() >> 32) * static_cast<std::uint64_t>(s + 1)) >> 32;
      std::swap(order[s], order[static_cast<int>(r)]);
    }
    // Sub-interval s of the bin carries direction k = order[s] and its energy energy * w_k.
    double g0 = f0;
    for (int s = 0; s < nd; ++s) {
      const DirectionBin& d = directions[order[s]];
      const double sub = energy * d.weight;
      const double u_frequency = UnitIntervalFromBits(rng.Next());
      const double phase = PhaseFromBits(rng.Next());
      filled[order[s]] = false;
      if (!(sub > 0.0)) continue;  // empty bin: its draws are still consumed
      const double start = g0;
      g0 += sub;
      double level = start + u_frequency * sub;
      if (!(level < total)) level = start;  // rounding at the last slice's top
      const double omega = cumulative.Inverse(level);
      bin[order[s]] = MakeComponent(*sea, std::sqrt(2.0 * sub), omega, d.direction_rad, phase);
      filled[order[s]] = true;
    }
    for (int k = 0; k < nd; ++k) {
      if (filled[k]) added.push_back(bin[k]);
    }
  }
  sea->components.insert(sea->components.end(), added.begin(), added.end());
  return {};
}

std::string ValidateSeaState(const SeaState& sea) {
  std::ostringstream err;
  err << ValidateEnvironment(sea);
  if (static_cast<int>(sea.components.size()) > kMaxWaveComponents) {
    err << "sea state: " << sea.components.size() << " wave components, more than "
        << kMaxWaveComponents << "; ";
  }
  for (std::size_t j = 0; j < sea.components.size(); ++j) {
    const WaveComponent& c = sea.components[j];
    const bool finite = std::isfinite(c.amplitude_m) && std::isfinite(c.omega_radps) &&
                        std::isfinite(c.k_radpm) && std::isfinite(c.cos_beta) &&
                        std::isfinite(c.sin_beta) && std::isfinite(c.phase_rad);
    if (!finite || c.amplitude_m < 0.0 || !(c.omega_radps > 0.0) || !(c.k_radpm > 0.0)) {
      err << "wave component " << j << ": needs finite a >= 0, omega > 0, k > 0; ";
      continue;
    }
    if (std::fabs(c.cos_beta * c.cos_beta + c.sin_beta * c.sin_beta - 1.0) > 1e-12) {
      err << "wave component " << j << ": direction cosines are not a unit vector; ";
    }
    const double omega = DispersionFrequency(c.k_radpm, sea.water_depth_m, sea.gravity_mps2);
    if (std::fabs(omega * omega - c.omega_radps * c.omega_radps) >
        1e-9 * c.omega_radps * c.omega_radps) {
      err << "wave component " << j
          << ": k does not satisfy the dispersion relation at this depth and gravity; ";
    }
  }
  return err.str();
}

double SeaStateMoment(const SeaState& sea, int n) {
  double m = 0.0;
  for (const WaveComponent& c : sea.components) {
    m += 0.5 * c.amplitude_m * c.amplitude_m * DetPowInt(c.omega_radps, n);
  }
  return m;
}

}  // namespace liftsim
