#pragma once
// The radiation memory term of the Cummins equation as a state-space model, per vessel:
//
//   (M + A_inf) nu' + mu + ... = tau,   mu_i(t) = sum_j int_0^t K_ij(t - s) nu_j(s) ds,
//
// realised as x' = A_r x + B_r nu, mu = C_r x (no feed-through), one single-input single-output
// block per significant DOF pair (i, j): input nu_j, output mu_i, in real modal form (1x1 and 2x2
// diagonal blocks, see rational_fit.h).
//
// Build time (allocates, may fail with a message): FitRadiationSystem() identifies the pairs from
// a HydroDatabase, CheckRadiationSystem() verifies stability, strict properness, K(0) = 0 and
// passivity, DiscretiseRadiation() computes the exact hold-equivalent discrete model once for the
// fixed step. Run time (noexcept, no allocation, deterministic): RadiationForce() and
// AdvanceRadiation() on a fixed-capacity RadiationState that lives in the simulation State.

#include <Eigen/Core>
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "liftsim/rt_core/hydro_database.h"
#include "liftsim/rt_core/radiation/rational_fit.h"
#include "liftsim/rt_core/radiation/retardation.h"
#include "liftsim/rt_core/spatial.h"

namespace liftsim {

// Radiation states per vessel. The ITI barge fit uses 48 (3 % target) or 81 (1 %) as fitted, the
// 1 % fit 97 with its coupled-passivity terms (see docs/radiation.md); a ship with all six
// diagonal terms and the four couplings of port-starboard symmetry at order 10 needs 100; the
// supply vessel 64 at 1 %, 92 at 0.5 % (with its low-frequency A as it is,
// low_frequency_consistency 0: 107 as fitted, 159 with the extra poles of its coupled-passivity
// correction).
inline constexpr int kMaxRadiationStates = 192;

using CMat6 = Eigen::Matrix<std::complex<double>, 6, 6>;

// ---------------------------------------------------------------------------------------------
// Continuous-time model.

struct RadiationPair {
  int row = 0;  // output: force/moment DOF i (0..5)
  int col = 0;  // input: velocity DOF j (0..5)
  RationalModel k;
};

struct RadiationSystem {
  std::vector<RadiationPair> pairs;
  int num_states() const;
  CMat6 FrequencyResponse(double omega_radps) const;  // K(iw), 6x6
};

// Dense realisation (A_r, B_r, C_r) of the whole system, states in pair order.
void RealiseStateSpace(const RadiationSystem& system, Eigen::MatrixXd* a, Eigen::MatrixXd* b,
                       Eigen::MatrixXd* c);

// A general strictly proper model x' = A x + B nu, mu = C x (e.g. a WAMIT or HydroDyn .ss file)
// brought into the pair form by an eigendecomposition of A: each mode contributes its residue
// c_i b_j to pair (i, j) (a mode that feeds several pairs is repeated in each). A must be
// diagonalisable with stable eigenvalues; residues below rel_tol of the largest are dropped.
std::string RadiationSystemFromStateSpace(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                          const Eigen::MatrixXd& c, RadiationSystem* out,
                                          double rel_tol = 1e-9);

// ---------------------------------------------------------------------------------------------
// Identification from a database.

// Coupled passivity by residue perturbation (EnforceCoupledPassivityByResidues), the fallback of
// FitRadiationSystem when the band-pass damping correction is refused.
struct ResiduePassivityOptions {
  // Extra pole pairs given to each perturbed pair, at these multiples of the pair's lowest fitted
  // frequency w_lo, damping ratio `extra_zeta`: freedom where the data say nothing (below the
  // data and at its low edge), so that the residues can be corrected there without moving the
  // fit inside the data. Each costs 2 states per block (a coupling has two blocks).
  std::vector<double> extra_poles = {1.0, 1.0 / 3.0};
  double extra_zeta = 0.5;
  // Required smallest eigenvalue of the damping matrix normalised by its fitted diagonal,
  // D^-1/2 Re K(iw) D^-1/2, at the cut frequencies (1 - margin: how close to the Cauchy-Schwarz
  // bound |Re K_ij| <= sqrt(Re K_ii Re K_jj) a coupling may come).
  double margin = 0.02;
  int max_iterations = 100;
  // Refused (system left as it was) when a perturbed pair's normalised error against its data
  // grows by more than this (absolute, e.g. 0.005: from 0.4 % to 0.9 %).
  double max_error_increase = 0.005;
  // The check band is [w_lo / span, w_hi * span] of the data, with `points` log-spaced points.
  double span = 1e4;
  int points = 6000;
};

struct RadiationFitOptions {
  RationalFitOptions rational;
  // Diagonal pair (i, i) gets states when max_w B_ii(w) >= diagonal_significance *
  // max_w w |A_ii(w)| (damping against inertial reactance: a damping-ratio-like measure).
  double diagonal_significance = 1e-3;
  // Off-diagonal pair (i, j) gets states when max_w |B_ij(w)| >= coupling_significance *
  // sqrt(max_w B_ii(w) max_w B_jj(w)).
  double coupling_significance = 0.02;
  // Fit (B_ij + B_ji) / 2 and (A_ij + A_ji) / 2 once and use it for both (i, j) and (j, i), so
  // the fitted K(iw) is symmetric and its damping matrix is Re K.
  bool symmetrise = true;
  // Frequencies used by the fit (the data outside is ignored).
  double omega_min_radps = 0.0;
  double omega_max_radps = 1e300;
  // Irregular frequencies (spurious spikes of BEM panel codes without irregular-frequency
  // removal): where the second difference of w A_ij(w) exceeds irregular_threshold times that of
  // B_ij(w) nearby (and 1 % of max |K|): there A jumps while B does not, unlike at a physical
  // resonance. The fit then uses B up to irregular_margin_re and A up to irregular_margin_im
  // times the lowest such frequency (A is spoiled over a wider band than B).
  bool cut_at_irregular_frequencies = true;
  double irregular_threshold = 30.0;
  double irregular_margin_re = 0.9;
  double irregular_margin_im = 0.6;
  // Coupled passivity: the whole 6x6 damping Re K(iw) must be positive semi-definite, not only
  // its diagonal. Where the fitted couplings make it indefinite (nearly singular surge-pitch or
  // sway-roll damping, as the ITI barge's), a little damping is added where it is missing: in
  // each round, at the worst frequency of CheckRadiationSystem, the dominant DOF i of each
  // eigenvector with a (comparable) negative eigenvalue gets a band-pass term
  //   dK_ii(s) = eps_i 2 zeta w_b s / (s^2 + 2 zeta w_b s + w_b^2),  zeta = 0.5,
  // (passive, strictly proper, zero at s = 0; Re dK_ii(i w_b) = eps_i), eps_i sized to lift the
  // smallest eigenvalue above zero over the whole negative band around that frequency with a
  // 20 % margin, until CheckRadiationSystem finds the system passive (at most
  // max_passivity_rounds rounds, 2 states per DOF and round; reported). The fit's own poles and
  // residues are not changed. Still not passive after the rounds, or a correction above
  // max_passivity_added of a DOF's peak damping: the system is left as fitted and the report
  // says so (the fit does not fail; CheckRadiationSystem gives the verdict), and the residue
  // perturbation below is tried.
  bool enforce_coupled_passivity = true;
  int max_passivity_rounds = 12;
  double max_passivity_added = 0.02;
  // When that correction is refused (the deficit is not missing damping but a fit's
  // extrapolation where the data say nothing: the supply vessel's couplings below its data, with
  // its low-frequency A as it is), the fits of the DOFs concerned are corrected instead by
  // residue perturbation (EnforceCoupledPassivityByResidues): least change of their fit to the
  // data, poles kept plus a few extra poles below the data, subject to Re K(iw) positive
  // semi-definite at every frequency. Refused in turn (reported) if a pair's fit error grows by
  // more than residue_passivity.max_error_increase.
  bool perturb_residues_for_passivity = true;
  ResiduePassivityOptions residue_passivity;
  // Causality at the low-frequency end. The retardation function K(t) (retardation.h) and with it
  // the direct convolution depend on B(w) only; their Im K(iw) = -int_0^T K(t) sin(w t) dt is the
  // causal counterpart of B (Ogilvie, T = ogilvie.memory_s). From the lowest fitted frequency up,
  // as long as the database's Im K = w (A(w) - A_inf) differs from it by more than
  // low_frequency_consistency x max_w |K(iw)| of the pair, A contradicts B there (strip theory's
  // A at low frequencies: the supply vessel's A at 0.105..0.33 rad/s, docs/radiation.md), and
  // the fit uses the causal Im K of B instead of the database's A at those frequencies. Stops at
  // the first consistent frequency; 0 disables. Databases whose A and B agree (WAMIT, the
  // analytic ones) are not affected.
  double low_frequency_consistency = 0.02;
  // Below the lowest tabulated frequency w1 the data say nothing and the fit is free (damping
  // bumps of its poles there feed the slow part of free decays). The retardation function assumes
  // B(w) = B(w1) w / w1 there (B(0) = 0); the fit gets points at these fractions of w1 with that B
  // and its causal Im K (as above), when that ramp carries damping: B(w1) at least
  // low_frequency_points_min_damping x max_w |B(w)| of the pair (the supply vessel's heave and
  // pitch, 18-21 %; not the barge, whose B vanishes at its lowest frequency). Only when the fit
  // window starts at the first tabulated frequency. Empty: none.
  std::vector<double> low_frequency_points = {0.25, 0.5, 0.75};
  double low_frequency_points_min_damping = 0.01;
  // When the database lacks A_inf, it is estimated with Ogilvie's relation.
  OgilvieOptions ogilvie;
  int max_states = kMaxRadiationStates;
};

struct RadiationPairReport {
  int row = 0;
  int col = 0;
  double max_damping = 0.0;  // max_w |B_ij(w)| (symmetrised)
  bool fitted = false;       // false: skipped as negligible
  int order = 0;
  // Normalised frequency-response error of the fit against the database where the fit uses it:
  // B at every frequency of the window, A from omega_fit_min_im to omega_fit_max_im (not the
  // points added below the data, nor the causal values that replace A at its low end).
  double error = 0.0;
  // ... of the final model (after a residue perturbation for coupled passivity; else = error)
  double error_final = 0.0;
  int extra_pole_pairs = 0;  // poles added by that perturbation
  bool passive = true;       // (diagonal pairs) Re K_ii(iw) >= 0 everywhere
  int passivity_rounds = 0;
  double omega_fit_min = 0.0;
  double omega_fit_max = 0.0;
  double omega_fit_max_im = 0.0;  // A(w) used up to here
  // ... and from here (above the frequencies where A contradicts B, low_frequency_consistency;
  // = omega_fit_min when none)
  double omega_fit_min_im = 0.0;
  int low_frequency_replaced = 0;  // frequencies whose A is replaced by the causal Im K of B
  int low_frequency_points = 0;    // points added below the data (low_frequency_points)
  double omega_irregular = 0.0;    // lowest irregular frequency found (inf: none)
  int points = 0;
};

struct RadiationFitReport {
  std::vector<RadiationPairReport> pairs;  // i <= j when symmetrised
  bool a_inf_estimated = false;
  Mat6 a_inf = Mat6::Zero();         // the A_inf used for K(iw) = B + iw (A - A_inf)
  Mat6 a_inf_spread = Mat6::Zero();  // Ogilvie's RMS spread when estimated
  int num_states = 0;
  int passivity_terms = 0;          // band-pass terms added for coupled passivity
  int passivity_terms_needed = 0;   // ... or that it would have needed, when rejected
  bool passivity_rejected = false;  // correction too large (or failed): not applied
  // max over i and w of the added Re dK_ii(iw) (all rounds) / max_w Re K_ii(iw) as fitted.
  double passivity_max_added = 0.0;
  double min_damping_as_fitted = 0.0;  // CheckRadiationSystem's min_damping_relative before
  double min_damping_final = 0.0;      // ... after the enforcement
  // Coupled passivity by residue perturbation (when the band-pass correction was refused).
  bool residues_perturbed = false;             // applied
  bool residue_perturbation_rejected = false;  // tried, not applied (see residue_message)
  std::string residue_message;                 // why not, when rejected
  int perturbed_pairs = 0;                     // fitted pairs (i <= j) whose residues changed
  int extra_pole_pairs = 0;                    // poles added over those pairs (2 states each block)
  int residue_iterations = 0;                  // cutting-plane iterations
  int residue_cuts = 0;                        // constraints (frequency, eigenvector) used
  double residue_min_damping_as_fitted = 0.0;  // scaled min eigenvalue, on its wider check band
  double residue_check_lo = 0.0;               // that band [rad/s]
  double residue_check_hi = 0.0;
  // Over the perturbed pairs: the largest increase of the normalised fit error, and the largest
  // change of the damping |Re dK_ij(iw)| / sqrt(peak_i peak_j) (peak: max_w Re K_ii as fitted)
  // at the data's frequencies, anywhere within their range (between them), and outside it.
  double residue_max_error_increase = 0.0;
  double residue_max_change_at_data = 0.0;
  double residue_max_change_in_data = 0.0;
  double residue_max_change_outside = 0.0;
  std::string Summary() const;  // one line per pair, for logs and docs
};

// Identifies the pairs of `db` (needs omega, A(w), B(w); A_inf from the database or estimated).
// Returns an empty string on success, else what went wrong (no data, over capacity, a fit that
// is unstable or not passive).
std::string FitRadiationSystem(const HydroDatabase& db, const RadiationFitOptions& options,
                               RadiationSystem* out, RadiationFitReport* report = nullptr);

// The coupled-passivity enforcement of FitRadiationSystem (RadiationFitOptions::
// enforce_coupled_passivity) on any system: adds band-pass damping terms to diagonal pairs
// (which must exist for the DOFs concerned) and sets report's passivity_terms,
// passivity_max_added, min_damping_as_fitted and min_damping_final (not its num_states); a
// correction above max_added (relative) is not applied (passivity_rejected).
void EnforceCoupledPassivity(int max_rounds, double max_added, RadiationSystem* system,
                             RadiationFitReport* report);

// What one fitted pair was fitted to (i <= j; the model of a coupling serves (i, j) and (j, i)).
struct RadiationPairData {
  int row = 0;
  int col = 0;
  std::vector<double> omega;            // ascending
  std::vector<std::complex<double>> k;  // K(iw) = B + i w (A - A_inf)
  FitWeights weights;                   // as the fit used them (empty: 1)
};

// Coupled passivity by residue perturbation of the fits of the DOFs concerned (Gustavsen and
// Semlyen's passivity enforcement of a rational admittance matrix, in least-distance form):
//
//   min  sum_p e_p(x_p)^2,   e_p^2 = sum_k |K_p(iw_k; x_p) - K_pk|^2_W / sum_k |K_pk|^2_W,
//   s.t. K_p(0; x_p) = 0 and  lambda_min( D(w)^-1/2 Re K(iw; x) D(w)^-1/2 ) >= margin  for all w,
//
// over the residues x_p (K is linear in them) of each pair p among those DOFs, their fitted poles
// kept plus ResiduePassivityOptions::extra_poles; D(w) = diag(Re K_ii(iw)) as fitted. The
// semi-infinite constraint is imposed by cutting planes: at a frequency w where the current
// lambda_min < 0, with v its eigenvector, v^T D^-1/2 Re K(iw; x) D^-1/2 v >= margin is linear in
// x and necessary (lambda_min <= any Rayleigh quotient); the least-distance problem with all cuts
// so far is solved exactly (Lawson-Hanson LDP/NNLS), new cuts are added where it is still
// indefinite, until CheckRadiationSystem finds the whole system passive over
// [w_lo / span, w_hi * span]. Poles stay stable, K(0) = 0 and no feed-through hold by
// construction. The DOFs are those of the eigenvectors of the negative eigenvalues, closed over
// the fitted couplings; `data` must hold every fitted pair among them. Not applied
// (report->residue_message) if it fails or a pair's error grows by more than
// options.max_error_increase. Sets the residue_* fields, perturbed_pairs, extra_pole_pairs,
// min_damping_final and each perturbed pair's error_final and extra_pole_pairs in report->pairs
// (not num_states).
void EnforceCoupledPassivityByResidues(const std::vector<RadiationPairData>& data,
                                       const ResiduePassivityOptions& options,
                                       RadiationSystem* system, RadiationFitReport* report);

// ---------------------------------------------------------------------------------------------
// Checks.

// Tolerance of the passivity verdict, relative to the DOF's peak damping (the scaled measure of
// RadiationChecks). Not 0 or 1e-9: the diagonal fits' residue perturbation pins Re K_ii to its
// margin at the points of its own grid, and between them Re K_ii dips by up to ~1e-7 of its peak
// in bands ~1e-3 rad/s wide (ITI barge: heave -6.6e-8 at 2.883 rad/s, roll -1.1e-7 at
// 2.659 rad/s, with no coupling at all); whether a check grid sees them is luck. 1e-6 is the
// resolution of the data (a BEM database prints 5-6 significant digits) and three decades below
// the coupled deficits the enforcement is for (-4.7e-3 for the barge); what such a dip could
// feed into a motion is far below any vessel's viscous damping.
inline constexpr double kPassivityTolerance = 1e-6;

struct RadiationChecks {
  bool stable = false;
  double max_pole_real = 0.0;           // max Re(eig A_r)
  bool strictly_proper = true;          // D = 0: true by construction of the modal form
  double max_k0 = 0.0;                  // max_ij |K_ij(0)|
  double max_k0_relative = 0.0;         // ... / max_ij,w |K_ij(iw)| over the grid
  bool zero_at_origin = false;          // max_k0_relative <= 1e-9
  double min_damping_eigenvalue = 0.0;  // min over the grid of the smallest eigenvalue of Re K
  double min_damping_relative = 0.0;    // ... / max over the grid of the largest eigenvalue
  double worst_omega = 0.0;             // where the minimum occurs
  bool passive = false;                 // min_damping_relative >= -kPassivityTolerance
};

// Passivity on a log grid of `points` frequencies from omega_lo to omega_hi (plus the poles'
// frequencies, and each local minimum near zero refined between its neighbours): the damping
// matrix Re K(iw) = (K + K^H)/2 of a symmetric K must be positive semi-definite (for one pair:
// Re K_ii(iw) >= 0). Also checks every diagonal pair on its own. DOFs without any damping
// (max_w Re K_ii = 0, e.g. surge in strip theory) are left out of the eigenproblem: their zero
// row only adds an exact zero eigenvalue (the fit gives them no couplings).
RadiationChecks CheckRadiationSystem(const RadiationSystem& system, double omega_lo = 1e-3,
                                     double omega_hi = 1e3, int points = 4000);

// ---------------------------------------------------------------------------------------------
// Real-time model.

enum class RadiationHold {
  kZeroOrder,   // nu held at nu_begin over the step
  kFirstOrder,  // nu linear from nu_begin to nu_end over the step (the default: O(dt^2))
};

// Exact discretisation on the fixed step: for each block, exp([A B 0; 0 0 1; 0 0 0] dt) gives
// Ad = e^{A dt}, G0 = int_0^dt e^{A s} ds B and G1 = (1/dt) int_0^dt e^{A s} (dt - s) ds B;
// x_{k+1} = Ad x_k + (G0 - G1) u_k + G1 u_{k+1} (first-order hold) or Ad x_k + G0 u_k (zero).
struct RadiationModel {
  struct Block2 {
    double ad[4] = {};  // row-major 2x2
    double g_begin[2] = {};
    double g_end[2] = {};
    double c[2] = {};
    int in = 0;   // velocity DOF
    int out = 0;  // force DOF
  };
  struct Block1 {
    double ad = 0.0;
    double g_begin = 0.0;
    double g_end = 0.0;
    double c = 0.0;
    int in = 0;
    int out = 0;
  };
  double dt_s = 0.0;
  RadiationHold hold = RadiationHold::kFirstOrder;
  int num_states = 0;  // 2 * blocks2.size() + blocks1.size(); states of blocks2 come first
  std::vector<Block2> blocks2;
  std::vector<Block1> blocks1;
  bool empty() const { return num_states == 0; }
};

// Radiation filter states of one vessel: plain value, fixed capacity (part of State).
struct RadiationState {
  std::array<double, kMaxRadiationStates> x{};
};

std::string DiscretiseRadiation(const RadiationSystem& system, double dt_s, RadiationHold hold,
                                RadiationModel* out);

// mu = C_r x: the memory term (it enters the equation of motion as + mu on the left).
Vec6 RadiationMemory(const RadiationModel& model, const RadiationState& state) noexcept;

// The radiation memory force on the vessel at V's origin, in V: -mu. Depends on the state only
// (no feed-through), so it is explicit at the start of the step, whatever nu is.
inline Vec6 RadiationForce(const RadiationModel& model, const RadiationState& state) noexcept {
  return -RadiationMemory(model, state);
}

// Advances the states over one step dt, given the body velocity nu = V_WV_V at the start and
// at the end of the step (the zero-order hold ignores nu_end).
void AdvanceRadiation(const RadiationModel& model, const Vec6& nu_begin, const Vec6& nu_end,
                      RadiationState* state) noexcept;

}  // namespace liftsim
