#include "liftsim/rt_core/radiation/radiation_model.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>

namespace liftsim {
namespace {

using Cd = std::complex<double>;

// The lowest irregular frequency of a pair, or +inf. At an irregular frequency of a panel code the
// added mass jumps while the damping hardly moves, whereas a physical resonance moves both alike
// (they are a Hilbert-transform pair): a point where the second difference of w A(w) exceeds
// `threshold` times the largest second difference of B(w) within +-2 points, and 1 % of
// max |K(iw)|, is taken as irregular.
double LowestIrregularFrequency(const PairSeries& s, double a_inf, double threshold) {
  const int n = static_cast<int>(s.omega.size());
  double scale = 0.0;
  for (int k = 0; k < n; ++k) {
    scale = std::max(scale, std::abs(Cd(s.b[k], s.omega[k] * (s.a[k] - a_inf))));
  }
  auto d2 = [&](const std::vector<double>& v, int k, bool times_w) {
    auto f = [&](int m) { return times_w ? s.omega[m] * (v[m] - a_inf) : v[m]; };
    return std::abs(f(k - 1) - 2.0 * f(k) + f(k + 1));
  };
  for (int k = 3; k + 3 < n; ++k) {
    const double da = d2(s.a, k, true);
    double db = 0.0;
    for (int m = k - 2; m <= k + 2; ++m)
      db = std::max(db, d2(s.b, m, false));
    if (da > threshold * db && da > 0.01 * scale) return s.omega[k];
  }
  return std::numeric_limits<double>::infinity();
}

void AppendTermBlock(const ModalTerm& t, int offset, int row, int col, Eigen::MatrixXd* a,
                     Eigen::MatrixXd* b, Eigen::MatrixXd* c) {
  if (t.is_pair()) {
    (*a)(offset, offset) = t.re;
    (*a)(offset, offset + 1) = t.im;
    (*a)(offset + 1, offset) = -t.im;
    (*a)(offset + 1, offset + 1) = t.re;
    (*b)(offset, col) = 2.0;
    (*c)(row, offset) = t.c1;
    (*c)(row, offset + 1) = t.c2;
  } else {
    (*a)(offset, offset) = t.re;
    (*b)(offset, col) = 1.0;
    (*c)(row, offset) = t.c1;
  }
}

}  // namespace

int RadiationSystem::num_states() const {
  int n = 0;
  for (const RadiationPair& p : pairs)
    n += p.k.order();
  return n;
}

CMat6 RadiationSystem::FrequencyResponse(double omega_radps) const {
  CMat6 k = CMat6::Zero();
  for (const RadiationPair& p : pairs)
    k(p.row, p.col) += p.k.Evaluate(Cd(0.0, omega_radps));
  return k;
}

void RealiseStateSpace(const RadiationSystem& system, Eigen::MatrixXd* a, Eigen::MatrixXd* b,
                       Eigen::MatrixXd* c) {
  const int n = system.num_states();
  *a = Eigen::MatrixXd::Zero(n, n);
  *b = Eigen::MatrixXd::Zero(n, 6);
  *c = Eigen::MatrixXd::Zero(6, n);
  int offset = 0;
  for (const RadiationPair& p : system.pairs) {
    for (const ModalTerm& t : p.k.terms) {
      AppendTermBlock(t, offset, p.row, p.col, a, b, c);
      offset += t.states();
    }
  }
}

std::string RadiationSystemFromStateSpace(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                          const Eigen::MatrixXd& c, RadiationSystem* out,
                                          double rel_tol) {
  const Eigen::Index n = a.rows();
  if (a.cols() != n || b.rows() != n || b.cols() != 6 || c.rows() != 6 || c.cols() != n) {
    return "state-space model: A must be n x n, B n x 6, C 6 x n";
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, true);
  if (es.info() != Eigen::Success) return "state-space model: eigendecomposition failed";
  const Eigen::MatrixXcd v = es.eigenvectors();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(v);
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(v);
  const double cond = svd.singularValues()(0) / svd.singularValues()(n - 1);
  if (!(cond < 1e12)) return "state-space model: A is not diagonalisable (defective eigenvalues)";
  const Eigen::MatrixXcd bt = lu.solve(b.cast<Cd>());  // modal input matrix
  const Eigen::MatrixXcd ct = c.cast<Cd>() * v;        // modal output matrix
  double max_res = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j)
        max_res = std::max(max_res, std::abs(ct(i, k) * bt(k, j)));
    }
  }
  RadiationSystem sys;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      RadiationPair pair{i, j, {}};
      for (Eigen::Index k = 0; k < n; ++k) {
        const Cd lambda = es.eigenvalues()(k);
        if (!(lambda.real() < 0.0)) return "state-space model: A has an eigenvalue with Re >= 0";
        const Cd r = ct(i, k) * bt(k, j);
        if (std::abs(r) <= rel_tol * max_res) continue;
        const double mag = std::abs(lambda);
        if (std::abs(lambda.imag()) <= 1e-12 * mag) {
          pair.k.terms.push_back({lambda.real(), 0.0, r.real(), 0.0});
        } else if (lambda.imag() > 0.0) {
          pair.k.terms.push_back({lambda.real(), lambda.imag(), r.real(), r.imag()});
        }
      }
      if (!pair.k.terms.empty()) sys.pairs.push_back(pair);
    }
  }
  *out = sys;
  return {};
}

std::string RadiationFitReport::Summary() const {
  std::string s;
  char line[512];
  for (const RadiationPairReport& p : pairs) {
    if (!p.fitted) {
      std::snprintf(line, sizeof line, "K%d%d: skipped (max |B| %.4g)\n", p.row + 1, p.col + 1,
                    p.max_damping);
    } else {
      std::snprintf(line, sizeof line,
                    "K%d%d: order %d, error %.4f, %d points %.3g..%.3g rad/s (A %.3g..%.3g), "
                    "irregular %.3g, passive %s%s",
                    p.row + 1, p.col + 1, p.order, p.error, p.points, p.omega_fit_min,
                    p.omega_fit_max, p.omega_fit_min_im, p.omega_fit_max_im, p.omega_irregular,
                    p.passive ? "yes" : "no",
                    p.passivity_rounds > 0 ? " (residues perturbed)" : "");
      s += line;
      line[0] = '\0';
      if (p.low_frequency_replaced > 0 || p.low_frequency_points > 0) {
        std::snprintf(line, sizeof line,
                      "; causal Im K of B at the %d lowest frequencies, %d points below",
                      p.low_frequency_replaced, p.low_frequency_points);
        s += line;
        line[0] = '\0';
      }
      if (p.extra_pole_pairs > 0 || p.error_final != p.error) {
        std::snprintf(line, sizeof line, "; coupled passivity: +%d pole pairs, error -> %.4f",
                      p.extra_pole_pairs, p.error_final);
        s += line;
      }
      std::snprintf(line, sizeof line, "\n");
    }
    s += line;
  }
  std::snprintf(line, sizeof line, "states: %d%s\n", num_states,
                a_inf_estimated ? ", A_inf estimated (Ogilvie)" : "");
  s += line;
  if (passivity_terms > 0 || passivity_rejected) {
    std::snprintf(line, sizeof line,
                  "coupled passivity: worst damping eigenvalue %.3g as fitted; %s %d band-pass "
                  "damping terms (at most %.3g of the DOF's peak damping)%s\n",
                  min_damping_as_fitted,
                  !passivity_rejected  ? "with"
                  : residues_perturbed ? "band-pass correction refused: would need"
                                       : "NOT corrected: would need",
                  passivity_terms_needed, passivity_max_added,
                  passivity_rejected && !residues_perturbed ? ", NOT PASSIVE" : "");
    s += line;
  }
  if (residues_perturbed || residue_perturbation_rejected) {
    if (residues_perturbed) {
      std::snprintf(line, sizeof line,
                    "coupled passivity by residue perturbation: %d pairs, +%d pole pairs, %d "
                    "iterations, %d cuts; worst damping eigenvalue over %.3g..%.3g rad/s %.3g "
                    "-> %.3g; fit errors +%.4f at most; damping changed by at most %.3g at "
                    "the data's frequencies, %.3g between them, %.3g outside their range (of "
                    "sqrt(peak_i peak_j))\n",
                    perturbed_pairs, extra_pole_pairs, residue_iterations, residue_cuts,
                    residue_check_lo, residue_check_hi, residue_min_damping_as_fitted,
                    min_damping_final, residue_max_error_increase, residue_max_change_at_data,
                    residue_max_change_in_data, residue_max_change_outside);
    } else {
      std::snprintf(line, sizeof line,
                    "coupled passivity by residue perturbation NOT applied: %s, NOT PASSIVE\n",
                    residue_message.c_str());
    }
    s += line;
  }
  return s;
}

namespace {

// dK(s) = eps 2 zeta w s / (s^2 + 2 zeta w s + w^2) as one modal pair: poles a, conj(a) with
// a = -zeta w + i w sqrt(1 - zeta^2), residue r = eps 2 zeta w a / (a - conj(a)) at a.
ModalTerm BandPassDamping(double eps, double omega, double zeta) {
  const Cd a(-zeta * omega, omega * std::sqrt(1.0 - zeta * zeta));
  const Cd r = eps * 2.0 * zeta * omega * a / (a - std::conj(a));
  ModalTerm t;
  t.re = a.real();
  t.im = a.imag();
  t.c1 = r.real();
  t.c2 = r.imag();
  return t;
}

// Re of that term over eps at nu = x omega: (2 zeta x)^2 / ((1 - x^2)^2 + (2 zeta x)^2), 1 at
// x = 1, ~ (2 zeta x)^2 below, ~ (2 zeta / x)^2 above.
double BandPassShape(double x, double zeta) {
  const double q = 2.0 * zeta * x;
  return q * q / ((1.0 - x * x) * (1.0 - x * x) + q * q);
}

// The checks' grid, sorted: log-spaced 1e-3..1e3 rad/s plus the frequencies of the poles.
std::vector<double> SystemCheckGrid(const RadiationSystem& sys, double lo, double hi, int points) {
  std::vector<double> grid(static_cast<std::size_t>(std::max(points, 2)));
  for (std::size_t k = 0; k < grid.size(); ++k) {
    grid[k] = lo * std::pow(hi / lo, static_cast<double>(k) / static_cast<double>(grid.size() - 1));
  }
  for (const RadiationPair& p : sys.pairs) {
    for (const ModalTerm& t : p.k.terms) {
      if (t.is_pair()) grid.push_back(t.im);
    }
  }
  std::sort(grid.begin(), grid.end());
  return grid;
}

// Smallest eigenvalue of a Hermitian h over the DOFs with s_i > 0 (a DOF without damping has a
// zero row in S Re K S: an exact zero eigenvalue that says nothing). All six: the 6x6 solver.
double MinEigenvalueDamped(const CMat6& h, const Vec6& s) {
  int idx[6];
  int m = 0;
  for (int i = 0; i < 6; ++i) {
    if (s(i) > 0.0) idx[m++] = i;
  }
  if (m == 6) {
    return Eigen::SelfAdjointEigenSolver<CMat6>(h, Eigen::EigenvaluesOnly).eigenvalues()(0);
  }
  if (m == 0) return 0.0;
  Eigen::MatrixXcd sub(m, m);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b)
      sub(a, b) = h(idx[a], idx[b]);
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(sub, Eigen::EigenvaluesOnly)
      .eigenvalues()(0);
}

// Smallest eigenvalue of S Re K(iw) S (over the damped DOFs).
double ScaledMinDamping(const RadiationSystem& sys, const Vec6& s, double omega) {
  const CMat6 k = sys.FrequencyResponse(omega);
  const CMat6 h = s.asDiagonal() * (0.5 * (k + k.adjoint())) * s.asDiagonal();
  return MinEigenvalueDamped(h, s);
}

// See RadiationFitOptions::enforce_coupled_passivity. In each round, at the worst frequency w_w of
// the checks, the negative band is the run of grid frequencies around w_w where the smallest
// eigenvalue lambda(w) of the scaled damping matrix is < 0. Adding eps g(w / w_b) to the scaled
// diagonal of a DOF carrying a share |v_i|^2 of the eigenvector (g: BandPassShape) lifts lambda by
// about eps g |v_i|^2, so eps = 1.2 max_band(-lambda(w) / g(w / w_b)) / |v_i|^2 fixes the band
// with some margin (first order only: the next round mops up). The band of the barge's
// near-singular couplings reaches below 1e-3 rad/s (Re K ~ w^2 M0 with M0 indefinite) or beyond
// 1e3 rad/s (~ M_inf / w^2): lambda and g scale alike there, so the ratio, and eps, stay finite.
// (A first version placed a term at w_w with eps proportional to the deficit there: it chased
// the tails down to 0.017 rad/s and up to 21 rad/s for 12 rounds, 24 terms, and still failed.)
// The centre w_b is the one of w_w x 2^(k/2), k = -2..2, needing the smallest eps.
}  // namespace

void EnforceCoupledPassivity(int max_rounds, double max_added, RadiationSystem* sys,
                             RadiationFitReport* rep) {
  constexpr double kZeta = 0.5;
  constexpr double kLo = 1e-3;
  constexpr double kHi = 1e3;
  constexpr int kPoints = 4000;
  RadiationChecks checks = CheckRadiationSystem(*sys, kLo, kHi, kPoints);
  rep->min_damping_as_fitted = rep->min_damping_final = checks.min_damping_relative;
  if (checks.passive) return;
  const RadiationSystem as_fitted = *sys;
  // The scale of the checks (S = diag(1 / sqrt(max_w Re K_ii))) of the system as fitted, kept
  // for the rounds (definiteness does not depend on it); eps in scaled units is eps * peak_i.
  const std::vector<double> grid0 = SystemCheckGrid(*sys, kLo, kHi, kPoints);
  Vec6 peak = Vec6::Zero();
  for (double w : grid0) {
    const CMat6 k = sys->FrequencyResponse(w);
    for (int i = 0; i < 6; ++i)
      peak(i) = std::max(peak(i), k(i, i).real());
  }
  Vec6 scale = Vec6::Zero();
  for (int i = 0; i < 6; ++i)
    scale(i) = peak(i) > 0.0 ? 1.0 / std::sqrt(peak(i)) : 0.0;
  std::vector<std::vector<ModalTerm>> added(6);
  for (int round = 0; round < max_rounds && !checks.passive; ++round) {
    std::vector<double> grid = SystemCheckGrid(*sys, kLo, kHi, kPoints);
    grid.insert(std::upper_bound(grid.begin(), grid.end(), checks.worst_omega),
                checks.worst_omega);  // the refined minimum
    std::vector<double> lambda(grid.size());
    for (std::size_t g = 0; g < grid.size(); ++g)
      lambda[g] = ScaledMinDamping(*sys, scale, grid[g]);
    const std::size_t worst =
        static_cast<std::size_t>(std::min_element(lambda.begin(), lambda.end()) - lambda.begin());
    if (!(lambda[worst] < 0.0)) break;  // only a diagonal pair's own dip (reported, not fixed)
    const double w_w = grid[worst];
    std::size_t lo = worst;
    std::size_t hi = worst;
    while (lo > 0 && lambda[lo - 1] < 0.0)
      --lo;
    while (hi + 1 < grid.size() && lambda[hi + 1] < 0.0)
      ++hi;
    // The DOFs: the dominant one (largest |v_i|) of every eigenvector at w_w whose eigenvalue is
    // at least half the worst (the barge's surge-pitch and sway-roll pairs are degenerate: both
    // at once). Damping added to that DOF alone lifts the eigenvalue by about eps g |v_i|^2:
    // eps is divided by the smallest such |v_i|^2. Adding to every DOF of the eigenvector
    // instead needs less in each (eps g), but for the barge it puts 0.56 % more pitch and roll
    // damping right at their resonance (0.77 rad/s, where the surge-pitch deficit is): free
    // decay against the convolution went from 0.74 % to 1.10 % RMS; on surge and sway alone it
    // is 0.72 %.
    const CMat6 k = sys->FrequencyResponse(w_w);
    const CMat6 h = scale.asDiagonal() * (0.5 * (k + k.adjoint())) * scale.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<CMat6> es(h);
    bool in_d[6] = {};
    double weight = 1.0;
    for (int e = 0; e < 6; ++e) {
      if (!(es.eigenvalues()(e) <= 0.5 * es.eigenvalues()(0))) continue;
      int dom = 0;
      for (int i = 1; i < 6; ++i) {
        if (std::abs(es.eigenvectors()(i, e)) > std::abs(es.eigenvectors()(dom, e))) dom = i;
      }
      if (!(peak(dom) > 0.0)) continue;
      in_d[dom] = true;
      weight = std::min(weight, std::norm(es.eigenvectors()(dom, e)));
    }
    double best_eps = std::numeric_limits<double>::infinity();
    double best_wb = w_w;
    for (int m = -2; m <= 2; ++m) {
      const double wb = w_w * std::pow(2.0, 0.5 * m);
      double need = 0.0;
      for (std::size_t g = lo; g <= hi; ++g)
        need = std::max(need, -lambda[g] / BandPassShape(grid[g] / wb, kZeta));
      if (need < best_eps) {
        best_eps = need;
        best_wb = wb;
      }
    }
    const double eps = 1.2 * best_eps / weight;
    for (int i = 0; i < 6; ++i) {
      if (!in_d[i]) continue;
      for (RadiationPair& p : sys->pairs) {
        if (p.row == i && p.col == i) {
          const ModalTerm t = BandPassDamping(eps * peak(i), best_wb, kZeta);
          p.k.terms.push_back(t);
          added[static_cast<std::size_t>(i)].push_back(t);
          ++rep->passivity_terms;
          ++rep->passivity_terms_needed;
          break;
        }
      }
    }
    checks = CheckRadiationSystem(*sys, kLo, kHi, kPoints);
  }
  rep->min_damping_final = checks.min_damping_relative;
  // The largest added damping over the frequencies, relative to the DOF's peak as fitted.
  for (int i = 0; i < 6; ++i) {
    if (added[static_cast<std::size_t>(i)].empty()) continue;
    RationalModel dk;
    dk.terms = added[static_cast<std::size_t>(i)];
    for (double w : SystemCheckGrid(*sys, kLo, kHi, kPoints)) {
      rep->passivity_max_added =
          std::max(rep->passivity_max_added, dk.Evaluate(Cd(0.0, w)).real() / peak(i));
    }
  }
  // Too large a correction is not a small fix of the fit but a different model (the supply
  // vessel's deficit lies below its data, where a coupling's extrapolation needs more than
  // twice the roll peak): then the system stays as fitted, and the report says so.
  if (rep->passivity_max_added > max_added || !checks.passive) {
    *sys = as_fitted;
    rep->passivity_rejected = true;
    rep->passivity_terms = 0;
    rep->min_damping_final = rep->min_damping_as_fitted;
  }
}

namespace {

// Lawson-Hanson non-negative least squares: min ||e u - f|| subject to u >= 0. An index whose
// least-squares value comes out non-positive right after it entered the passive set (rounding;
// impossible in exact arithmetic) is blocked until the solution next changes, so the method cannot
// cycle; the iteration count is capped as well.
bool Nnls(const Eigen::MatrixXd& e, const Eigen::VectorXd& f, Eigen::VectorXd* u_out) {
  const Eigen::Index n = e.cols();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  std::vector<char> passive(static_cast<std::size_t>(n), 0);
  std::vector<char> blocked(static_cast<std::size_t>(n), 0);
  const double tol = 1e-13 * e.norm() * f.norm();
  const int cap = 3 * static_cast<int>(n) + 50;
  for (int outer = 0; outer < cap; ++outer) {
    const Eigen::VectorXd w = e.transpose() * (f - e * u);
    Eigen::Index t = -1;
    double best = tol;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!passive[j] && !blocked[j] && w(j) > best) {
        best = w(j);
        t = j;
      }
    }
    if (t < 0) {
      *u_out = u;
      return true;
    }
    passive[t] = 1;
    for (int inner = 0; inner < cap; ++inner) {
      std::vector<Eigen::Index> p;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (passive[j]) p.push_back(j);
      }
      Eigen::MatrixXd ep(e.rows(), static_cast<Eigen::Index>(p.size()));
      for (std::size_t q = 0; q < p.size(); ++q)
        ep.col(static_cast<Eigen::Index>(q)) = e.col(p[q]);
      const Eigen::VectorXd zp = ep.colPivHouseholderQr().solve(f);
      bool positive = true;
      for (Eigen::Index q = 0; q < zp.size(); ++q)
        positive = positive && zp(q) > 0.0;
      if (positive) {
        for (std::size_t q = 0; q < p.size(); ++q)
          u(p[q]) = zp(static_cast<Eigen::Index>(q));
        std::fill(blocked.begin(), blocked.end(), 0);
        break;
      }
      if (inner == 0) {
        const auto at = std::find(p.begin(), p.end(), t) - p.begin();
        if (!(zp(at) > 0.0)) {  // the entering index itself: rounding, not a constraint
          passive[t] = 0;
          blocked[t] = 1;
          break;
        }
      }
      // Step from u towards z until the first passive value reaches zero; it leaves the set.
      double alpha = 1.0;
      Eigen::Index leaving = -1;
      for (std::size_t q = 0; q < p.size(); ++q) {
        const double z = zp(static_cast<Eigen::Index>(q));
        if (z <= 0.0) {
          const double a = u(p[q]) / (u(p[q]) - z);
          if (leaving < 0 || a < alpha) {
            alpha = a;
            leaving = p[q];
          }
        }
      }
      for (std::size_t q = 0; q < p.size(); ++q)
        u(p[q]) += alpha * (zp(static_cast<Eigen::Index>(q)) - u(p[q]));
      if (leaving >= 0) u(leaving) = 0.0;
      for (Eigen::Index j : p) {
        if (u(j) <= 0.0) {
          u(j) = 0.0;
          passive[j] = 0;
        }
      }
      std::fill(blocked.begin(), blocked.end(), 0);
    }
  }
  return false;
}

// Least-distance programming (Lawson-Hanson): min ||z|| subject to g z >= h, through the NNLS
// problem min ||[g^T; h^T] u - e_{n+1}||, u >= 0, whose residual r gives z = -r_{1..n} / r_{n+1}
// (r = 0: infeasible).
bool Ldp(const Eigen::MatrixXd& g, const Eigen::VectorXd& h, Eigen::VectorXd* z) {
  const Eigen::Index n = g.cols();
  Eigen::MatrixXd e(n + 1, g.rows());
  e.topRows(n) = g.transpose();
  e.row(n) = h.transpose();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n + 1);
  f(n) = 1.0;
  Eigen::VectorXd u;
  if (!Nnls(e, f, &u)) return false;
  const Eigen::VectorXd r = e * u - f;
  if (!(std::abs(r(n)) > 1e-12)) return false;
  *z = -r.head(n) / r(n);
  return z->allFinite();
}

// sqrt(sum |K(iw_k) - K_k|_W^2 / sum |K_k|_W^2), as the fit's own error.
double PairDataError(const RationalModel& m, const RadiationPairData& d) {
  double num = 0.0;
  double den = 0.0;
  for (std::size_t r = 0; r < d.omega.size(); ++r) {
    const double wr = r < d.weights.re.size() ? d.weights.re[r] : 1.0;
    const double wi = r < d.weights.im.size() ? d.weights.im[r] : 1.0;
    const Cd e = m.Evaluate(Cd(0.0, d.omega[r])) - d.k[r];
    num += wr * wr * e.real() * e.real() + wi * wi * e.imag() * e.imag();
    den += wr * wr * d.k[r].real() * d.k[r].real() + wi * wi * d.k[r].imag() * d.k[r].imag();
  }
  return den > 0.0 ? std::sqrt(num / den) : std::sqrt(num);
}

// One pair whose residues are perturbed. Its residues x (n of them, for `poles`) are
// x = map (t + c), t its part of the least-distance variable: the fit error squared is
// |t|^2 + (the least-squares residual, a constant), K(0) = 0 holds for every t.
struct PerturbedPair {
  const RadiationPairData* data = nullptr;
  RationalModel model;  // the fitted poles, then the extra pairs; residues: the current ones
  int fitted_terms = 0;
  Eigen::MatrixXd map;  // n x (n - 1)
  Eigen::VectorXd c;    // n - 1
  Eigen::Index offset = 0;
  double error_before = 0.0;
};

// Sets up the least-squares structure of one pair: null space of the K(0) = 0 row, the weighted
// data rows normalised by the data's norm, columns scaled to unit norm, a 1e-6 ridge (extra poles
// can be nearly collinear with the fitted ones over the data), QR.
bool SetUpPerturbedPair(PerturbedPair* p) {
  const RadiationPairData& d = *p->data;
  int n = 0;
  for (const ModalTerm& t : p->model.terms)
    n += t.states();
  if (n < 2 || d.omega.empty()) return false;
  std::vector<Cd> phi(static_cast<std::size_t>(n));
  ModalBasis(p->model.terms, Cd(0.0, 0.0), phi.data());
  Eigen::VectorXd g0(n);
  for (int j = 0; j < n; ++j)
    g0(j) = phi[static_cast<std::size_t>(j)].real();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr0(g0);
  const Eigen::MatrixXd q0 = qr0.householderQ();
  const Eigen::MatrixXd null = q0.rightCols(n - 1);
  const Eigen::Index rows = 2 * static_cast<Eigen::Index>(d.omega.size());
  Eigen::MatrixXd a(rows, n);
  Eigen::VectorXd b(rows);
  double den = 0.0;
  for (std::size_t r = 0; r < d.omega.size(); ++r) {
    const double wr = r < d.weights.re.size() ? d.weights.re[r] : 1.0;
    const double wi = r < d.weights.im.size() ? d.weights.im[r] : 1.0;
    ModalBasis(p->model.terms, Cd(0.0, d.omega[r]), phi.data());
    const Eigen::Index row = 2 * static_cast<Eigen::Index>(r);
    for (int j = 0; j < n; ++j) {
      a(row, j) = wr * phi[static_cast<std::size_t>(j)].real();
      a(row + 1, j) = wi * phi[static_cast<std::size_t>(j)].imag();
    }
    b(row) = wr * d.k[r].real();
    b(row + 1) = wi * d.k[r].imag();
    den += b(row) * b(row) + b(row + 1) * b(row + 1);
  }
  if (!(den > 0.0)) return false;
  Eigen::MatrixXd an = a * null / std::sqrt(den);
  const Eigen::VectorXd bn = b / std::sqrt(den);
  Eigen::VectorXd col_scale(n - 1);
  for (Eigen::Index j = 0; j < n - 1; ++j) {
    const double norm = an.col(j).norm();
    col_scale(j) = norm > 0.0 ? 1.0 / norm : 1.0;
    an.col(j) *= col_scale(j);
  }
  Eigen::MatrixXd stacked(rows + n - 1, n - 1);
  stacked.topRows(rows) = an;
  stacked.bottomRows(n - 1) = 1e-6 * Eigen::MatrixXd::Identity(n - 1, n - 1);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(rows + n - 1);
  rhs.head(rows) = bn;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(stacked);
  const Eigen::MatrixXd r = qr.matrixQR().topRows(n - 1).triangularView<Eigen::Upper>();
  p->c = (qr.householderQ().transpose() * rhs).head(n - 1);
  const Eigen::MatrixXd r_inv =
      r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(n - 1, n - 1));
  p->map = null * col_scale.asDiagonal() * r_inv;
  return p->map.allFinite() && p->c.allFinite();
}

void SetResidues(const Eigen::VectorXd& x, std::vector<ModalTerm>* poles) {
  Eigen::Index col = 0;
  for (ModalTerm& t : *poles) {
    t.c1 = x(col++);
    t.c2 = t.is_pair() ? x(col++) : 0.0;
  }
}

}  // namespace

// Coupled passivity by residue perturbation (docs/radiation.md). Over the residues x_p of the pairs
// p = (a, b) among the DOFs concerned (poles: the fitted ones plus the extra pairs),
//
//   min  sum_p e_p(x_p)^2,  e_p^2 = sum_k |K_p(iw_k; x_p) - K_pk|_W^2 / sum_k |K_pk|_W^2,
//   s.t. K_p(0; x_p) = 0,  lambda_min(D(w)^-1/2 Re K(iw; x) D(w)^-1/2) >= margin for all w,
//
// D(w) = diag(Re K_aa(iw)) as fitted. K_p(s; x) = sum_n x_n phi_n(s) (ModalBasis), so with the
// null space of the K(0) row and a QR of the weighted data rows x_p = map_p (t_p + c_p) and
// sum_p e_p^2 = |t|^2 + const. The constraint at a frequency w, for the eigenvector v of the
// smallest eigenvalue there (a cut, necessary since lambda_min <= v^T M v),
//
//   sum_p f_p v_a v_b Re phi_p(iw)^T map_p (t_p + c_p) / sqrt(D_a D_b) >= margin,
//
// f_p = 1 for a diagonal pair, 2 for a coupling, is linear in t: a least-distance problem
// min |t| s.t. G t >= h, solved exactly (Ldp). Cuts are added where lambda_min < 0 on the grid,
// then where the dense check (refined minima) still finds the system indefinite.
void EnforceCoupledPassivityByResidues(const std::vector<RadiationPairData>& data,
                                       const ResiduePassivityOptions& opt, RadiationSystem* sys,
                                       RadiationFitReport* rep) {
  constexpr int kCheckPoints = 20000;
  auto reject = [&](const std::string& why) {
    rep->residue_perturbation_rejected = true;
    rep->residue_message = why;
  };
  double w_lo = std::numeric_limits<double>::infinity();
  double w_hi = 0.0;
  for (const RadiationPairData& d : data) {
    if (d.omega.empty()) continue;
    w_lo = std::min(w_lo, d.omega.front());
    w_hi = std::max(w_hi, d.omega.back());
  }
  if (!(w_lo < w_hi)) return reject("no pair data");
  const double lo = w_lo / opt.span;
  const double hi = w_hi * opt.span;
  rep->residue_check_lo = lo;
  rep->residue_check_hi = hi;
  const RadiationChecks c0 = CheckRadiationSystem(*sys, lo, hi, kCheckPoints);
  rep->residue_min_damping_as_fitted = c0.min_damping_relative;
  if (c0.passive) {
    rep->min_damping_final = c0.min_damping_relative;
    return;
  }
  const RadiationSystem as_fitted = *sys;
  const std::vector<double> grid = SystemCheckGrid(as_fitted, lo, hi, opt.points);
  // Scale (as fitted) and the fitted diagonals, which normalise the constraints.
  RationalModel diag_fitted[6];
  bool has_diag[6] = {};
  for (const RadiationPair& p : as_fitted.pairs) {
    if (p.row == p.col) {
      diag_fitted[p.row] = p.k;
      has_diag[p.row] = true;
    }
  }
  Vec6 peak = Vec6::Zero();
  for (double w : grid) {
    for (int i = 0; i < 6; ++i) {
      if (has_diag[i]) peak(i) = std::max(peak(i), diag_fitted[i].Evaluate(Cd(0.0, w)).real());
    }
  }
  Vec6 scale = Vec6::Zero();
  for (int i = 0; i < 6; ++i)
    scale(i) = peak(i) > 0.0 ? 1.0 / std::sqrt(peak(i)) : 0.0;
  // The DOFs concerned: those carrying the eigenvectors of the negative eigenvalues at the local
  // minima of the smallest one, closed over the fitted couplings.
  bool in_set[6] = {};
  {
    std::vector<double> lambda(grid.size());
    std::vector<CMat6> h(grid.size());
    for (std::size_t g = 0; g < grid.size(); ++g) {
      const CMat6 k = as_fitted.FrequencyResponse(grid[g]);
      h[g] = scale.asDiagonal() * (0.5 * (k + k.adjoint())) * scale.asDiagonal();
      lambda[g] = MinEigenvalueDamped(h[g], scale);
    }
    for (std::size_t g = 0; g < grid.size(); ++g) {
      if (!(lambda[g] < -kPassivityTolerance)) continue;
      if ((g > 0 && lambda[g - 1] < lambda[g]) ||
          (g + 1 < grid.size() && lambda[g + 1] < lambda[g]))
        continue;
      const Eigen::SelfAdjointEigenSolver<CMat6> es(h[g]);
      for (int e = 0; e < 6; ++e) {
        if (!(es.eigenvalues()(e) < -kPassivityTolerance)) continue;
        for (int i = 0; i < 6; ++i) {
          if (scale(i) > 0.0 && std::abs(es.eigenvectors()(i, e)) >= 0.05) in_set[i] = true;
        }
      }
    }
    for (bool grew = true; grew;) {
      grew = false;
      for (const RadiationPairData& d : data) {
        if (d.row != d.col && in_set[d.row] != in_set[d.col]) {
          in_set[d.row] = in_set[d.col] = true;
          grew = true;
        }
      }
    }
  }
  std::vector<int> dofs;
  for (int i = 0; i < 6; ++i) {
    if (!in_set[i]) continue;
    if (!has_diag[i] || !(peak(i) > 0.0)) {
      return reject("DOF " + std::to_string(i + 1) + " has couplings but no damping fit");
    }
    dofs.push_back(i);
  }
  if (dofs.empty()) return reject("the deficit is in no fitted pair");
  int dof_index[6] = {-1, -1, -1, -1, -1, -1};
  for (std::size_t a = 0; a < dofs.size(); ++a)
    dof_index[dofs[a]] = static_cast<int>(a);
  // The pairs, their fitted poles plus the extra ones.
  std::vector<PerturbedPair> pp;
  Eigen::Index nt = 0;
  for (const RadiationPairData& d : data) {
    if (!in_set[d.row] || !in_set[d.col]) continue;
    const RadiationPair* fitted = nullptr;
    for (const RadiationPair& p : as_fitted.pairs) {
      if (p.row == d.row && p.col == d.col) fitted = &p;
    }
    if (fitted == nullptr || d.omega.empty()) {
      return reject("no fitted model for K" + std::to_string(d.row + 1) +
                    std::to_string(d.col + 1));
    }
    PerturbedPair p;
    p.data = &d;
    p.model.terms = fitted->k.terms;
    p.fitted_terms = static_cast<int>(p.model.terms.size());
    for (double f : opt.extra_poles) {
      const double w0 = f * d.omega.front();
      p.model.terms.push_back(
          {-opt.extra_zeta * w0, w0 * std::sqrt(1.0 - opt.extra_zeta * opt.extra_zeta), 0.0, 0.0});
    }
    p.error_before = PairDataError(fitted->k, d);
    if (!SetUpPerturbedPair(&p)) {
      return reject("least-squares set-up of K" + std::to_string(d.row + 1) +
                    std::to_string(d.col + 1) + " failed");
    }
    p.offset = nt;
    nt += p.c.size();
    pp.push_back(std::move(p));
  }
  const int m = static_cast<int>(dofs.size());
  auto set_models = [&](const Eigen::VectorXd& t) {
    for (PerturbedPair& p : pp) {
      SetResidues(p.map * (t.segment(p.offset, p.c.size()) + p.c), &p.model.terms);
    }
  };
  // D(w): the fitted diagonal (floored at 1e-9 of its peak, where a fit touches zero).
  auto diag_at = [&](double w, Eigen::VectorXd* dg) {
    dg->resize(m);
    for (int a = 0; a < m; ++a) {
      const int i = dofs[static_cast<std::size_t>(a)];
      (*dg)(a) = std::max(diag_fitted[i].Evaluate(Cd(0.0, w)).real(), 1e-9 * peak(i));
    }
  };
  // D^-1/2 Re K(iw) D^-1/2 over the DOFs, with the current residues.
  auto normalised = [&](double w, const Eigen::VectorXd& dg) {
    Eigen::MatrixXd hn = Eigen::MatrixXd::Zero(m, m);
    for (const PerturbedPair& p : pp) {
      const int a = dof_index[p.data->row];
      const int b = dof_index[p.data->col];
      const double v = p.model.Evaluate(Cd(0.0, w)).real() / std::sqrt(dg(a) * dg(b));
      hn(a, b) = hn(b, a) = v;
    }
    return hn;
  };
  std::vector<Eigen::VectorXd> cut_rows;
  std::vector<double> cut_rhs;
  auto add_cut = [&](double w) {
    Eigen::VectorXd dg;
    diag_at(w, &dg);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(normalised(w, dg));
    if (!(es.eigenvalues()(0) < 0.0)) return false;  // the deficit there is not among these DOFs
    const Eigen::VectorXd v = es.eigenvectors().col(0);
    Eigen::VectorXd row = Eigen::VectorXd::Zero(nt);
    double rhs = opt.margin;
    for (const PerturbedPair& p : pp) {
      const int a = dof_index[p.data->row];
      const int b = dof_index[p.data->col];
      const double f = (a == b ? 1.0 : 2.0) * v(a) * v(b) / std::sqrt(dg(a) * dg(b));
      std::vector<Cd> phi(static_cast<std::size_t>(p.map.rows()));
      ModalBasis(p.model.terms, Cd(0.0, w), phi.data());
      Eigen::VectorXd gx(p.map.rows());
      for (Eigen::Index j = 0; j < gx.size(); ++j)
        gx(j) = f * phi[static_cast<std::size_t>(j)].real();
      const Eigen::VectorXd gt = p.map.transpose() * gx;
      row.segment(p.offset, gt.size()) = gt;
      rhs -= gt.dot(p.c);
    }
    const double norm = row.norm();
    if (!(norm > 0.0)) return false;
    cut_rows.push_back(row / norm);
    cut_rhs.push_back(rhs / norm);
    return true;
  };
  auto assemble = [&]() {
    RadiationSystem out = as_fitted;
    for (RadiationPair& q : out.pairs) {
      for (const PerturbedPair& p : pp) {
        if (std::min(q.row, q.col) == p.data->row && std::max(q.row, q.col) == p.data->col) {
          q.k.terms = p.model.terms;
        }
      }
    }
    return out;
  };
  // The fitted diagonal on the grid, once.
  std::vector<Eigen::VectorXd> grid_diag(grid.size());
  for (std::size_t g = 0; g < grid.size(); ++g)
    diag_at(grid[g], &grid_diag[g]);
  Eigen::VectorXd t = Eigen::VectorXd::Zero(nt);
  set_models(t);
  int iterations = 0;
  for (; iterations < opt.max_iterations; ++iterations) {
    std::vector<double> lambda(grid.size());
    for (std::size_t g = 0; g < grid.size(); ++g) {
      lambda[g] = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(normalised(grid[g], grid_diag[g]),
                                                                 Eigen::EigenvaluesOnly)
                      .eigenvalues()(0);
    }
    // Cuts in every run of negative lambda: at its minimum and at up to 8 points spread over it.
    int added = 0;
    for (std::size_t g = 0; g < grid.size();) {
      if (!(lambda[g] < 0.0)) {
        ++g;
        continue;
      }
      std::size_t end = g;
      std::size_t best = g;
      while (end < grid.size() && lambda[end] < 0.0) {
        if (lambda[end] < lambda[best]) best = end;
        ++end;
      }
      added += add_cut(grid[best]) ? 1 : 0;
      const std::size_t stride = std::max<std::size_t>(1, (end - g) / 8);
      for (std::size_t q = g; q < end; q += stride) {
        if (q != best) added += add_cut(grid[q]) ? 1 : 0;
      }
      g = end;
    }
    if (added == 0) {
      // Clean on the grid: the dense check (refined minima) decides, or gives the next cut.
      const RadiationChecks c = CheckRadiationSystem(assemble(), lo, hi, kCheckPoints);
      if (c.min_damping_relative >= -0.1 * kPassivityTolerance || !add_cut(c.worst_omega)) break;
    }
    Eigen::MatrixXd g(static_cast<Eigen::Index>(cut_rows.size()), nt);
    Eigen::VectorXd h(static_cast<Eigen::Index>(cut_rows.size()));
    for (std::size_t r = 0; r < cut_rows.size(); ++r) {
      g.row(static_cast<Eigen::Index>(r)) = cut_rows[r].transpose();
      h(static_cast<Eigen::Index>(r)) = cut_rhs[r];
    }
    if (!Ldp(g, h, &t)) return reject("the least-distance problem is infeasible");
    set_models(t);
  }
  rep->residue_iterations = iterations;
  rep->residue_cuts = static_cast<int>(cut_rows.size());
  const RadiationSystem result = assemble();
  const RadiationChecks c1 = CheckRadiationSystem(result, lo, hi, kCheckPoints);
  // Report: errors, and the damping change inside and outside the data.
  double max_increase = 0.0;
  double change_at = 0.0;
  double change_in = 0.0;
  double change_out = 0.0;
  int extra = 0;
  for (const PerturbedPair& p : pp) {
    RationalModel before;
    for (const RadiationPair& q : as_fitted.pairs) {
      if (q.row == p.data->row && q.col == p.data->col) before = q.k;
    }
    const RationalModel& after = p.model;
    const double e = PairDataError(after, *p.data);
    max_increase = std::max(max_increase, e - p.error_before);
    const double s_ij = scale(p.data->row) * scale(p.data->col);
    auto change = [&](double w) {
      return std::abs((after.Evaluate(Cd(0.0, w)) - before.Evaluate(Cd(0.0, w))).real()) * s_ij;
    };
    for (double w : p.data->omega)
      change_at = std::max(change_at, change(w));
    for (double w : grid) {
      if (w >= p.data->omega.front() && w <= p.data->omega.back()) {
        change_in = std::max(change_in, change(w));
      } else {
        change_out = std::max(change_out, change(w));
      }
    }
    const int added_pairs = static_cast<int>(p.model.terms.size()) - p.fitted_terms;
    extra += added_pairs;
    for (RadiationPairReport& r : rep->pairs) {
      if (r.row == p.data->row && r.col == p.data->col) {
        r.error_final = e;
        r.extra_pole_pairs = added_pairs;
      }
    }
  }
  rep->residue_max_error_increase = max_increase;
  rep->residue_max_change_at_data = change_at;
  rep->residue_max_change_in_data = change_in;
  rep->residue_max_change_outside = change_out;
  rep->perturbed_pairs = static_cast<int>(pp.size());
  rep->extra_pole_pairs = extra;
  char why[160];
  if (!c1.passive) {
    std::snprintf(why, sizeof why, "still not passive after %d iterations (%.3g at %.3g rad/s)",
                  iterations, c1.min_damping_relative, c1.worst_omega);
  } else if (max_increase > opt.max_error_increase) {
    std::snprintf(why, sizeof why, "a fit error would grow by %.4f (limit %.4f)", max_increase,
                  opt.max_error_increase);
  } else {
    *sys = result;
    rep->residues_perturbed = true;
    rep->min_damping_final = c1.min_damping_relative;
    return;
  }
  for (RadiationPairReport& r : rep->pairs) {  // not applied: the fit stays as it was
    r.error_final = r.error;
    r.extra_pole_pairs = 0;
  }
  reject(why);
}

std::string FitRadiationSystem(const HydroDatabase& db, const RadiationFitOptions& options,
                               RadiationSystem* out, RadiationFitReport* report) {
  RadiationFitReport rep;
  const std::size_t nw = db.omega_radps.size();
  if (nw < 4 || db.added_mass.size() != nw || db.damping.size() != nw) {
    return db.source + ": radiation fit needs A(w) and B(w) at four or more frequencies";
  }
  // Per-pair series, symmetrised.
  auto series = [&](int i, int j) {
    PairSeries s = ExtractPair(db, i, j);
    if (options.symmetrise && i != j) {
      const PairSeries t = ExtractPair(db, j, i);
      for (std::size_t k = 0; k < s.omega.size(); ++k) {
        s.a[k] = 0.5 * (s.a[k] + t.a[k]);
        s.b[k] = 0.5 * (s.b[k] + t.b[k]);
      }
    }
    return s;
  };
  double max_b_diag[6];
  double max_wa_diag[6];
  for (int i = 0; i < 6; ++i) {
    const PairSeries s = series(i, i);
    max_b_diag[i] = 0.0;
    max_wa_diag[i] = 0.0;
    for (std::size_t k = 0; k < s.omega.size(); ++k) {
      max_b_diag[i] = std::max(max_b_diag[i], s.b[k]);
      max_wa_diag[i] = std::max(max_wa_diag[i], s.omega[k] * std::abs(s.a[k]));
    }
  }
  rep.a_inf_estimated = !db.has_added_mass_infinite;
  RadiationSystem sys;
  std::vector<RadiationPairData> fit_data;       // for the residue perturbation
  std::vector<RadiationPairData> measured_data;  // the database's part of it (reported errors)
  for (int i = 0; i < 6; ++i) {
    for (int j = options.symmetrise ? i : 0; j < 6; ++j) {
      PairSeries s = series(i, j);
      RadiationPairReport pr;
      pr.row = i;
      pr.col = j;
      for (double v : s.b)
        pr.max_damping = std::max(pr.max_damping, std::abs(v));
      const bool significant =
          i == j ? pr.max_damping > 0.0 &&
                       pr.max_damping >= options.diagonal_significance * max_wa_diag[i]
                 : max_b_diag[i] > 0.0 && max_b_diag[j] > 0.0 &&
                       pr.max_damping >=
                           options.coupling_significance * std::sqrt(max_b_diag[i] * max_b_diag[j]);
      if (!significant) {
        if (pr.max_damping > 0.0 || i == j) rep.pairs.push_back(pr);
        continue;
      }
      double a_inf = 0.0;
      if (db.has_added_mass_infinite) {
        a_inf = options.symmetrise && i != j
                    ? 0.5 * (db.added_mass_infinite(i, j) + db.added_mass_infinite(j, i))
                    : db.added_mass_infinite(i, j);
      }
      // Fit window: real part up to re_margin x the lowest irregular frequency, imaginary part
      // (from A, which they spoil over a wider band) up to im_margin x it.
      double w_max_re = options.omega_max_radps;
      double w_max_im = options.omega_max_radps;
      if (options.cut_at_irregular_frequencies) {
        const double w_irr = LowestIrregularFrequency(
            s, db.has_added_mass_infinite ? a_inf : s.a.back(), options.irregular_threshold);
        if (std::isfinite(w_irr)) {
          w_max_re = std::min(w_max_re, options.irregular_margin_re * w_irr);
          w_max_im = std::min(w_max_im, options.irregular_margin_im * w_irr);
        }
        pr.omega_irregular = w_irr;
      }
      if (!db.has_added_mass_infinite) {
        OgilvieOptions og = options.ogilvie;
        og.omega_min_radps = std::max(og.omega_min_radps, options.omega_min_radps);
        og.omega_max_radps = std::min(og.omega_max_radps, w_max_im);
        const OgilvieEstimate e = EstimateAddedMassInfinite(s, og);
        a_inf = e.a_inf;
        rep.a_inf_spread(i, j) = rep.a_inf_spread(j, i) = e.rms_spread;
      }
      rep.a_inf(i, j) = a_inf;
      if (options.symmetrise) rep.a_inf(j, i) = a_inf;
      // The database's K(iw) in the fit window (`measured`: what the reported error is against;
      // imaginary weight 0 where A is not used).
      RadiationPairData measured{i, j, {}, {}, {}};
      for (std::size_t k = 0; k < s.omega.size(); ++k) {
        if (s.omega[k] < options.omega_min_radps || s.omega[k] > w_max_re) continue;
        measured.omega.push_back(s.omega[k]);
        measured.k.push_back({s.b[k], s.omega[k] * (s.a[k] - a_inf)});
        measured.weights.re.push_back(1.0);
        measured.weights.im.push_back(s.omega[k] <= w_max_im ? 1.0 : 0.0);
      }
      if (measured.omega.size() < 4) {
        return db.source + ": radiation fit of K" + std::to_string(i + 1) + std::to_string(j + 1) +
               ": fewer than four frequencies in the fit window";
      }
      // Causality at the low-frequency end: the Im K(iw) of the retardation function of B.
      std::vector<double> omega;
      std::vector<Cd> kdata;
      FitWeights weights;
      std::vector<Cd> target = measured.k;
      const bool from_first = measured.omega.front() == s.omega.front();
      const bool add_low = from_first && !options.low_frequency_points.empty() &&
                           std::abs(measured.k.front().real()) >=
                               options.low_frequency_points_min_damping * pr.max_damping;
      if (options.low_frequency_consistency > 0.0 || add_low) {
        const OgilvieOptions& og = options.ogilvie;
        const int count = std::max(2, static_cast<int>(std::ceil(og.memory_s / og.dt_s)) + 1);
        const std::vector<double> kt =
            RetardationSamples(s.omega, s.b, og.dt_s, count, og.retardation);
        auto causal_im = [&](double w) { return -SineTransform(kt, og.dt_s, w); };
        double scale = 0.0;
        for (const Cd& v : measured.k)
          scale = std::max(scale, std::abs(v));
        if (options.low_frequency_consistency > 0.0) {
          for (std::size_t k = 0; k < measured.omega.size(); ++k) {
            if (measured.weights.im[k] == 0.0) break;
            const double im = causal_im(measured.omega[k]);
            if (!(std::abs(measured.k[k].imag() - im) >
                  options.low_frequency_consistency * scale)) {
              break;
            }
            target[k].imag(im);
            measured.weights.im[k] = 0.0;
            ++pr.low_frequency_replaced;
          }
        }
        if (add_low) {
          const double w1 = measured.omega.front();
          std::vector<double> f = options.low_frequency_points;
          std::sort(f.begin(), f.end());
          for (double x : f) {
            if (!(x > 0.0 && x < 1.0)) continue;
            omega.push_back(x * w1);
            kdata.push_back({x * measured.k.front().real(), causal_im(x * w1)});
            weights.re.push_back(1.0);
            weights.im.push_back(1.0);
            ++pr.low_frequency_points;
          }
        }
      }
      for (std::size_t k = 0; k < measured.omega.size(); ++k) {
        omega.push_back(measured.omega[k]);
        kdata.push_back(target[k]);
        weights.re.push_back(1.0);
        weights.im.push_back(
            k < static_cast<std::size_t>(pr.low_frequency_replaced) ? 1.0 : measured.weights.im[k]);
      }
      RationalFitOptions ro = options.rational;
      // Only the diagonal terms must be passive on their own; the couplings are checked with
      // the whole damping matrix (CheckRadiationSystem).
      if (i != j) ro.enforce_passivity = false;
      const RationalFit fit = FitRational(omega, kdata, ro, &weights);
      pr.fitted = true;
      pr.order = fit.order;
      pr.error = pr.error_final = PairDataError(fit.model, measured);
      pr.passive = fit.passive || i != j;
      pr.passivity_rounds = fit.passivity_rounds;
      pr.omega_fit_min = measured.omega.front();
      pr.omega_fit_max = measured.omega.back();
      pr.omega_fit_max_im = std::min(w_max_im, measured.omega.back());
      pr.omega_fit_min_im = measured.omega[std::min(
          static_cast<std::size_t>(pr.low_frequency_replaced), measured.omega.size() - 1)];
      pr.points = static_cast<int>(measured.omega.size());
      rep.pairs.push_back(pr);
      if (!fit.stable) {
        return db.source + ": radiation fit of K" + std::to_string(i + 1) + std::to_string(j + 1) +
               " is not stable";
      }
      sys.pairs.push_back({i, j, fit.model});
      if (options.symmetrise && i != j) sys.pairs.push_back({j, i, fit.model});
      fit_data.push_back({i, j, std::move(omega), std::move(kdata), std::move(weights)});
      measured_data.push_back(std::move(measured));
    }
  }
  if (options.enforce_coupled_passivity) {
    // Missing damping first (the small band-pass terms); if that is refused, the fits'
    // extrapolation is at fault: their residues are corrected (docs/radiation.md).
    EnforceCoupledPassivity(options.max_passivity_rounds, options.max_passivity_added, &sys, &rep);
    if (rep.passivity_rejected && options.perturb_residues_for_passivity && options.symmetrise) {
      EnforceCoupledPassivityByResidues(fit_data, options.residue_passivity, &sys, &rep);
    }
  }
  // The final errors against the database (the perturbation's are against all of its targets).
  for (const RadiationPairData& d : measured_data) {
    for (RadiationPairReport& r : rep.pairs) {
      if (r.row != d.row || r.col != d.col) continue;
      for (const RadiationPair& q : sys.pairs) {
        if (q.row == d.row && q.col == d.col) r.error_final = PairDataError(q.k, d);
      }
    }
  }
  rep.num_states = sys.num_states();
  if (report != nullptr) *report = rep;
  if (rep.num_states > options.max_states) {
    return db.source + ": radiation model needs " + std::to_string(rep.num_states) +
           " states, more than the capacity " + std::to_string(options.max_states);
  }
  for (const RadiationPairReport& p : rep.pairs) {
    if (p.fitted && !p.passive) {
      return db.source + ": radiation fit of K" + std::to_string(p.row + 1) +
             std::to_string(p.col + 1) + " is not passive (Re K(iw) < 0 somewhere)";
    }
  }
  *out = sys;
  return {};
}

RadiationChecks CheckRadiationSystem(const RadiationSystem& system, double omega_lo,
                                     double omega_hi, int points) {
  RadiationChecks out;
  out.max_pole_real = -std::numeric_limits<double>::infinity();
  for (const RadiationPair& p : system.pairs) {
    out.max_pole_real = std::max(out.max_pole_real, p.k.MaxPoleReal());
    out.max_k0 = std::max(out.max_k0, std::abs(p.k.Evaluate(Cd(0.0, 0.0))));
  }
  out.stable = system.pairs.empty() || out.max_pole_real < 0.0;
  // Scale for a unit-free definiteness measure: S Re K S with S = diag(1 / sqrt(max Re K_ii)).
  const std::vector<double> grid = SystemCheckGrid(system, omega_lo, omega_hi, points);
  std::vector<CMat6> k(grid.size());
  Vec6 max_diag = Vec6::Zero();
  double max_abs = 0.0;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    k[g] = system.FrequencyResponse(grid[g]);
    for (int i = 0; i < 6; ++i)
      max_diag(i) = std::max(max_diag(i), k[g](i, i).real());
    max_abs = std::max(max_abs, k[g].cwiseAbs().maxCoeff());
  }
  out.max_k0_relative = max_abs > 0.0 ? out.max_k0 / max_abs : 0.0;
  out.zero_at_origin = out.max_k0_relative <= 1e-9;
  Vec6 s = Vec6::Zero();
  for (int i = 0; i < 6; ++i)
    s(i) = max_diag(i) > 0.0 ? 1.0 / std::sqrt(max_diag(i)) : 0.0;
  out.min_damping_eigenvalue = std::numeric_limits<double>::infinity();
  out.min_damping_relative = std::numeric_limits<double>::infinity();
  std::vector<double> lambda(grid.size());
  Vec6 damped = Vec6::Zero();  // 1 for the DOFs with damping (unscaled eigenproblem)
  for (int i = 0; i < 6; ++i)
    damped(i) = s(i) > 0.0 ? 1.0 : 0.0;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const CMat6 h = 0.5 * (k[g] + k[g].adjoint());
    out.min_damping_eigenvalue =
        std::min(out.min_damping_eigenvalue, MinEigenvalueDamped(h, damped));
    const CMat6 hs = s.asDiagonal() * h * s.asDiagonal();
    lambda[g] = MinEigenvalueDamped(hs, s);
    if (lambda[g] < out.min_damping_relative) {
      out.min_damping_relative = lambda[g];
      out.worst_omega = grid[g];
    }
    // Diagonal pairs on their own.
    for (int i = 0; i < 6; ++i) {
      if (max_diag(i) > 0.0 && k[g](i, i).real() < -1e-9 * max_diag(i)) {
        out.min_damping_relative =
            std::min(out.min_damping_relative, k[g](i, i).real() / max_diag(i));
      }
    }
  }
  // The grid's local minima near or below zero, refined between their neighbours (golden
  // section): a narrow dip (e.g. where a diagonal fit's residue perturbation pinned Re K_ii to
  // its margin at a point of its own grid) can be deeper than the grid shows, and the verdict
  // should not depend on where the grid points fall.
  for (std::size_t g = 1; g + 1 < grid.size(); ++g) {
    if (!(lambda[g] <= lambda[g - 1] && lambda[g] <= lambda[g + 1] && lambda[g] < 1e-4)) continue;
    double a = grid[g - 1];
    double b = grid[g + 1];
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - r * (b - a);
    double d = a + r * (b - a);
    double fc = ScaledMinDamping(system, s, c);
    double fd = ScaledMinDamping(system, s, d);
    for (int it = 0; it < 40; ++it) {
      if (fc < fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - r * (b - a);
        fc = ScaledMinDamping(system, s, c);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + r * (b - a);
        fd = ScaledMinDamping(system, s, d);
      }
    }
    const double f = std::min(fc, fd);
    if (f < out.min_damping_relative) {
      out.min_damping_relative = f;
      out.worst_omega = fc < fd ? c : d;
    }
  }
  if (system.pairs.empty()) out.min_damping_eigenvalue = out.min_damping_relative = 0.0;
  out.passive = out.min_damping_relative >= -kPassivityTolerance;
  return out;
}

std::string DiscretiseRadiation(const RadiationSystem& system, double dt_s, RadiationHold hold,
                                RadiationModel* out) {
  if (!(dt_s > 0.0)) return "radiation discretisation: the step must be positive";
  RadiationModel m;
  m.dt_s = dt_s;
  m.hold = hold;
  for (const RadiationPair& p : system.pairs) {
    if (p.row < 0 || p.row > 5 || p.col < 0 || p.col > 5) {
      return "radiation discretisation: DOF index out of range";
    }
    for (const ModalTerm& t : p.k.terms) {
      if (!(t.re < 0.0)) return "radiation discretisation: unstable pole";
      const int ns = t.states();
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(ns, ns);
      Eigen::MatrixXd b = Eigen::MatrixXd::Zero(ns, 6);
      Eigen::MatrixXd c = Eigen::MatrixXd::Zero(6, ns);
      AppendTermBlock(t, 0, p.row, p.col, &a, &b, &c);
      Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(ns + 2, ns + 2);
      aug.topLeftCorner(ns, ns) = a;
      aug.block(0, ns, ns, 1) = b.col(p.col);
      aug(ns, ns + 1) = 1.0;
      const Eigen::MatrixXd e = (aug * dt_s).exp();
      const Eigen::MatrixXd ad = e.topLeftCorner(ns, ns);
      const Eigen::VectorXd g0 = e.block(0, ns, ns, 1);
      const Eigen::VectorXd g1 = e.block(0, ns + 1, ns, 1) / dt_s;
      const Eigen::VectorXd gb = hold == RadiationHold::kFirstOrder ? Eigen::VectorXd(g0 - g1) : g0;
      const Eigen::VectorXd ge =
          hold == RadiationHold::kFirstOrder ? g1 : Eigen::VectorXd(Eigen::VectorXd::Zero(ns));
      if (ns == 2) {
        RadiationModel::Block2 blk;
        blk.ad[0] = ad(0, 0);
        blk.ad[1] = ad(0, 1);
        blk.ad[2] = ad(1, 0);
        blk.ad[3] = ad(1, 1);
        blk.g_begin[0] = gb(0);
        blk.g_begin[1] = gb(1);
        blk.g_end[0] = ge(0);
        blk.g_end[1] = ge(1);
        blk.c[0] = c(p.row, 0);
        blk.c[1] = c(p.row, 1);
        blk.in = p.col;
        blk.out = p.row;
        m.blocks2.push_back(blk);
      } else {
        RadiationModel::Block1 blk;
        blk.ad = ad(0, 0);
        blk.g_begin = gb(0);
        blk.g_end = ge(0);
        blk.c = c(p.row, 0);
        blk.in = p.col;
        blk.out = p.row;
        m.blocks1.push_back(blk);
      }
    }
  }
  m.num_states = static_cast<int>(2 * m.blocks2.size() + m.blocks1.size());
  if (m.num_states > kMaxRadiationStates) {
    return "radiation model has " + std::to_string(m.num_states) +
           " states, more than kMaxRadiationStates = " + std::to_string(kMaxRadiationStates);
  }
  *out = std::move(m);
  return {};
}

Vec6 RadiationMemory(const RadiationModel& model, const RadiationState& state) noexcept {
  Vec6 mu = Vec6::Zero();
  const double* x = state.x.data();
  for (const RadiationModel::Block2& b : model.blocks2) {
    mu(b.out) += b.c[0] * x[0] + b.c[1] * x[1];
    x += 2;
  }
  for (const RadiationModel::Block1& b : model.blocks1) {
    mu(b.out) += b.c * x[0];
    x += 1;
  }
  return mu;
}

void AdvanceRadiation(const RadiationModel& model, const Vec6& nu_begin, const Vec6& nu_end,
                      RadiationState* state) noexcept {
  double* x = state->x.data();
  for (const RadiationModel::Block2& b : model.blocks2) {
    const double ub = nu_begin(b.in);
    const double ue = nu_end(b.in);
    const double x0 = x[0];
    const double x1 = x[1];
    x[0] = b.ad[0] * x0 + b.ad[1] * x1 + b.g_begin[0] * ub + b.g_end[0] * ue;
    x[1] = b.ad[2] * x0 + b.ad[3] * x1 + b.g_begin[1] * ub + b.g_end[1] * ue;
    x += 2;
  }
  for (const RadiationModel::Block1& b : model.blocks1) {
    x[0] = b.ad * x[0] + b.g_begin * nu_begin(b.in) + b.g_end * nu_end(b.in);
    x += 1;
  }
}

}  // namespace liftsim
