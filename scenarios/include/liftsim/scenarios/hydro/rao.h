#pragma once
// Frequency-domain motion RAOs solved from a HydroDatabase, and the interpolation they use.
// Model building and validation code (allocates, reports errors); not for the real-time step.
//
//   (-w^2 (M + A(w)) + i w (B(w) + B_extra) + C) xi = X(w, beta)
//
// with time dependence e^{+i w t}, everything at V's origin in V's axes, xi per metre of wave
// amplitude (rotations in rad/m) and the wave's phase referred to V's origin.
//
// Interpolation is linear in frequency (A, B, X) and in heading (X), on the real and imaginary
// parts. Outside the tabulated frequencies it is an error (no extrapolation). Headings are
// periodic when the grid closes the circle (its last heading is the first + 360 deg) or nearly
// does (the gap to the first + 360 deg is no wider than the grid's widest step, as 0..350 deg in
// 10 deg steps); otherwise a heading outside [first, last] (modulo 360 deg) is an error.

#include "liftsim/rt_core/hydro_database.h"
#include "liftsim/rt_core/spatial.h"
#include "liftsim/scenarios/hydro/result.h"

namespace liftsim::scenarios::hydro {

struct RadiationAt {
  Mat6 added_mass = Mat6::Zero();
  Mat6 damping = Mat6::Zero();
};

Result<RadiationAt> InterpolateRadiation(const HydroDatabase& db, double omega_radps);
Result<Complex6> InterpolateExcitation(const HydroDatabase& db, double omega_radps,
                                       double heading_rad);
// The source's own motion RAO table (HydroDatabase::motion_rao), for validation.
Result<Complex6> InterpolateSourceRao(const HydroDatabase& db, double omega_radps,
                                      double heading_rad);

Result<Complex6> SolveMotionRao(const HydroDatabase& db, double omega_radps, double heading_rad,
                                const Mat6& extra_damping = Mat6::Zero());

// Deep- or finite-depth wavenumber from w^2 = g k tanh(k h) (h = infinity: k = w^2 / g).
double WaveNumber(double omega_radps, double gravity_mps2, double depth_m);

}  // namespace liftsim::scenarios::hydro
