#include "liftsim/rt_core/crane_control/ahc.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "liftsim/rt_core/crane_kinematics.h"

namespace liftsim::crane_control {
namespace {

constexpr double kDt = 1e-3;

AhcModel Realistic() {
  AhcModel a;
  a.max_speed_mps = 1.5;
  a.max_accel_mps2 = 1.0;
  a.stroke_m = 3.0;
  return a;
}

// Second formulation: the tip's world position by finite differences of the full transform chain.
TEST(Ahc, TipVerticalMotionMatchesFiniteDifferences) {
  CraneModel crane;
  crane.X_VC.p_AB = Vec3(10.0, -4.0, 3.0);
  crane.X_VC.q_AB = QuatFromRollPitchYaw({0.0, 0.0, 0.7});
  crane.p_CF = Vec3(1.0, 0.0, 2.0);
  crane.boom_length_m = 25.0;
  CraneState cs;
  cs.slew.position = 0.4;
  cs.slew.speed = 0.05;
  cs.luff.position = 0.9;
  cs.luff.speed = -0.03;
  RigidTransform X_WV;
  X_WV.p_AB = Vec3(3.0, 1.0, 0.4);
  X_WV.q_AB = QuatFromRollPitchYaw({0.05, -0.03, 0.2});
  Vec6 V;
  V << 0.3, -0.2, 0.5, 0.04, -0.06, 0.02;  // linear at V's origin, in V; angular in V

  const TipVerticalMotion m = MeasureTipVerticalMotion(X_WV, V, crane, cs);
  auto z_at = [&](double h) {
    CraneState c = cs;
    c.slew.position += cs.slew.speed * h;
    c.luff.position += cs.luff.speed * h;
    RigidTransform X = X_WV;
    X.p_AB += X_WV.q_AB * V.head<3>() * h;
    const Vec3 w = V.tail<3>() * h;  // body-fixed rotation increment
    const double a = w.norm();
    if (a > 0.0) X.q_AB = X_WV.q_AB * Quat(Eigen::AngleAxisd(a, w / a));
    return (X * (crane.X_VC * HoistTipInBase(crane, c).p_CT)).z();
  };
  EXPECT_NEAR(m.z_m, z_at(0.0), 1e-12);
  const double h = 1e-6;
  EXPECT_NEAR(m.vz_mps, (z_at(h) - z_at(-h)) / (2 * h), 1e-6);
}

TEST(Ahc, CancelsTipVelocityWithinLimits) {
  const AhcModel a = Realistic();
  AhcState s;
  AhcInput in;
  in.paid_out_m = 40.0;
  in.tip = {5.0, 0.0};
  AhcSpeedTarget(a, in, kDt, &s);  // engages
  EXPECT_TRUE(s.engaged);
  EXPECT_DOUBLE_EQ(s.centre_m, 40.0);
  // On the reference with the drive already at speed: v = v_Tz.
  in.tip = {5.0, 0.8};
  in.paid_out_rate_mps = 0.8;
  s.prev_tip_vz_mps = 0.8;
  EXPECT_NEAR(AhcSpeedTarget(a, in, kDt, &s).speed_target_mps, 0.8, 1e-12);
  // Tip 0.5 m higher than at engagement, L still at 40: drift correction pays out k_p 0.5.
  in.tip = {5.5, 0.8};
  EXPECT_NEAR(AhcSpeedTarget(a, in, kDt, &s).speed_target_mps, 0.8 + 0.001, 1e-12);  // a dt
  in.paid_out_rate_mps = 1.05;
  EXPECT_NEAR(AhcSpeedTarget(a, in, kDt, &s).speed_target_mps, 0.8 + 0.5 * 0.5, 1e-12);
}

TEST(Ahc, RespectsSpeedAndAccelerationLimits) {
  const AhcModel a = Realistic();
  AhcState s;
  AhcInput in;
  in.paid_out_m = 40.0;
  in.tip = {0.0, 0.0};
  AhcSpeedTarget(a, in, kDt, &s);
  in.tip.vz_mps = 2.5;  // faster than the winch
  in.paid_out_rate_mps = 1.4995;
  AhcCommand c = AhcSpeedTarget(a, in, kDt, &s);
  EXPECT_DOUBLE_EQ(c.speed_target_mps, 1.5);
  EXPECT_TRUE(c.saturated);
  in.paid_out_rate_mps = 0.0;  // from rest: at most a dt
  c = AhcSpeedTarget(a, in, kDt, &s);
  EXPECT_NEAR(c.speed_target_mps, 1e-3, 1e-15);
  EXPECT_TRUE(c.saturated);
}

TEST(Ahc, StaysInsideTheStroke) {
  AhcModel a = Realistic();
  a.stroke_m = 1.0;
  AhcState s;
  AhcInput in;
  in.paid_out_m = 40.0;
  in.tip = {0.0, 0.0};
  AhcSpeedTarget(a, in, kDt, &s);
  // Tip rises 3 m at 0.5 m/s: L follows but stops at 41 m (centre + stroke), never beyond.
  double l = 40.0, v = 0.0, l_max = 0.0;
  bool hit = false;
  for (int i = 0; i < 6000; ++i) {
    in.tip = {0.5 * i * kDt, 0.5};
    in.paid_out_m = l;
    in.paid_out_rate_mps = v;
    const AhcCommand c = AhcSpeedTarget(a, in, kDt, &s);
    EXPECT_LE(std::abs(c.speed_target_mps - v), a.max_accel_mps2 * kDt + 1e-12);
    hit = hit || c.at_stroke_limit;
    v = c.speed_target_mps;
    l += v * kDt;
    l_max = std::max(l_max, l);
  }
  EXPECT_TRUE(hit);
  EXPECT_LE(l_max, 41.0 + 1e-6);
  EXPECT_GT(l_max, 40.99);
  EXPECT_NEAR(v, 0.0, 1e-3);
}

TEST(Ahc, OperatorMovesThePayloadAndTheWindow) {
  const AhcModel a = Realistic();
  AhcState s;
  AhcInput in;
  in.paid_out_m = 40.0;
  AhcSpeedTarget(a, in, kDt, &s);
  in.operator_hoist = -1.0;  // lower at operator_speed
  for (int i = 0; i < 1000; ++i)
    AhcSpeedTarget(a, in, kDt, &s);
  EXPECT_NEAR(s.centre_m, 40.0 + a.operator_speed_mps * 1.0, 1e-9);
}

TEST(Ahc, AccelerationFeedForwardUsesTheFilteredTipAcceleration) {
  AhcModel a = Realistic();
  a.accel_lookahead_s = 0.1;
  a.position_gain_per_s = 0.0;
  AhcState s;
  AhcInput in;
  in.paid_out_m = 40.0;
  AhcSpeedTarget(a, in, kDt, &s);
  // Tip accelerating upward at 0.5 m/s^2 for 1 s (20 filter time constants).
  for (int i = 1; i <= 1000; ++i) {
    in.tip = {0.25 * (i * kDt) * (i * kDt), 0.5 * i * kDt};
    in.paid_out_rate_mps = in.tip.vz_mps + 0.05;
    in.paid_out_m = 40.0 + in.tip.z_m;
    const AhcCommand c = AhcSpeedTarget(a, in, kDt, &s);
    if (i == 1000) {
      EXPECT_NEAR(c.speed_target_mps, 0.5 + 0.1 * 0.5, 1e-6);
    }
  }
  EXPECT_NEAR(s.tip_az_mps2, 0.5, 1e-8);
}

}  // namespace
}  // namespace liftsim::crane_control
