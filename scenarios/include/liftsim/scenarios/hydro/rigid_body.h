#pragma once
// Rigid-body helpers for building a HydroDatabase: the mass matrix from mass properties, the
// gravity part of the restoring, and the change of reference point of six-vectors and 6x6
// matrices (linear first, as everywhere in liftsim).
//
// Reference-point change from a point P to V's origin O, with p = p_VP the position of P in V
// (axes parallel): small motions xi_P = H xi_O with H = [I -[p]x; 0 I] (u_P = u_O + theta x p);
// forces F_O = H^T F_P (M_O = M_P + p x F); matrices K_O = H^T K_P H (mass, added mass, damping,
// and restoring whose static force is zero, i.e. hydrostatics and gravity together).

#include <array>
#include <complex>

#include "liftsim/rt_core/hydro_database.h"
#include "liftsim/rt_core/spatial.h"

namespace liftsim::scenarios::hydro {

struct MassProperties {
  double mass_kg = 0.0;
  Vec3 p_VG_m = Vec3::Zero();          // centre of gravity in V
  Mat3 inertia_G_kgm2 = Mat3::Zero();  // inertia tensor about the CoG, V axes
};

// [m I, -m [c]x; m [c]x, I_G - m [c]x^2] with c = p_VG: the mass matrix at V's origin.
Mat6 RigidBodyMassMatrix(const MassProperties& properties);

// The gravity terms of the linear restoring at V's origin (WAMIT manual ch. 3.1):
// C44 = C55 = -m g z_G, C46 = m g x_G, C56 = m g y_G; zero elsewhere.
Mat6 GravityRestoring(double mass_kg, const Vec3& p_VG_m, double gravity_mps2);

// H = [I -[p]x; 0 I] for p = p_VP.
Mat6 MotionTransform(const Vec3& p_VP_m);

// K_O = H^T K_P H.
Mat6 MatrixToOrigin(const Mat6& k_P, const Vec3& p_VP_m);
// F_O = H^T F_P.
Complex6 ForceToOrigin(const Complex6& f_P, const Vec3& p_VP_m);
// xi_O = H^-1 xi_P (H^-1 = [I [p]x; 0 I]).
Complex6 MotionToOrigin(const Complex6& xi_P, const Vec3& p_VP_m);

// Multiplies every component by `factor`.
Complex6 Scale(const Complex6& v, std::complex<double> factor);

// Incident-wave phase factor: the elevation at a point p (in V, z ignored) of a unit wave whose
// elevation at V's origin is Re{e^{i w t}}, travelling in direction beta with wavenumber k:
// eta_p = exp(-i k (p_x cos beta + p_y sin beta)).
std::complex<double> WavePhaseAt(const Vec3& p_V_m, double wavenumber_radpm, double heading_rad);

}  // namespace liftsim::scenarios::hydro
