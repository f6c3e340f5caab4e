#pragma once
// Directional spreading D(beta) of a short-crested sea [1/rad], normalised so that its integral
// over its support is 1, and its discretisation into equal-width direction bins.
//
// beta is the direction the waves travel, from +x of W counter-clockwise (DESIGN.md), beta0 the
// mean direction, theta = beta - beta0 wrapped into [-pi, pi):
//   cos-2s: D = C(s) cos^(2s)(theta / 2) for |theta| <= pi,
//           C(s) = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2));
//   cos^n:  D = C(n) cos^n(theta) for |theta| <= pi/2,
//           C(n) = Gamma(n/2 + 1) / (sqrt(pi) Gamma(n/2 + 1/2));
// and zero outside. Long-crested is the degenerate case D = delta(theta): one direction.

#include <string>
#include <vector>

namespace liftsim {

enum class SpreadingKind { kLongCrested, kCos2s, kCosN };

struct DirectionalSpreading {
  SpreadingKind kind = SpreadingKind::kLongCrested;
  double mean_direction_rad = 0.0;  // beta0
  double exponent = 0.0;            // s (cos-2s) or n (cos^n), > 0
  // Discretisation: num_directions equal-width bins over [beta0 - w, beta0 + w], w = half_width_rad
  // (0 selects the support: pi for cos-2s, pi/2 for cos^n). An odd count puts a bin centre on
  // beta0. Ignored for long-crested seas.
  int num_directions = 1;
  double half_width_rad = 0.0;
};

// Convenience constructors.
DirectionalSpreading LongCrested(double direction_rad);
DirectionalSpreading Cos2sSpreading(double mean_direction_rad, double s, int num_directions);
DirectionalSpreading CosNSpreading(double mean_direction_rad, double n, int num_directions);

// C(s) or C(n) above (by DetLogGamma); 1 for long-crested.
double SpreadingNormalisation(SpreadingKind kind, double exponent) noexcept;
// D(beta) [1/rad]; 0 for long-crested (a delta, not a density).
double SpreadingDensity(const DirectionalSpreading& spreading, double beta_rad) noexcept;

// One direction bin: its centre and the fraction of the energy it carries.
struct DirectionBin {
  double direction_rad = 0.0;
  double weight = 0.0;
};

// Bins of equal width; weight_k = int_bin D dbeta (Simpson, 256 panels per bin), bins with weight
// below 1e-6 dropped, the rest renormalised to sum to 1 (so a truncated half-width keeps m0).
// Long-crested: one bin at beta0 with weight 1. Returns an error message or empty.
std::string DiscretiseSpreading(const DirectionalSpreading& spreading,
                                std::vector<DirectionBin>* bins);

std::string ValidateSpreading(const DirectionalSpreading& spreading);

}  // namespace liftsim
