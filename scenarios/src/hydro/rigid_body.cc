#include "liftsim/scenarios/hydro/rigid_body.h"

#include <cmath>

namespace liftsim::scenarios::hydro {

Mat6 RigidBodyMassMatrix(const MassProperties& properties) {
  const double m = properties.mass_kg;
  const Mat3 s = Skew(properties.p_VG_m);
  Mat6 mass = Mat6::Zero();
  mass.topLeftCorner<3, 3>() = m * Mat3::Identity();
  mass.topRightCorner<3, 3>() = -m * s;
  mass.bottomLeftCorner<3, 3>() = m * s;
  mass.bottomRightCorner<3, 3>() = properties.inertia_G_kgm2 - m * s * s;
  return mass;
}

Mat6 GravityRestoring(double mass_kg, const Vec3& p_VG_m, double gravity_mps2) {
  const double mg = mass_kg * gravity_mps2;
  Mat6 c = Mat6::Zero();
  c(3, 3) = -mg * p_VG_m.z();
  c(4, 4) = -mg * p_VG_m.z();
  c(3, 5) = mg * p_VG_m.x();
  c(4, 5) = mg * p_VG_m.y();
  return c;
}

Mat6 MotionTransform(const Vec3& p_VP_m) {
  Mat6 h = Mat6::Identity();
  h.topRightCorner<3, 3>() = -Skew(p_VP_m);
  return h;
}

Mat6 MatrixToOrigin(const Mat6& k_P, const Vec3& p_VP_m) {
  const Mat6 h = MotionTransform(p_VP_m);
  return h.transpose() * k_P * h;
}

Complex6 ForceToOrigin(const Complex6& f_P, const Vec3& p_VP_m) {
  // M_O = M_P + p x F.
  const Vec3& p = p_VP_m;
  Complex6 out = f_P;
  out[3] = f_P[3] + p.y() * f_P[2] - p.z() * f_P[1];
  out[4] = f_P[4] + p.z() * f_P[0] - p.x() * f_P[2];
  out[5] = f_P[5] + p.x() * f_P[1] - p.y() * f_P[0];
  return out;
}

Complex6 MotionToOrigin(const Complex6& xi_P, const Vec3& p_VP_m) {
  // u_O = u_P - theta x p = u_P + p x theta.
  const Vec3& p = p_VP_m;
  Complex6 out = xi_P;
  out[0] = xi_P[0] + p.y() * xi_P[5] - p.z() * xi_P[4];
  out[1] = xi_P[1] + p.z() * xi_P[3] - p.x() * xi_P[5];
  out[2] = xi_P[2] + p.x() * xi_P[4] - p.y() * xi_P[3];
  return out;
}

Complex6 Scale(const Complex6& v, std::complex<double> factor) {
  Complex6 out;
  for (int i = 0; i < 6; ++i)
    out[i] = v[i] * factor;
  return out;
}

std::complex<double> WavePhaseAt(const Vec3& p_V_m, double wavenumber_radpm, double heading_rad) {
  const double s =
      wavenumber_radpm * (p_V_m.x() * std::cos(heading_rad) + p_V_m.y() * std::sin(heading_rad));
  return {std::cos(s), -std::sin(s)};
}

}  // namespace liftsim::scenarios::hydro
