#include "liftsim/rt_core/waves/spreading.h"

#include <cmath>
#include <sstream>

#include "liftsim/rt_core/waves/det_math.h"

namespace liftsim {
namespace {

// Wraps an angle into [-pi, pi).
double WrapAngle(double a) {
  const double turns = std::floor((a + kPi) / kTwoPi);
  return a - turns * kTwoPi;
}

double Support(SpreadingKind kind) {
  return kind == SpreadingKind::kCosN ? 0.5 * kPi : kPi;
}

// Unnormalised shape; cos^p as exp(p ln cos), zero where cos <= 0.
double Shape(SpreadingKind kind, double exponent, double theta) {
  double c = 0.0;
  double p = exponent;
  if (kind == SpreadingKind::kCos2s) {
    if (std::fabs(theta) > kPi) return 0.0;
    c = DetCos(0.5 * theta);
    p = 2.0 * exponent;
  } else {
    if (std::fabs(theta) > 0.5 * kPi) return 0.0;
    c = DetCos(theta);
  }
  if (!(c > 0.0)) return 0.0;
  return DetPow(c, p);
}

}  // namespace

DirectionalSpreading LongCrested(double direction_rad) {
  DirectionalSpreading d;
  d.kind = SpreadingKind::kLongCrested;
  d.mean_direction_rad = direction_rad;
  return d;
}

DirectionalSpreading Cos2sSpreading(double mean_direction_rad, double s, int num_directions) {
  DirectionalSpreading d;
  d.kind = SpreadingKind::kCos2s;
  d.mean_direction_rad = mean_direction_rad;
  d.exponent = s;
  d.num_directions = num_directions;
  return d;
}

DirectionalSpreading CosNSpreading(double mean_direction_rad, double n, int num_directions) {
  DirectionalSpreading d;
  d.kind = SpreadingKind::kCosN;
  d.mean_direction_rad = mean_direction_rad;
  d.exponent = n;
  d.num_directions = num_directions;
  return d;
}

// int_{-pi}^{pi} cos^(2s)(t/2) dt = 2 sqrt(pi) Gamma(s+1/2) / Gamma(s+1);
// int_{-pi/2}^{pi/2} cos^n(t) dt = sqrt(pi) Gamma(n/2+1/2) / Gamma(n/2+1).
double SpreadingNormalisation(SpreadingKind kind, double exponent) noexcept {
  constexpr double kSqrtPi = 1.7724538509055160273;
  switch (kind) {
    case SpreadingKind::kLongCrested:
      return 1.0;
    case SpreadingKind::kCos2s:
      return DetExp(DetLogGamma(exponent + 1.0) - DetLogGamma(exponent + 0.5)) / (2.0 * kSqrtPi);
    case SpreadingKind::kCosN: {
      const double h = 0.5 * exponent;
      return DetExp(DetLogGamma(h + 1.0) - DetLogGamma(h + 0.5)) / kSqrtPi;
    }
  }
  return 0.0;
}

double SpreadingDensity(const DirectionalSpreading& spreading, double beta_rad) noexcept {
  if (spreading.kind == SpreadingKind::kLongCrested) return 0.0;
  const double theta = WrapAngle(beta_rad - spreading.mean_direction_rad);
  return SpreadingNormalisation(spreading.kind, spreading.exponent) *
         Shape(spreading.kind, spreading.exponent, theta);
}

std::string ValidateSpreading(const DirectionalSpreading& spreading) {
  std::ostringstream err;
  if (!std::isfinite(spreading.mean_direction_rad)) {
    err << "spreading: mean direction must be finite; ";
  }
  if (spreading.kind == SpreadingKind::kLongCrested) return err.str();
  if (!(spreading.exponent > 0.0) || !(spreading.exponent <= 1000.0)) {
    err << "spreading: exponent must be in (0, 1000]; ";
  }
  if (spreading.num_directions < 1) err << "spreading: needs at least one direction; ";
  if (!(spreading.half_width_rad >= 0.0) ||
      spreading.half_width_rad > Support(spreading.kind) + 1e-12) {
    err << "spreading: half width must be in [0, " << Support(spreading.kind) << "] rad; ";
  }
  return err.str();
}

std::string DiscretiseSpreading(const DirectionalSpreading& spreading,
                                std::vector<DirectionBin>* bins) {
  bins->clear();
  const std::string err = ValidateSpreading(spreading);
  if (!err.empty()) return err;
  const double beta0 = spreading.mean_direction_rad;
  if (spreading.kind == SpreadingKind::kLongCrested || spreading.num_directions == 1) {
    bins->push_back({beta0, 1.0});
    return {};
  }
  const double half =
      spreading.half_width_rad > 0.0 ? spreading.half_width_rad : Support(spreading.kind);
  const int nd = spreading.num_directions;
  const double width = 2.0 * half / nd;
  const double c = SpreadingNormalisation(spreading.kind, spreading.exponent);
  constexpr int kPanels = 256;
  double total = 0.0;
  for (int k = 0; k < nd; ++k) {
    const double t0 = -half + k * width;
    const double h = width / kPanels;
    double sum = 0.0;
    for (int i = 0; i <= kPanels; ++i) {
      const double w = (i == 0 || i == kPanels) ? 1.0 : (i % 2 != 0 ? 4.0 : 2.0);
      sum += w * Shape(spreading.kind, spreading.exponent, t0 + i * h);
    }
    const double weight = c * sum * h / 3.0;
    if (weight < 1e-6) continue;
    bins->push_back({beta0 + t0 + 0.5 * width, weight});
    total += weight;
  }
  for (DirectionBin& b : *bins)
    b.weight /= total;
  return {};
}

}  // namespace liftsim
