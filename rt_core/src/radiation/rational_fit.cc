#include "liftsim/rt_core/radiation/rational_fit.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace liftsim {
namespace {

using Cd = std::complex<double>;

// Pole set of the current iteration (residues unused).
std::vector<ModalTerm> StartingPoles(double w_lo, double w_hi, int order) {
  std::vector<ModalTerm> poles;
  const int pairs = order / 2;
  for (int k = 0; k < pairs; ++k) {
    const double beta = w_lo + (w_hi - w_lo) * (k + 0.5) / pairs;
    poles.push_back({-0.1 * beta, beta, 0.0, 0.0});
  }
  if (order % 2 == 1) poles.push_back({-0.5 * (w_lo + w_hi), 0.0, 0.0, 0.0});
  return poles;
}

// Basis functions of the real modal form at s: one per real pole, two per pair.
void Basis(const std::vector<ModalTerm>& poles, Cd s, Cd* out) {
  ModalBasis(poles, s, out);
}

int Columns(const std::vector<ModalTerm>& poles) {
  int n = 0;
  for (const ModalTerm& p : poles)
    n += p.states();
  return n;
}

// Least squares with column scaling.
Eigen::VectorXd SolveLs(Eigen::MatrixXd m, const Eigen::VectorXd& rhs) {
  Eigen::VectorXd scale(m.cols());
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    const double n = m.col(j).norm();
    scale(j) = n > 0.0 ? 1.0 / n : 1.0;
    m.col(j) *= scale(j);
  }
  Eigen::VectorXd x = m.colPivHouseholderQr().solve(rhs);
  return x.cwiseProduct(scale);
}

// One pole relocation: the zeros of sigma(s) = 1 + sum ct_n phi_n(s) from the linearised
// problem sum c_n phi_n(s_k) - K_k sum ct_n phi_n(s_k) = K_k.
std::vector<ModalTerm> Relocate(const std::vector<ModalTerm>& poles,
                                const std::vector<double>& omega, const std::vector<Cd>& k,
                                const std::vector<double>& w_re, const std::vector<double>& w_im) {
  const int n = Columns(poles);
  const int rows = static_cast<int>(omega.size());
  Eigen::MatrixXd m(2 * rows, 2 * n);
  Eigen::VectorXd rhs(2 * rows);
  std::vector<Cd> phi(static_cast<std::size_t>(n));
  for (int r = 0; r < rows; ++r) {
    Basis(poles, Cd(0.0, omega[r]), phi.data());
    for (int j = 0; j < n; ++j) {
      const Cd a = phi[j];
      const Cd b = -k[r] * phi[j];
      m(2 * r, j) = w_re[r] * a.real();
      m(2 * r + 1, j) = w_im[r] * a.imag();
      m(2 * r, n + j) = w_re[r] * b.real();
      m(2 * r + 1, n + j) = w_im[r] * b.imag();
    }
    rhs(2 * r) = w_re[r] * k[r].real();
    rhs(2 * r + 1) = w_im[r] * k[r].imag();
  }
  const Eigen::VectorXd x = SolveLs(m, rhs);
  // H = A_hat - b_hat ct^T in the real modal form.
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  int col = 0;
  for (const ModalTerm& p : poles) {
    if (p.is_pair()) {
      h(col, col) = p.re;
      h(col, col + 1) = p.im;
      h(col + 1, col) = -p.im;
      h(col + 1, col + 1) = p.re;
      b(col) = 2.0;
      col += 2;
    } else {
      h(col, col) = p.re;
      b(col) = 1.0;
      col += 1;
    }
  }
  h -= b * x.tail(n).transpose();
  Eigen::EigenSolver<Eigen::MatrixXd> es(h, false);
  std::vector<ModalTerm> out;
  for (Eigen::Index i = 0; i < n; ++i) {
    Cd lambda = es.eigenvalues()(i);
    const double mag = std::abs(lambda);
    double re = -std::abs(lambda.real());  // reflect unstable poles into the left half plane
    if (re > -1e-6 * mag) re = -1e-6 * mag;
    if (std::abs(lambda.imag()) <= 1e-9 * mag) {
      out.push_back({re, 0.0, 0.0, 0.0});
    } else if (lambda.imag() > 0.0) {
      out.push_back({re, lambda.imag(), 0.0, 0.0});
    }
  }
  // A conjugate pair split by rounding into two "real" poles keeps the count; a lone member of
  // a pair (cannot happen for a real matrix) would lose a state: fall back to the old poles.
  if (Columns(out) != n) return poles;
  return out;
}

struct ResidueProblem {
  const std::vector<double>* omega;
  const std::vector<Cd>* k;
  const std::vector<double>* w_re;
  const std::vector<double>* w_im;
  bool zero_at_origin = true;
  // Equality constraints Re K(iw_v) = value_v (passivity enforcement).
  std::vector<double> passivity_omega;
  std::vector<double> passivity_value;
  // High-frequency asymptote Re K(iw) ~ -C A B / w^2: constraint C A B = cab_value when set.
  bool constrain_cab = false;
  double cab_value = 0.0;
};

// Coefficients of C A B (linear in the residues) in the real modal form.
void CabRow(const std::vector<ModalTerm>& poles, double* out) {
  int col = 0;
  for (const ModalTerm& p : poles) {
    if (p.is_pair()) {
      out[col++] = 2.0 * p.re;
      out[col++] = -2.0 * p.im;
    } else {
      out[col++] = p.re;
    }
  }
}

double Cab(const std::vector<ModalTerm>& poles) {
  double sum = 0.0;
  for (const ModalTerm& p : poles) {
    sum += p.is_pair() ? 2.0 * p.re * p.c1 - 2.0 * p.im * p.c2 : p.re * p.c1;
  }
  return sum;
}

// min ||m c - f|| subject to g c = h (g with fewer rows than columns, full row rank).
Eigen::VectorXd SolveConstrainedLs(const Eigen::MatrixXd& m, const Eigen::VectorXd& f,
                                   const Eigen::MatrixXd& g, const Eigen::VectorXd& h) {
  if (g.rows() == 0) return SolveLs(m, f);
  const Eigen::Index n = m.cols();
  const Eigen::Index c = g.rows();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(g.transpose());
  const Eigen::MatrixXd q = qr.householderQ();
  const Eigen::MatrixXd r = qr.matrixQR().topRows(c).triangularView<Eigen::Upper>();
  // g = r^T q1^T: c_p = q1 r^-T h is the minimum-norm particular solution.
  const Eigen::VectorXd z = r.transpose().triangularView<Eigen::Lower>().solve(h);
  const Eigen::VectorXd cp = q.leftCols(c) * z;
  if (c == n) return cp;
  const Eigen::MatrixXd null = q.rightCols(n - c);
  return cp + null * SolveLs(m * null, f - m * cp);
}

// Residues for fixed poles, K(0) = 0 held exactly.
bool FitResidues(std::vector<ModalTerm>* poles, const ResidueProblem& pr) {
  const int n = Columns(*poles);
  const int rows = static_cast<int>(pr.omega->size());
  const int extra = static_cast<int>(pr.passivity_omega.size());
  const int constraints = (pr.zero_at_origin ? 1 : 0) + (pr.constrain_cab ? 1 : 0) + extra;
  if (constraints >= n) return false;
  Eigen::MatrixXd m(2 * rows, n);
  Eigen::VectorXd rhs(2 * rows);
  std::vector<Cd> phi(static_cast<std::size_t>(n));
  for (int r = 0; r < rows; ++r) {
    Basis(*poles, Cd(0.0, (*pr.omega)[r]), phi.data());
    const double wr = (*pr.w_re)[r];
    const double wi = (*pr.w_im)[r];
    for (int j = 0; j < n; ++j) {
      m(2 * r, j) = wr * phi[j].real();
      m(2 * r + 1, j) = wi * phi[j].imag();
    }
    rhs(2 * r) = wr * (*pr.k)[r].real();
    rhs(2 * r + 1) = wi * (*pr.k)[r].imag();
  }
  Eigen::MatrixXd g(constraints, n);
  Eigen::VectorXd h(constraints);
  int row = 0;
  if (pr.zero_at_origin) {
    Basis(*poles, Cd(0.0, 0.0), phi.data());
    for (int j = 0; j < n; ++j)
      g(row, j) = phi[j].real();
    h(row++) = 0.0;
  }
  if (pr.constrain_cab) {
    std::vector<double> cab(static_cast<std::size_t>(n));
    CabRow(*poles, cab.data());
    double norm = 0.0;
    for (double v : cab)
      norm += v * v;
    norm = norm > 0.0 ? 1.0 / std::sqrt(norm) : 1.0;
    for (int j = 0; j < n; ++j)
      g(row, j) = norm * cab[j];
    h(row++) = norm * pr.cab_value;
  }
  for (int v = 0; v < extra; ++v) {
    Basis(*poles, Cd(0.0, pr.passivity_omega[v]), phi.data());
    // Rows scaled to unit norm for the QR.
    double norm = 0.0;
    for (int j = 0; j < n; ++j)
      norm += phi[j].real() * phi[j].real();
    norm = norm > 0.0 ? 1.0 / std::sqrt(norm) : 1.0;
    for (int j = 0; j < n; ++j)
      g(row, j) = norm * phi[j].real();
    h(row++) = norm * pr.passivity_value[v];
  }
  const Eigen::VectorXd c = SolveConstrainedLs(m, rhs, g, h);
  if (!c.allFinite()) return false;
  int col = 0;
  for (ModalTerm& p : *poles) {
    p.c1 = c(col++);
    p.c2 = p.is_pair() ? c(col++) : 0.0;
  }
  return true;
}

double FitError(const RationalModel& model, const std::vector<double>& omega,
                const std::vector<Cd>& k, const std::vector<double>& w_re,
                const std::vector<double>& w_im) {
  double num = 0.0;
  double den = 0.0;
  for (std::size_t r = 0; r < omega.size(); ++r) {
    const Cd d = model.Evaluate(Cd(0.0, omega[r])) - k[r];
    num += w_re[r] * w_re[r] * d.real() * d.real() + w_im[r] * w_im[r] * d.imag() * d.imag();
    den += w_re[r] * w_re[r] * k[r].real() * k[r].real() +
           w_im[r] * w_im[r] * k[r].imag() * k[r].imag();
  }
  return den > 0.0 ? std::sqrt(num / den) : std::sqrt(num);
}

std::vector<double> CheckGrid(const RationalModel& model, double w_lo, double w_hi,
                              const RationalFitOptions& options) {
  std::vector<double> grid;
  const int n = std::max(options.check_points, 10);
  const double lo = std::log(w_lo / options.check_span);
  const double hi = std::log(w_hi * options.check_span);
  for (int i = 0; i < n; ++i)
    grid.push_back(std::exp(lo + (hi - lo) * i / (n - 1)));
  for (const ModalTerm& t : model.terms) {
    if (t.is_pair()) grid.push_back(t.im);
  }
  grid.push_back(1e4 * w_hi);  // the high-frequency asymptote -C A B / w^2
  std::sort(grid.begin(), grid.end());
  return grid;
}

// Grid frequencies where Re K(iw) has a negative local minimum.
std::vector<double> Violations(const RationalModel& model, const std::vector<double>& grid,
                               double tol, double w_hi, double* min_re) {
  std::vector<double> re(grid.size());
  *min_re = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    re[i] = model.Evaluate(Cd(0.0, grid[i])).real();
    *min_re = std::min(*min_re, re[i]);
  }
  std::vector<double> out;
  if (Cab(model.terms) > tol * w_hi * w_hi) {
    out.push_back(std::numeric_limits<double>::infinity());
    *min_re = std::min(*min_re, -Cab(model.terms) / (1e8 * w_hi * w_hi));  // at w = 1e4 w_hi
  }
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (re[i] >= -tol) continue;
    const bool left = i == 0 || re[i] <= re[i - 1];
    const bool right = i + 1 == grid.size() || re[i] <= re[i + 1];
    if (left && right) out.push_back(grid[i]);
  }
  return out;
}

}  // namespace

void ModalBasis(const std::vector<ModalTerm>& poles, std::complex<double> s,
                std::complex<double>* out) {
  int col = 0;
  for (const ModalTerm& p : poles) {
    if (p.is_pair()) {
      const Cd a(p.re, p.im);
      const Cd u = 1.0 / (s - a);
      const Cd v = 1.0 / (s - std::conj(a));
      out[col++] = u + v;
      out[col++] = Cd(0.0, 1.0) * (u - v);
    } else {
      out[col++] = 1.0 / (s - p.re);
    }
  }
}

int RationalModel::order() const {
  int n = 0;
  for (const ModalTerm& t : terms)
    n += t.states();
  return n;
}

std::complex<double> RationalModel::Evaluate(std::complex<double> s) const {
  Cd sum = 0.0;
  for (const ModalTerm& t : terms) {
    if (t.is_pair()) {
      const Cd a(t.re, t.im);
      const Cd r(t.c1, t.c2);
      sum += r / (s - a) + std::conj(r) / (s - std::conj(a));
    } else {
      sum += t.c1 / (s - t.re);
    }
  }
  return sum;
}

double RationalModel::MaxPoleReal() const {
  double m = -std::numeric_limits<double>::infinity();
  for (const ModalTerm& t : terms)
    m = std::max(m, t.re);
  return m;
}

RationalFit FitRationalOrder(const std::vector<double>& omega, const std::vector<Cd>& k, int order,
                             const RationalFitOptions& options, const FitWeights* weights) {
  RationalFit out;
  out.order = order;
  out.error = std::numeric_limits<double>::infinity();
  if (omega.size() < 2 || omega.size() != k.size() || order < 1) return out;
  std::vector<double> w_re(omega.size(), 1.0);
  std::vector<double> w_im(omega.size(), 1.0);
  if (weights != nullptr) {
    if (weights->re.size() == omega.size()) w_re = weights->re;
    if (weights->im.size() == omega.size()) w_im = weights->im;
  }
  double scale = 0.0;
  for (const Cd& v : k)
    scale = std::max(scale, std::abs(v));
  if (scale == 0.0) return out;
  const double w_lo = omega.front();
  const double w_hi = omega.back();

  ResidueProblem pr{&omega, &k, &w_re, &w_im, options.zero_at_origin, {}, {}};
  std::vector<ModalTerm> poles = StartingPoles(w_lo, w_hi, order);
  RationalModel best;
  double best_error = std::numeric_limits<double>::infinity();
  for (int it = 0; it < options.iterations; ++it) {
    poles = Relocate(poles, omega, k, w_re, w_im);
    std::vector<ModalTerm> trial = poles;
    if (!FitResidues(&trial, pr)) continue;
    RationalModel model{trial};
    const double e = FitError(model, omega, k, w_re, w_im);
    if (e < best_error) {
      best_error = e;
      best = model;
    }
  }
  if (best.terms.empty()) return out;

  // Passivity by residue perturbation, poles fixed: the least-squares residues subject to
  // Re K(iw_g) >= 0 on the check grid (and -C A B >= 0, the asymptote), by an active-set
  // method: add the most violated constraint as an equality, drop those whose Lagrange
  // multiplier turns negative, repeat.
  const std::vector<double> grid = CheckGrid(best, w_lo, w_hi, options);
  const double tol = 1e-12 * scale;
  double min_re = 0.0;
  std::vector<double> bad = Violations(best, grid, tol, w_hi, &min_re);
  if (options.enforce_passivity && !bad.empty()) {
    const int n = best.order();
    // Data matrix and constraint rows (normalised) for the fixed poles.
    const int rows = static_cast<int>(omega.size());
    Eigen::MatrixXd m(2 * rows, n);
    Eigen::VectorXd f(2 * rows);
    std::vector<Cd> phi(static_cast<std::size_t>(n));
    for (int r = 0; r < rows; ++r) {
      Basis(best.terms, Cd(0.0, omega[r]), phi.data());
      for (int j = 0; j < n; ++j) {
        m(2 * r, j) = w_re[r] * phi[j].real();
        m(2 * r + 1, j) = w_im[r] * phi[j].imag();
      }
      f(2 * r) = w_re[r] * k[r].real();
      f(2 * r + 1) = w_im[r] * k[r].imag();
    }
    const int ng = static_cast<int>(grid.size());
    Eigen::MatrixXd gi(ng + 1, n);  // inequality rows gi c >= 0
    for (int g = 0; g < ng; ++g) {
      Basis(best.terms, Cd(0.0, grid[g]), phi.data());
      for (int j = 0; j < n; ++j)
        gi(g, j) = phi[j].real();
    }
    {
      std::vector<double> cab(static_cast<std::size_t>(n));
      CabRow(best.terms, cab.data());
      for (int j = 0; j < n; ++j)
        gi(ng, j) = -cab[j];  // -C A B >= 0
    }
    for (int g = 0; g <= ng; ++g) {
      const double nrm = gi.row(g).norm();
      if (nrm > 0.0) gi.row(g) /= nrm;
    }
    Eigen::RowVectorXd g0(n);
    Basis(best.terms, Cd(0.0, 0.0), phi.data());
    for (int j = 0; j < n; ++j)
      g0(j) = phi[j].real();
    const double margin = 1e-9 * SolveLs(m, f).norm();  // on normalised rows: Re K > 0 strictly
    std::vector<int> active;
    Eigen::VectorXd c;
    bool ok = false;
    for (int it = 0; it < 4 * options.passivity_iterations; ++it) {
      const int na = static_cast<int>(active.size());
      const int ne = (options.zero_at_origin ? 1 : 0) + na;
      if (ne >= n) break;
      Eigen::MatrixXd ge(ne, n);
      Eigen::VectorXd he = Eigen::VectorXd::Zero(ne);
      int row = 0;
      if (options.zero_at_origin) ge.row(row++) = g0;
      for (int a : active) {
        ge.row(row) = gi.row(a);
        he(row++) = margin;
      }
      c = SolveConstrainedLs(m, f, ge, he);
      if (!c.allFinite()) break;
      // Multipliers: m^T (m c - f) = ge^T lambda.
      if (na > 0) {
        const Eigen::VectorXd grad = m.transpose() * (m * c - f);
        const Eigen::VectorXd lambda = ge.transpose().colPivHouseholderQr().solve(grad);
        int worst = -1;
        double most_negative = 0.0;
        for (int a = 0; a < na; ++a) {
          const double l = lambda((options.zero_at_origin ? 1 : 0) + a);
          if (l < most_negative) {
            most_negative = l;
            worst = a;
          }
        }
        if (worst >= 0) {
          active.erase(active.begin() + worst);
          continue;
        }
      }
      const Eigen::VectorXd slack = gi * c;
      Eigen::Index g_min = 0;
      const double s_min = slack.minCoeff(&g_min);
      if (s_min >= -1e-12 * c.norm()) {
        ok = true;
        break;
      }
      if (std::find(active.begin(), active.end(), static_cast<int>(g_min)) != active.end()) break;
      active.push_back(static_cast<int>(g_min));
    }
    if (ok) {
      RationalModel model = best;
      int col = 0;
      for (ModalTerm& t : model.terms) {
        t.c1 = c(col++);
        t.c2 = t.is_pair() ? c(col++) : 0.0;
      }
      double mr = 0.0;
      if (Violations(model, grid, tol, w_hi, &mr).empty()) {
        best = model;
        best_error = FitError(best, omega, k, w_re, w_im);
        out.passivity_rounds = static_cast<int>(active.size());
      }
    }
  }
  Violations(best, grid, tol, w_hi, &min_re);

  out.model = best;
  out.error = best_error;
  out.target_met = best_error <= options.target_error;
  out.max_pole_real = best.MaxPoleReal();
  out.stable = out.max_pole_real < 0.0;
  out.k0_relative = std::abs(best.Evaluate(Cd(0.0, 0.0))) / scale;
  out.min_real_relative = min_re / scale;
  out.passive = min_re >= -tol && Cab(best.terms) <= tol * w_hi * w_hi;
  return out;
}

RationalFit FitRational(const std::vector<double>& omega, const std::vector<Cd>& k,
                        const RationalFitOptions& options, const FitWeights* weights) {
  RationalFit best_passive;
  RationalFit best_any;
  best_passive.error = best_any.error = std::numeric_limits<double>::infinity();
  const int lo = std::max(options.min_order, options.zero_at_origin ? 2 : 1);
  for (int n = lo; n <= options.max_order; ++n) {
    RationalFit fit = FitRationalOrder(omega, k, n, options, weights);
    if (!fit.stable) continue;
    const bool passive = fit.passive || !options.enforce_passivity;
    if (passive && fit.target_met) return fit;
    if (passive && fit.error < best_passive.error) best_passive = fit;
    if (fit.error < best_any.error) best_any = fit;
  }
  return std::isfinite(best_passive.error) ? best_passive : best_any;
}

}  // namespace liftsim
