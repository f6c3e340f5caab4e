#pragma once
// Identification of one radiation transfer function K(s) from its frequency response
// K(iw) = B(w) + i w (A(w) - A_inf) (see retardation.h), as a real rational function in partial
// fractions
//
//   K(s) = sum_real  c / (s - p)  +  sum_pairs [ r / (s - a) + conj(r) / (s - conj(a)) ],
//
// i.e. a state-space model in real modal (block-diagonal) form with no feed-through (strictly
// proper by construction: every term has relative degree 1).
//
// Method: vector fitting (Gustavsen & Semlyen 1999): starting poles spread over the data band;
// each iteration solves the linearised least-squares problem sigma(s) K(s) ~ (sigma K)(s) for a
// weighting function sigma with the current poles, whose zeros become the new poles (the
// Sanathanan-Koerner reweighting is implicit in it); unstable poles are reflected into the left
// half plane. With the poles fixed, the residues come from a linear least-squares fit that holds
// K(0) = 0 exactly (a linear equality on the residues, eliminated by a null-space basis). The
// partial-fraction basis is far better conditioned than the monomial coefficients of P(s)/Q(s).
// Passivity (Re K(iw) >= 0) is checked on a dense logarithmic grid well beyond the data; where it
// fails, the negative local minima of Re K become equality constraints Re K(iw_v) = small margin
// of the residue problem (poles unchanged) and the fit is repeated until none is left (residue
// perturbation: the least-squares-closest passive residues for those constraints).
//
// Build-time code (allocates); nothing here runs in the real-time step.

#include <complex>
#include <vector>

namespace liftsim {

// One modal term: a real pole (im == 0) with residue c1, or a complex pair re +- i im (im > 0)
// with residue c1 + i c2 for the pole re + i im. Real realisation: real pole A = re, B = 1,
// C = c1; pair A = [re im; -im re], B = [2; 0], C = [c1 c2].
struct ModalTerm {
  double re = 0.0;
  double im = 0.0;
  double c1 = 0.0;
  double c2 = 0.0;
  bool is_pair() const { return im > 0.0; }
  int states() const { return is_pair() ? 2 : 1; }
};

struct RationalModel {
  std::vector<ModalTerm> terms;
  int order() const;
  std::complex<double> Evaluate(std::complex<double> s) const;
  double MaxPoleReal() const;  // the largest real part over the poles (< 0: stable)
};

// The real basis of the modal form at s, in the order of `poles` (their residues unused): one
// function per real pole p, 1 / (s - p); two per pair a, conj(a): 1/(s - a) + 1/(s - conj(a)) and
// i (1/(s - a) - 1/(s - conj(a))). Then K(s) = sum_n x_n phi_n(s) with x = (c1) for a real pole
// and (c1, c2) for a pair, i.e. K is linear in the residues. `out` holds order() values.
void ModalBasis(const std::vector<ModalTerm>& poles, std::complex<double> s,
                std::complex<double>* out);

struct RationalFitOptions {
  int min_order = 2;
  int max_order = 10;
  double target_error = 0.03;  // normalised error (see RationalFit::error) that stops the search
  int iterations = 40;         // vector-fitting pole relocations per order
  bool zero_at_origin = true;
  bool enforce_passivity = true;
  int passivity_iterations = 30;
  // Passivity grid: log-spaced from omega_lo / check_span to omega_hi * check_span.
  double check_span = 1000.0;
  int check_points = 20000;
};

struct RationalFit {
  RationalModel model;
  int order = 0;
  // sqrt(sum |K_fit(iw_k) - K_k|^2 / sum |K_k|^2) over the fitted frequencies (real and
  // imaginary parts weighted as in the fit).
  double error = 0.0;
  bool target_met = false;
  bool stable = false;
  double max_pole_real = 0.0;
  double k0_relative = 0.0;        // |K_fit(0)| / max_k |K_k|
  bool passive = false;            // min over the check grid of Re K_fit(iw) >= -1e-9 max |K_k|
  double min_real_relative = 0.0;  // that minimum divided by max_k |K_k|
  int passivity_rounds = 0;        // residue perturbation rounds used (0: passive as fitted)
};

// Optional per-frequency weights of the real and imaginary parts of the residual (default 1);
// e.g. zero on the imaginary part where A(w) is unreliable but B(w) is not.
struct FitWeights {
  std::vector<double> re;
  std::vector<double> im;
};

// Fit of a fixed order n >= 1 (n / 2 complex pairs, plus one real pole when n is odd; the
// relocation may trade pairs for real poles).
RationalFit FitRationalOrder(const std::vector<double>& omega,
                             const std::vector<std::complex<double>>& k, int order,
                             const RationalFitOptions& options = {},
                             const FitWeights* weights = nullptr);

// The lowest order in [min_order, max_order] whose fit is passive with error <= target_error;
// failing that, the passive fit with the smallest error (then the smallest error of all).
// With enforce_passivity false (off-diagonal pairs), passivity is not a criterion.
RationalFit FitRational(const std::vector<double>& omega,
                        const std::vector<std::complex<double>>& k,
                        const RationalFitOptions& options = {},
                        const FitWeights* weights = nullptr);

}  // namespace liftsim
