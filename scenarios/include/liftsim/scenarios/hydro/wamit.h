#pragma once
// WAMIT output readers (WAMIT User Manual v7, input and output file chapters) and the OpenFAST
// HydroDyn state-space radiation file (.ss). See docs/hydro.md for the formats and conventions.
//
// WAMIT's body frame is V's convention already (x forward, y port, z up at the body origin,
// BETA = direction the waves travel, from +x counter-clockwise, time dependence e^{+i w t}), so
// the readers only re-dimensionalise (rho, g, ULEN) and sort. The body origin of the WAMIT run
// must be V's origin (midship, centreline, waterline); the readers do not move reference points.
//
// Non-dimensional forms (L = ULEN), dimensional values are what the readers return:
//   A_ij = Abar rho L^k,  B_ij = Bbar rho L^k w,  k = 3 + (number of i, j in 4..6)
//   X_i  = Xbar rho g L^m per metre of wave amplitude, m = 2 (i <= 3) or 3 (i >= 4)
//   C_ij = Cbar rho g L^k, k = 2 + (number of i, j in 4..6)
//   xi_i = xibar L^-n per metre of wave amplitude, n = 0 (i <= 3) or 1 (i >= 4) (.4 RAOs)

#include <array>
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "liftsim/rt_core/hydro_database.h"
#include "liftsim/rt_core/spatial.h"
#include "liftsim/scenarios/hydro/result.h"
#include "liftsim/scenarios/hydro/rigid_body.h"

namespace liftsim::scenarios::hydro {

struct WamitScaling {
  double water_density_kgpm3 = 1025.0;
  double gravity_mps2 = 9.80665;
  double ulen_m = 1.0;  // WAMIT's ULEN
};

// .1: added mass and damping. PER = -1 is the zero-frequency limit, PER = 0 the infinite
// frequency limit (A only), PER > 0 a wave period [s] (w = 2 pi / PER). WAMIT lists only the
// (i, j) pairs it computed; every positive period must list the same pairs.
struct WamitRadiation {
  std::string file;
  std::vector<double> omega_radps;  // ascending
  std::vector<Mat6> added_mass;     // dimensional, per frequency
  std::vector<Mat6> damping;
  std::vector<std::pair<int, int>> pairs;  // 0-based (i, j) listed for the wave periods
  bool has_zero_frequency = false;
  Mat6 added_mass_zero = Mat6::Zero();
  bool has_infinite_frequency = false;
  Mat6 added_mass_infinite = Mat6::Zero();
};
Result<WamitRadiation> ReadWamit1(const std::string& path, const WamitScaling& scaling);

// .3 (excitation, "PER BETA I Mod Pha Re Im") or .4 (motion RAOs, same columns): complex
// amplitudes per metre of wave amplitude on a full period x heading grid. Re and Im are used;
// Mod and Pha must agree with them. Modes the file does not list are zero (modes_present false).
struct WamitWaveTable {
  std::string file;
  std::vector<double> omega_radps;  // ascending
  std::vector<double> heading_rad;  // ascending (BETA, converted from degrees)
  std::vector<Complex6> values;     // [i_omega * heading_rad.size() + i_heading], dimensional
  std::array<bool, 6> modes_present{};
};
Result<WamitWaveTable> ReadWamit3(const std::string& path, const WamitScaling& scaling);
Result<WamitWaveTable> ReadWamit4(const std::string& path, const WamitScaling& scaling);

// .hst: "I J Cbar" lines, all 36 pairs (as WAMIT writes them), dimensional result. As written by
// WAMIT it holds hydrostatics and the gravity terms of the body mass; the OpenFAST-style files (the
// ITI barge) hold hydrostatics only.
Result<Mat6> ReadWamitHst(const std::string& path, const WamitScaling& scaling);

// .frc, the force control file (the WAMIT manual's FRC section), in either alternative form:
// form 1 (IALTFRC = 1): header, IOPTN(1..9), VCG, XPRDCT (3 lines of radii of gyration [m],
//   I_ij = m r_ij |r_ij| about the body origin), NBETAH, [BETAH], NFIELD, [XFIELD lines];
//   the mass is not in the file (WAMIT takes rho * displaced volume from the run).
// form 2 (IALTFRC = 2): header, IOPTN, RHO, XCG YCG ZCG, IMASS [6 lines of the dimensional mass
//   matrix about the body origin], IDAMP [6 lines], ISTIF [6 lines], NBETAH, ..., NFIELD, ...
// Values may be followed by comments on their line, as WAMIT allows.
struct WamitFrc {
  std::string file;
  int form = 0;                             // 1 or 2
  double vcg_m = 0.0;                       // form 1: z of the CoG; form 2: ZCG
  Vec3 p_G_m = Vec3::Zero();                // form 2: XCG YCG ZCG (form 1: (0, 0, VCG))
  Mat3 radii_of_gyration_m = Mat3::Zero();  // form 1
  double water_density_kgpm3 = 0.0;         // form 2
  bool has_mass_matrix = false;             // form 2 with IMASS = 1
  Mat6 mass_matrix = Mat6::Zero();          // dimensional, about the body origin
  bool has_external_damping = false;
  Mat6 external_damping = Mat6::Zero();
  bool has_external_stiffness = false;
  Mat6 external_stiffness = Mat6::Zero();
};
// `form` 0 detects the alternative from the layout; 1 or 2 forces it (the run's IALTFRC).
Result<WamitFrc> ReadWamitFrc(const std::string& path, int form = 0);

// The mass matrix at the body origin from a form-1 .frc: WAMIT's free-floating convention with
// mass m (rho * displaced volume), CoG (x_G, y_G, VCG) and I_ij = m r_ij |r_ij|.
Mat6 MassMatrixFromFrcForm1(const WamitFrc& frc, double mass_kg, double x_G_m, double y_G_m);

// The OpenFAST HydroDyn state-space radiation model (RdtnMod = 2, written by SS_Fitting or
// BEMRosetta): a header line, the 6 enabled-DOF flags, the number of states N, the states per DOF
// (summing to N), then A (N x N), B (N x 6) and C (6 x N), one matrix row per line:
//   dx/dt = A x + B qdot,  F_memory = C x = -int_0^t K(t - tau) qdot(tau) dtau,
// i.e. C (iwI - A)^-1 B approximates -K(iw) = -(B(w) + i w (A(w) - A_inf)): SS_Fitting writes C
// with the sign of the force (checked for barge.ss against barge.1, docs/hydro.md).
struct StateSpaceRadiation {
  std::string file;
  std::string header;
  std::array<bool, 6> enabled_dofs{};
  std::array<int, 6> states_per_dof{};
  Eigen::MatrixXd a;  // N x N
  Eigen::MatrixXd b;  // N x 6
  Eigen::MatrixXd c;  // 6 x N
  int num_states() const { return static_cast<int>(a.rows()); }
};
inline constexpr int kMaxStateSpaceStates = 2000;
Result<StateSpaceRadiation> ReadStateSpaceRadiation(const std::string& path);

// C (i w I - A)^-1 B as the file defines it: approximately -K(iw) = -(B(w) + i w (A(w) - A_inf))
// for HydroDyn files, so its real part approximates -B(w).
Eigen::Matrix<std::complex<double>, 6, 6> StateSpaceFrequencyResponse(const StateSpaceRadiation& ss,
                                                                      double omega_radps);

// Everything LoadWamit found for a stem, converted to the HydroDatabase conventions.
struct WamitOptions {
  WamitScaling scaling;
  double water_depth_m = std::numeric_limits<double>::infinity();  // not in the numeric files
  // Mass properties for the mass matrix and for the gravity terms of the restoring, when the
  // .frc is absent or does not give them (they take precedence over a .frc when set).
  std::optional<MassProperties> mass;
  // The .hst already holds the gravity terms (-m g z_G, ...)? WAMIT's own .hst does when the
  // run's .frc gave the mass; OpenFAST-style files (the ITI barge) hold hydrostatics only, so the
  // loader adds GravityRestoring() from the mass properties.
  bool hst_includes_gravity = false;
  int frc_form = 0;  // see ReadWamitFrc
  // Form-1 .frc only: the body mass (WAMIT takes rho * displaced volume) and (x_G, y_G) (WAMIT
  // takes the centre of buoyancy); required when a form-1 .frc is to give the mass matrix.
  std::optional<double> frc_mass_kg;
  double frc_x_G_m = 0.0;
  double frc_y_G_m = 0.0;
};

struct WamitLoad {
  HydroDatabase database;
  std::optional<StateSpaceRadiation> state_space;  // from <stem>.ss when present
  std::optional<WamitFrc> frc;
  Mat6 hydrostatic_restoring = Mat6::Zero();  // the .hst as read (dimensional)
  std::vector<std::string> files;             // the files read
  std::vector<std::string> notes;             // what was assumed, added or left out
};

// Loads <stem>.1 (required), <stem>.3, <stem>.hst, <stem>.4, <stem>.frc and <stem>.ss, whichever
// exist, into a HydroDatabase. The restoring is only filled (has_restoring) when its gravity part
// is known: from the .hst itself (hst_includes_gravity) or from the mass properties.
Result<WamitLoad> LoadWamit(const std::string& stem, const WamitOptions& options = {});

}  // namespace liftsim::scenarios::hydro
