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
  char line[256];
  for (const RadiationPairReport& p : pairs) {
    if (!p.fitted) {
      std::snprintf(line, sizeof line, "K%d%d: skipped (max |B| %.4g)\n", p.row + 1, p.col + 1,
                    p.max_damping);
    } else {
      std::snprintf(line, sizeof line,
                    "K%d%d: order %d, error %.4f, %d points %.3g..%.3g rad/s (A to %.3g), "
                    "irregular %.3g, passive %s%s\n",
                    p.row + 1, p.col + 1, p.order, p.error, p.points, p.omega_fit_min,
                    p.omega_fit_max, p.omega_fit_max_im, p.omega_irregular,
                    p.passive ? "yes" : "no",
                    p.passivity_rounds > 0 ? " (residues perturbed)" : "");
    }
    s += line;
  }
  std::snprintf(line, sizeof line, "states: %d%s\n", num_states,
                a_inf_estimated ? ", A_inf estimated (Ogilvie)" : "");
  s += line;
  return s;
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
      std::vector<double> omega;
      std::vector<Cd> kdata;
      FitWeights weights;
      for (std::size_t k = 0; k < s.omega.size(); ++k) {
        if (s.omega[k] < options.omega_min_radps || s.omega[k] > w_max_re) continue;
        omega.push_back(s.omega[k]);
        kdata.push_back({s.b[k], s.omega[k] * (s.a[k] - a_inf)});
        weights.re.push_back(1.0);
        weights.im.push_back(s.omega[k] <= w_max_im ? 1.0 : 0.0);
      }
      if (omega.size() < 4) {
        return db.source + ": radiation fit of K" + std::to_string(i + 1) + std::to_string(j + 1) +
               ": fewer than four frequencies in the fit window";
      }
      RationalFitOptions ro = options.rational;
      // Only the diagonal terms must be passive on their own; the couplings are checked with
      // the whole damping matrix (CheckRadiationSystem).
      if (i != j) ro.enforce_passivity = false;
      const RationalFit fit = FitRational(omega, kdata, ro, &weights);
      pr.fitted = true;
      pr.order = fit.order;
      pr.error = fit.error;
      pr.passive = fit.passive || i != j;
      pr.passivity_rounds = fit.passivity_rounds;
      pr.omega_fit_min = omega.front();
      pr.omega_fit_max = omega.back();
      pr.omega_fit_max_im = std::min(w_max_im, omega.back());
      pr.points = static_cast<int>(omega.size());
      rep.pairs.push_back(pr);
      if (!fit.stable) {
        return db.source + ": radiation fit of K" + std::to_string(i + 1) + std::to_string(j + 1) +
               " is not stable";
      }
      sys.pairs.push_back({i, j, fit.model});
      if (options.symmetrise && i != j) sys.pairs.push_back({j, i, fit.model});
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
  std::vector<double> grid(static_cast<std::size_t>(std::max(points, 2)));
  for (std::size_t k = 0; k < grid.size(); ++k) {
    grid[k] = omega_lo * std::pow(omega_hi / omega_lo,
                                  static_cast<double>(k) / static_cast<double>(grid.size() - 1));
  }
  for (const RadiationPair& p : system.pairs) {
    for (const ModalTerm& t : p.k.terms) {
      if (t.is_pair()) grid.push_back(t.im);
    }
  }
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
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const CMat6 h = 0.5 * (k[g] + k[g].adjoint());
    const Eigen::SelfAdjointEigenSolver<CMat6> es_raw(h, Eigen::EigenvaluesOnly);
    out.min_damping_eigenvalue = std::min(out.min_damping_eigenvalue, es_raw.eigenvalues()(0));
    const CMat6 hs = s.asDiagonal() * h * s.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<CMat6> es(hs, Eigen::EigenvaluesOnly);
    if (es.eigenvalues()(0) < out.min_damping_relative) {
      out.min_damping_relative = es.eigenvalues()(0);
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
  if (system.pairs.empty()) out.min_damping_eigenvalue = out.min_damping_relative = 0.0;
  out.passive = out.min_damping_relative >= -1e-9;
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
