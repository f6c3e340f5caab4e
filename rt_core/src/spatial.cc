#include "liftsim/rt_core/spatial.h"

#include <cmath>

namespace liftsim {

Quat QuatFromRollPitchYaw(const RollPitchYaw& rpy) {
  const Eigen::AngleAxisd rz(rpy.yaw_rad, Vec3::UnitZ());
  const Eigen::AngleAxisd ry(rpy.pitch_rad, Vec3::UnitY());
  const Eigen::AngleAxisd rx(rpy.roll_rad, Vec3::UnitX());
  return Quat(rz * ry * rx).normalized();
}

// R = Rz(yaw) Ry(pitch) Rx(roll):  R20 = -sin(pitch), R21 = cos(pitch) sin(roll),
// R22 = cos(pitch) cos(roll), R10 = sin(yaw) cos(pitch), R00 = cos(yaw) cos(pitch).
RollPitchYaw RollPitchYawFromQuat(const Quat& q) {
  const Mat3 r = q.normalized().toRotationMatrix();
  RollPitchYaw rpy;
  rpy.pitch_rad = std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2)));
  rpy.roll_rad = std::atan2(r(2, 1), r(2, 2));
  rpy.yaw_rad = std::atan2(r(1, 0), r(0, 0));
  return rpy;
}

// Exact exponential map of a constant body angular velocity over dt:
// q(t + dt) = q(t) * [cos(|w| dt / 2), sin(|w| dt / 2) w / |w|].
Quat IntegrateRotation(const Quat& q_AB, const Vec3& w_AB_B, double dt_s) {
  const double angle = w_AB_B.norm() * dt_s;
  Quat dq;
  if (angle < 1e-12) {
    dq = Quat(1.0, 0.5 * w_AB_B.x() * dt_s, 0.5 * w_AB_B.y() * dt_s, 0.5 * w_AB_B.z() * dt_s);
  } else {
    const Vec3 axis = w_AB_B / w_AB_B.norm();
    dq = Quat(Eigen::AngleAxisd(angle, axis));
  }
  return (q_AB * dq).normalized();
}

}  // namespace liftsim
