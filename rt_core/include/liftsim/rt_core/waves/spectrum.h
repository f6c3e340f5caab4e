#pragma once
// One-sided wave frequency spectra S(omega) [m^2 s/rad] (variance density per rad/s) and their
// moments m_n = int omega^n S(omega) domega. Build-time only (may allocate); uses the
// deterministic math of det_math.h so the realisation is the same on every platform.

#include <string>
#include <vector>

namespace liftsim {

enum class SpectrumKind { kJonswap, kPiersonMoskowitz, kTable };

struct WaveSpectrum {
  SpectrumKind kind = SpectrumKind::kJonswap;
  double hs_m = 0.0;   // significant wave height (JONSWAP, Pierson-Moskowitz)
  double tp_s = 0.0;   // peak period
  double gamma = 0.0;  // JONSWAP peak enhancement; 0 selects the default rule (JonswapDefaultGamma)
  // kTable: S at strictly ascending frequencies, linearly interpolated, zero outside the table.
  std::vector<double> omega_radps;
  std::vector<double> density_m2s;
};

WaveSpectrum JonswapSpectrum(double hs_m, double tp_s, double gamma = 0.0);
WaveSpectrum PiersonMoskowitzSpectrum(double hs_m, double tp_s);
WaveSpectrum TableSpectrum(std::vector<double> omega_radps, std::vector<double> density_m2s);

// DNV-RP-C205 (REFERENCE.md section 2): with r = Tp / sqrt(Hs) [s / m^0.5], gamma = 5 for
// r <= 3.6, exp(5.75 - 1.15 r) for 3.6 < r < 5, and 1 for r >= 5.
double JonswapDefaultGamma(double hs_m, double tp_s) noexcept;
// The gamma a spectrum uses: its own, or the default rule when it is 0 (1 for Pierson-Moskowitz).
double EffectiveGamma(const WaveSpectrum& spectrum) noexcept;

// S_PM(w) = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w / wp)^-4), wp = 2 pi / Tp.
double PiersonMoskowitzDensity(double omega_radps, double hs_m, double tp_s) noexcept;
// S_J(w) = A_g S_PM(w) g^exp(-(w - wp)^2 / (2 s^2 wp^2)), A_g = 1 - 0.287 ln(g),
// s = 0.07 for w <= wp and 0.09 above (DNV-RP-C205).
double JonswapDensity(double omega_radps, double hs_m, double tp_s, double gamma) noexcept;
// S(omega) of any spectrum [m^2 s/rad].
double SpectralDensity(const WaveSpectrum& spectrum, double omega_radps) noexcept;

// m_n over [omega_lo, omega_hi]: composite Simpson (nodes at the JONSWAP peak, where the width
// parameter jumps) for the parametric spectra, exact for a table (piecewise linear).
double SpectralMoment(const WaveSpectrum& spectrum, int n, double omega_lo_radps,
                      double omega_hi_radps);
// m_n over (0, inf) for n <= 3 (the omega^-5 tail is integrated analytically); +inf for n >= 4.
// For a table: over the table's range.
double SpectralMoment(const WaveSpectrum& spectrum, int n);

// The frequency range a realisation covers by default: [0.5 wp, 8 wp] for the parametric spectra
// (below 0.5 wp lies 2e-9 of m0; above 8 wp 0.03 % of m0 and 1.8 % of m2, i.e. Tz 0.9 % longer
// for JONSWAP Hs 2.5 m Tp 7 s), the table's range for a table.
struct FrequencyRange {
  double lo_radps = 0.0;
  double hi_radps = 0.0;
};
FrequencyRange DefaultFrequencyRange(const WaveSpectrum& spectrum) noexcept;

// Zero-crossing period Tz = 2 pi sqrt(m0 / m2) of the spectrum over (0, inf) (table: its range).
double SpectralTz(const WaveSpectrum& spectrum);

// Empty when valid, else what is wrong (Hs, Tp > 0; 1 <= gamma <= 20 or 0; table: at least two
// strictly ascending non-negative frequencies, finite non-negative densities, some positive).
std::string ValidateSpectrum(const WaveSpectrum& spectrum);

}  // namespace liftsim
