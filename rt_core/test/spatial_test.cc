#include "liftsim/rt_core/spatial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace liftsim {
namespace {

TEST(Spatial, RollPitchYawRoundTrip) {
  for (double roll : {-0.7, 0.0, 0.3}) {
    for (double pitch : {-1.2, 0.0, 0.4}) {
      for (double yaw : {-3.0, 0.0, 2.5}) {
        const RollPitchYaw in{roll, pitch, yaw};
        const RollPitchYaw out = RollPitchYawFromQuat(QuatFromRollPitchYaw(in));
        EXPECT_NEAR(out.roll_rad, roll, 1e-12);
        EXPECT_NEAR(out.pitch_rad, pitch, 1e-12);
        EXPECT_NEAR(out.yaw_rad, yaw, 1e-12);
      }
    }
  }
}

TEST(Spatial, RollPitchYawIsZyx) {
  // Yaw 90 deg maps x to y; pitch 90 deg maps x to -z; roll 90 deg maps y to z.
  EXPECT_TRUE((QuatFromRollPitchYaw({0, 0, std::numbers::pi / 2}) * Vec3::UnitX())
                  .isApprox(Vec3::UnitY(), 1e-12));
  EXPECT_TRUE((QuatFromRollPitchYaw({0, std::numbers::pi / 2, 0}) * Vec3::UnitX())
                  .isApprox(-Vec3::UnitZ(), 1e-12));
  EXPECT_TRUE((QuatFromRollPitchYaw({std::numbers::pi / 2, 0, 0}) * Vec3::UnitY())
                  .isApprox(Vec3::UnitZ(), 1e-12));
}

TEST(Spatial, IntegrateRotationMatchesAngleAxis) {
  const Vec3 w_B(0.1, -0.2, 0.3);
  Quat q = Quat::Identity();
  for (int i = 0; i < 1000; ++i)
    q = IntegrateRotation(q, w_B, 1e-3);
  const Quat expected(Eigen::AngleAxisd(w_B.norm() * 1.0, w_B.normalized()));
  EXPECT_NEAR(q.angularDistance(expected), 0.0, 1e-12);
}

TEST(Spatial, TransformComposition) {
  const RigidTransform X_AB{QuatFromRollPitchYaw({0.1, 0.2, 0.3}), Vec3(1, 2, 3)};
  const RigidTransform X_BC{QuatFromRollPitchYaw({-0.3, 0.1, 1.0}), Vec3(-1, 0.5, 2)};
  const Vec3 p_CQ(0.3, -0.4, 0.5);
  EXPECT_TRUE(((X_AB * X_BC) * p_CQ).isApprox(X_AB * (X_BC * p_CQ), 1e-14));
  EXPECT_TRUE((Skew(Vec3(1, 2, 3)) * Vec3(-2, 1, 4)).isApprox(Vec3(1, 2, 3).cross(Vec3(-2, 1, 4))));
}

}  // namespace
}  // namespace liftsim
