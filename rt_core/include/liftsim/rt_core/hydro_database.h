#pragma once
// Frequency-domain hydrodynamic coefficients of one floating body, as read from a BEM or strip
// theory database (WAMIT, ShipX/VERES) by `scenarios`, and used by rt_core to build the time-domain
// vessel model (infinite-frequency added mass, radiation state-space model, excitation per wave
// component). Pure data: rt_core knows nothing of the file formats.
//
// Conventions (whatever the source format, the readers convert to these):
// - Dimensional SI values, at the origin of the body frame V (midship, centreline, still water
//   line; x to the bow, y to port, z up, as WAMIT), six-vectors linear first.
// - Wave heading beta is the direction the waves travel, measured from V's +x counter-clockwise
//   (0 = following sea, 180 deg = head sea, 90 deg = waves travelling to port), as WAMIT.
// - Harmonic quantities are complex amplitudes with time dependence e^{+i omega t}: for the
//   incident wave elevation at V's origin eta(t) = Re{a e^{i omega t}} (a real, per unit
//   amplitude), a force is F(t) = Re{X a e^{i omega t}} and a motion xi(t) = Re{RAO a e^{i omega
//   t}}. Rotational motion RAOs are in rad per metre of wave amplitude.

#include <array>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "liftsim/rt_core/spatial.h"

namespace liftsim {

using Complex6 = std::array<std::complex<double>, 6>;

struct HydroDatabase {
  std::string source;  // where it came from (file names), for messages and reports
  double water_density_kgpm3 = 1025.0;
  double gravity_mps2 = 9.80665;
  double water_depth_m = std::numeric_limits<double>::infinity();

  // Body properties when the database states them (VERES does; WAMIT's .frc may).
  bool has_mass = false;
  Mat6 mass = Mat6::Zero();  // rigid-body mass matrix at V's origin

  // Hydrostatic restoring at V's origin, including the gravity terms of roll and pitch
  // (-m g z_G): the readers add them where the format leaves them out (WAMIT .hst), given the mass.
  bool has_restoring = false;
  Mat6 restoring = Mat6::Zero();

  // Radiation: A(omega) and B(omega) at ascending frequencies, plus the limits where known.
  std::vector<double> omega_radps;
  std::vector<Mat6> added_mass;
  std::vector<Mat6> damping;
  bool has_added_mass_infinite = false;
  Mat6 added_mass_infinite = Mat6::Zero();
  bool has_added_mass_zero = false;
  Mat6 added_mass_zero = Mat6::Zero();

  // Wave excitation (Froude-Krylov + diffraction) per unit wave amplitude, on a frequency x
  // heading grid: excitation[i_omega * excitation_heading_rad.size() + i_heading].
  std::vector<double> excitation_omega_radps;  // ascending
  std::vector<double> excitation_heading_rad;  // ascending
  std::vector<Complex6> excitation;

  // Motion RAOs from the source, for validation only (same layout as the excitation).
  std::vector<double> rao_omega_radps;
  std::vector<double> rao_heading_rad;
  std::vector<Complex6> motion_rao;
};

}  // namespace liftsim
