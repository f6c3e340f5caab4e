#pragma once
// ShipX/VERES output readers (.re7 hydrodynamic coefficients, .re8 excitation force transfer
// functions, .re1 motion transfer functions, .hyd data check) and their conversion to the
// HydroDatabase conventions. docs/hydro.md gives the formats and the evidence for each convention.
//
// VERES conventions, as established from the file headers, the VERES .out of the same run, MSS's
// readers and the physics checks in scenarios/test/hydro/veres_test.cc:
// - axes: x aft, y starboard, z up (V rotated by 180 deg about z): T = diag(-1 -1 1 -1 -1 1);
// - origin R: x = the motion-coordinate position (header, relative to Lpp/2, positive aft), on the
//   centreline, z = the motion-coordinate height above the baseline (the waterline here);
// - wave heading h: the direction the waves travel, from VERES +x (aft) towards +y (starboard):
//   h = 0 head sea, h = 90 deg waves travelling to starboard; beta_V = h + 180 deg;
// - harmonic time dependence e^{+i w t} (Re = Ampl cos(Phase), Im = Ampl sin(Phase), phase lead),
//   wave phase referred to R;
// - dimensional SI values (N, N m per metre of wave amplitude; m and rad per metre).
// The readers return the files as written (VERES axes, reference point R, VERES headings);
// LoadVeres converts.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "liftsim/rt_core/hydro_database.h"
#include "liftsim/rt_core/spatial.h"
#include "liftsim/scenarios/hydro/result.h"

namespace liftsim::scenarios::hydro {

inline constexpr int kMaxVeresSpeeds = 100;
inline constexpr int kMaxVeresHeadings = 361;
inline constexpr int kMaxVeresFrequencies = 10000;

// The common header of .re1, .re7 and .re8.
struct VeresHeader {
  std::vector<std::string> text;  // the 6 text lines (title, run, ship, condition, ...)
  double water_density_kgpm3 = 0.0;
  double gravity_mps2 = 0.0;
  double lpp_m = 0.0;
  double breadth_m = 0.0;
  double draught_m = 0.0;
  double lcg_m = 0.0;  // CoG x relative to Lpp/2, positive aft
  double vcg_m = 0.0;  // CoG height above the baseline
  int version = 1;     // .re7: 2 when the additional matrices are present
  int num_speeds = 0;
  int num_headings = 0;
  int num_frequencies = 0;
  int num_dofs = 0;
};

// The line that opens each speed block.
struct VeresSpeed {
  double speed_mps = 0.0;
  double sinkage_m = 0.0;
  double trim_deg = 0.0;
  double x_motion_m = 0.0;  // motion-coordinate origin x, relative to Lpp/2, positive aft
  double z_motion_m = 0.0;  // motion-coordinate origin height above the baseline
};

// VERES's viscous roll damping (IVISC = 1) per frequency: B44_v = Bv1 + Bv2L, where Bv2L is
// Bv2 linearised at the roll amplitude VERES found for its design wave amplitude (WAVE in the
// .out), hence one value per heading.
struct VeresRollDamping {
  double linear = 0.0;      // Bv1 [N m s/rad]
  double quadratic = 0.0;   // Bv2 [N m s^2/rad^2]
  double linearized = 0.0;  // Bv2L [N m s/rad], for this heading
};

// .re7 as written (VERES axes, at R). Version 2 files add, after each of A, B and C, an
// "additional" matrix (in this data set the roll-damping tanks' contribution).
struct VeresCoefficients {
  std::string file;
  VeresHeader header;
  Mat6 mass = Mat6::Zero();  // rigid-body mass matrix at R
  std::vector<VeresSpeed> speeds;
  std::vector<double> heading_deg;  // VERES headings, file order
  std::vector<double> omega_radps;  // file order
  struct Block {
    Mat6 added_mass = Mat6::Zero();
    Mat6 added_mass_additional = Mat6::Zero();
    Mat6 damping = Mat6::Zero();
    Mat6 damping_additional = Mat6::Zero();
    Mat6 restoring = Mat6::Zero();
    Mat6 restoring_additional = Mat6::Zero();
    VeresRollDamping roll;
  };
  // [(i_speed * headings + i_heading) * frequencies + i_frequency]
  std::vector<Block> blocks;
  const Block& at(int speed, int heading, int frequency) const;
};
Result<VeresCoefficients> ReadVeresRe7(const std::string& path);

// .re1 (motion RAOs) or .re8 (excitation force RAOs) as written: "DOF Re Im" per DOF.
struct VeresTransferFunctions {
  std::string file;
  VeresHeader header;
  std::vector<VeresSpeed> speeds;
  std::vector<double> heading_deg;
  std::vector<double> omega_radps;
  // [(i_speed * headings + i_heading) * frequencies + i_frequency]
  std::vector<Complex6> values;
  const Complex6& at(int speed, int heading, int frequency) const;
};
Result<VeresTransferFunctions> ReadVeresTransferFunctions(const std::string& path);

// .hyd, the data-check listing of the hull properties. Each quantity is the value VERES applied
// (marked '*'), else the last one on its line (the calculated value when both are given).
struct VeresHydrostatics {
  std::string file;
  double lpp_m = 0.0;
  double breadth_m = 0.0;
  double draught_m = 0.0;
  double displacement_t = 0.0;  // mass displacement [tonnes]
  double kb_m = 0.0;            // centre of buoyancy above the baseline
  double vcg_m = 0.0;           // centre of gravity above the baseline
  double lcb_m = 0.0;           // from AP
  double lcg_m = 0.0;           // from AP
  double block_coefficient = 0.0;
  double waterplane_coefficient = 0.0;
  double gm_longitudinal_m = 0.0;
  double gm_transverse_m = 0.0;
  double r44_m = 0.0;
  double r55_m = 0.0;
  double r66_m = 0.0;
};
Result<VeresHydrostatics> ReadVeresHyd(const std::string& path);

struct VeresOptions {
  int speed_index = 0;  // which speed block (only zero speed is converted)
  // Add the version-2 "additional" matrices (roll-damping tanks) to A, B and C.
  bool include_additional_matrices = false;
  // VERES lists headings 0..180 deg (waves travelling to starboard) for a hull symmetric about
  // its centreline; mirror them to the port side (beta -> -beta, sway, roll and yaw change sign)
  // so that every heading is covered.
  bool mirror_port_starboard = true;
  bool require_re8 = true;  // error when <stem>.re8 is absent (no excitation otherwise)
};

struct VeresLoad {
  HydroDatabase database;
  VeresHeader header;
  VeresSpeed speed;
  Vec3 p_VR_m = Vec3::Zero();  // the VERES reference point R in V
  // Per database frequency (database.omega_radps): the viscous roll damping; linearized per
  // VERES heading (veres_heading_deg).
  std::vector<double> roll_damping_linear;
  std::vector<double> roll_damping_quadratic;
  std::vector<std::vector<double>> roll_damping_linearized;  // [i_frequency][i_veres_heading]
  std::vector<double> veres_heading_deg;
  // The additional (tank) matrices at V's origin in V's axes, per frequency.
  std::vector<Mat6> additional_added_mass;
  std::vector<Mat6> additional_damping;
  std::vector<Mat6> additional_restoring;
  std::optional<VeresHydrostatics> hydrostatics;
  std::vector<std::string> files;
  std::vector<std::string> notes;

  // B44 of VERES's viscous roll damping at the database frequency index and a V heading (the
  // linearized part at the VERES heading that beta_V maps to, mirrored for port-side headings,
  // interpolated linearly between VERES headings). NaN for an index outside the frequencies.
  double ViscousRollDamping(int i_frequency, double heading_V_rad) const;
};

// <stem>.re7 (required), <stem>.re8, <stem>.re1 and <stem>.hyd.
Result<VeresLoad> LoadVeres(const std::string& stem, const VeresOptions& options = {});

// The conversion of one VERES quantity to V (exposed for tests and tools).
struct VeresFrame {
  Vec3 p_VR_m = Vec3::Zero();
  Mat6 MatrixToV(const Mat6& k_R_veres) const;  // T K T moved to V's origin
  // A force (or, with motion = true, a motion) per unit wave at R, VERES axes, heading h ->
  // per unit wave at V's origin, V axes. wavenumber k for the phase shift.
  Complex6 VectorToV(const Complex6& x_R_veres, double wavenumber_radpm, double heading_V_rad,
                     bool motion) const;
};
double VeresHeadingToV(double heading_veres_deg);  // [rad] in [-pi, pi)

}  // namespace liftsim::scenarios::hydro
