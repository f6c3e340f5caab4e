#include "liftsim/scenarios/hydro/rao.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "text_file.h"

namespace liftsim::scenarios::hydro {

using internal::Num;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct Bracket {
  std::size_t lo = 0;
  std::size_t hi = 0;
  double t = 0.0;  // value = (1 - t) v[lo] + t v[hi]
};

// Bracketing interval of x in an ascending grid; nullopt outside [g.front(), g.back()].
std::optional<Bracket> FindBracket(const std::vector<double>& g, double x) {
  if (g.empty()) return std::nullopt;
  const double tol = 1e-12 * std::max(1.0, std::abs(g.back()));
  if (x < g.front() - tol || x > g.back() + tol) return std::nullopt;
  if (g.size() == 1) return Bracket{0, 0, 0.0};
  x = std::clamp(x, g.front(), g.back());
  auto it = std::upper_bound(g.begin(), g.end(), x);
  std::size_t hi = static_cast<std::size_t>(it - g.begin());
  if (hi >= g.size()) hi = g.size() - 1;
  const std::size_t lo = hi - 1;
  const double span = g[hi] - g[lo];
  return Bracket{lo, hi, span > 0.0 ? (x - g[lo]) / span : 0.0};
}

std::string RangeText(const std::vector<double>& g, double scale, const char* unit) {
  return Num(g.front() * scale) + ".." + Num(g.back() * scale) + " " + unit;
}

// Heading bracket with the wrap rules of rao.h. Interpolation weight t between lo and hi.
std::optional<Bracket> FindHeadingBracket(const std::vector<double>& h, double beta) {
  const std::size_t n = h.size();
  if (n == 0) return std::nullopt;
  const double tol = 1e-9;
  // Reduce beta into [h0, h0 + 2 pi).
  double b = std::fmod(beta - h[0], kTwoPi);
  if (b < 0.0) b += kTwoPi;
  if (b > kTwoPi - tol) b = 0.0;
  b += h[0];
  if (n == 1) {
    if (std::abs(b - h[0]) <= tol) return Bracket{0, 0, 0.0};
    return std::nullopt;
  }
  if (b <= h[n - 1] + tol) return FindBracket(h, std::min(b, h[n - 1]));
  // In the gap between the last heading and the first + 2 pi.
  double widest = 0.0;
  for (std::size_t i = 1; i < n; ++i)
    widest = std::max(widest, h[i] - h[i - 1]);
  const double gap = h[0] + kTwoPi - h[n - 1];
  if (gap > widest * (1.0 + 1e-6) + tol) return std::nullopt;
  return Bracket{n - 1, 0, gap > 0.0 ? (b - h[n - 1]) / gap : 0.0};
}

Result<Complex6> InterpolateTable(const HydroDatabase& db, const std::vector<double>& omega,
                                  const std::vector<double>& heading,
                                  const std::vector<Complex6>& values, double w, double beta,
                                  const char* what) {
  if (omega.empty() || heading.empty() || values.size() != omega.size() * heading.size()) {
    return HydroError{db.source, 0, std::string("the database has no ") + what};
  }
  const auto fb = FindBracket(omega, w);
  if (!fb) {
    return HydroError{db.source, 0,
                      "frequency " + Num(w) + " rad/s is outside the " + what + " data (" +
                          RangeText(omega, 1.0, "rad/s") + ")"};
  }
  const auto hb = FindHeadingBracket(heading, beta);
  if (!hb) {
    return HydroError{db.source, 0,
                      "heading " + Num(beta * kRadToDeg) + " deg is outside the " + what +
                          " headings (" + RangeText(heading, kRadToDeg, "deg") + ")"};
  }
  const std::size_t nh = heading.size();
  auto at = [&](std::size_t i, std::size_t j) -> const Complex6& { return values[i * nh + j]; };
  Complex6 out{};
  for (int k = 0; k < 6; ++k) {
    const auto lo = (1.0 - hb->t) * at(fb->lo, hb->lo)[k] + hb->t * at(fb->lo, hb->hi)[k];
    const auto hi = (1.0 - hb->t) * at(fb->hi, hb->lo)[k] + hb->t * at(fb->hi, hb->hi)[k];
    out[k] = (1.0 - fb->t) * lo + fb->t * hi;
  }
  return out;
}

}  // namespace

Result<RadiationAt> InterpolateRadiation(const HydroDatabase& db, double omega_radps) {
  if (db.omega_radps.empty() || db.added_mass.size() != db.omega_radps.size() ||
      db.damping.size() != db.omega_radps.size()) {
    return HydroError{db.source, 0, "the database has no added mass and damping"};
  }
  const auto fb = FindBracket(db.omega_radps, omega_radps);
  if (!fb) {
    return HydroError{db.source, 0,
                      "frequency " + Num(omega_radps) +
                          " rad/s is outside the added mass and damping data (" +
                          RangeText(db.omega_radps, 1.0, "rad/s") + ")"};
  }
  RadiationAt out;
  out.added_mass = (1.0 - fb->t) * db.added_mass[fb->lo] + fb->t * db.added_mass[fb->hi];
  out.damping = (1.0 - fb->t) * db.damping[fb->lo] + fb->t * db.damping[fb->hi];
  return out;
}

Result<Complex6> InterpolateExcitation(const HydroDatabase& db, double omega_radps,
                                       double heading_rad) {
  return InterpolateTable(db, db.excitation_omega_radps, db.excitation_heading_rad, db.excitation,
                          omega_radps, heading_rad, "wave excitation");
}

Result<Complex6> InterpolateSourceRao(const HydroDatabase& db, double omega_radps,
                                      double heading_rad) {
  return InterpolateTable(db, db.rao_omega_radps, db.rao_heading_rad, db.motion_rao, omega_radps,
                          heading_rad, "motion RAO");
}

Result<Complex6> SolveMotionRao(const HydroDatabase& db, double omega_radps, double heading_rad,
                                const Mat6& extra_damping) {
  if (!(omega_radps > 0.0) || !std::isfinite(omega_radps)) {
    return HydroError{db.source, 0, "frequency must be positive, got " + Num(omega_radps)};
  }
  if (!db.has_mass) return HydroError{db.source, 0, "the database has no mass matrix"};
  if (!db.has_restoring) return HydroError{db.source, 0, "the database has no restoring matrix"};
  auto radiation = InterpolateRadiation(db, omega_radps);
  if (!radiation) return radiation.error();
  auto force = InterpolateExcitation(db, omega_radps, heading_rad);
  if (!force) return force.error();
  const double w = omega_radps;
  using Mat6c = Eigen::Matrix<std::complex<double>, 6, 6>;
  using Vec6c = Eigen::Matrix<std::complex<double>, 6, 1>;
  Mat6c z =
      (-w * w * (db.mass + radiation->added_mass) + db.restoring).cast<std::complex<double>>();
  z += std::complex<double>(0.0, w) *
       (radiation->damping + extra_damping).cast<std::complex<double>>();
  Vec6c x;
  for (int k = 0; k < 6; ++k)
    x(k) = (*force)[k];
  const Eigen::FullPivLU<Mat6c> lu(z);
  if (!lu.isInvertible()) {
    return HydroError{db.source, 0, "the motion equations are singular at " + Num(w) + " rad/s"};
  }
  const Vec6c xi = lu.solve(x);
  Complex6 out;
  for (int k = 0; k < 6; ++k) {
    if (!std::isfinite(xi(k).real()) || !std::isfinite(xi(k).imag())) {
      return HydroError{db.source, 0, "the RAO solution is not finite at " + Num(w) + " rad/s"};
    }
    out[k] = xi(k);
  }
  return out;
}

double WaveNumber(double omega_radps, double gravity_mps2, double depth_m) {
  const double k_deep = omega_radps * omega_radps / gravity_mps2;
  if (!std::isfinite(depth_m)) return k_deep;
  // Newton on f(k) = g k tanh(k h) - w^2 from the deep-water value (f is convex and increasing).
  double k = std::max(k_deep, omega_radps / std::sqrt(gravity_mps2 * depth_m));
  for (int i = 0; i < 100; ++i) {
    const double th = std::tanh(k * depth_m);
    const double f = gravity_mps2 * k * th - omega_radps * omega_radps;
    const double df = gravity_mps2 * (th + k * depth_m * (1.0 - th * th));
    const double step = f / df;
    k -= step;
    if (std::abs(step) <= 1e-15 * k) break;
  }
  return k;
}

}  // namespace liftsim::scenarios::hydro
