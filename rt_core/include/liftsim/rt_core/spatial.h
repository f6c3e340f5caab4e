#pragma once
// Spatial algebra vocabulary. Six-vectors are linear first: [Fx Fy Fz Mx My Mz] and
// [vx vy vz wx wy wz], as WAMIT and OpenFAST. Frame names follow Drake's monogram notation:
// X_WV is the pose of frame V in frame W, p_WH the position of point H in W, v_WL_W the velocity
// of L in W expressed in W.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace liftsim {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;

// A rigid transform X_AB: the pose of frame B in frame A. Stores the rotation as a unit quaternion.
struct RigidTransform {
  Quat q_AB = Quat::Identity();
  Vec3 p_AB = Vec3::Zero();  // position of B's origin in A, expressed in A [m]

  // p_AQ = X_AB * p_BQ
  Vec3 operator*(const Vec3& p_BQ) const { return q_AB * p_BQ + p_AB; }
  // X_AC = X_AB * X_BC
  RigidTransform operator*(const RigidTransform& X_BC) const {
    return {q_AB * X_BC.q_AB, q_AB * X_BC.p_AB + p_AB};
  }
  Mat3 rotation() const { return q_AB.toRotationMatrix(); }
};

// Skew-symmetric matrix [a]x such that [a]x b = a x b.
inline Mat3 Skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

// Roll, pitch, yaw (ZYX intrinsic: R = Rz(yaw) Ry(pitch) Rx(roll)), only at the edges.
struct RollPitchYaw {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

Quat QuatFromRollPitchYaw(const RollPitchYaw& rpy);
RollPitchYaw RollPitchYawFromQuat(const Quat& q);

// q <- q * exp(w_B dt / 2): advances the orientation q_AB by the angular velocity w_AB_B (expressed
// in B, held constant over dt) and renormalises.
Quat IntegrateRotation(const Quat& q_AB, const Vec3& w_AB_B, double dt_s);

}  // namespace liftsim
