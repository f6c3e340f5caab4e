#include "liftsim/rt_core/drive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace liftsim {
namespace {

constexpr double kDt = 1e-3;

TEST(Drive, RampsAtAccelerationLimitThenHoldsSpeed) {
  const DriveLimits lim{2.0, 4.0, -100.0, 100.0, true};
  DriveState d;
  for (int i = 0; i < 250; ++i)
    UpdateDriveSpeed(lim, 1.0, false, kDt, &d);
  EXPECT_NEAR(d.speed, 1.0, 1e-12);  // 0.25 s at 4 m/s^2
  for (int i = 0; i < 500; ++i)
    UpdateDriveSpeed(lim, 1.0, false, kDt, &d);
  EXPECT_DOUBLE_EQ(d.speed, 2.0);
  UpdateDriveSpeed(lim, 7.0, false, kDt, &d);  // commands beyond 1 are clamped
  EXPECT_DOUBLE_EQ(d.speed, 2.0);
}

TEST(Drive, EmergencyStopIsImmediate) {
  const DriveLimits lim{2.0, 4.0, -100.0, 100.0, true};
  DriveState d{0.0, 2.0};
  UpdateDriveSpeed(lim, 1.0, true, kDt, &d);
  EXPECT_EQ(d.speed, 0.0);
}

TEST(Drive, StopsAtPositionLimits) {
  const DriveLimits lim{2.0, 1000.0, 0.0, 1.0, true};
  DriveState d{0.99, 0.0};
  for (int i = 0; i < 100; ++i) {
    UpdateDriveSpeed(lim, 1.0, false, kDt, &d);
    IntegrateDrive(lim, kDt, &d);
  }
  EXPECT_DOUBLE_EQ(d.position, 1.0);
  EXPECT_EQ(d.speed, 0.0);
  UpdateDriveSpeed(lim, -1.0, false, kDt, &d);  // moving back in is allowed
  EXPECT_LT(d.speed, 0.0);
}

// Full speed towards the end limit: the drive ramps down at its acceleration limit and stops
// exactly at the limit; no step changes the speed by much more than max_accel dt (the last ones
// of the discrete sqrt(2 a d) profile by about 2 max_accel dt).
TEST(Drive, RampsDownIntoItsEndLimit) {
  const DriveLimits lim{0.1, 0.05, 0.0, 1.5, true};
  DriveState d{0.0, 0.0};
  double worst_change = 0.0;
  int steps_at_full_speed = 0;
  for (int i = 0; i < 40000; ++i) {
    const double before = d.speed;
    UpdateDriveSpeed(lim, 1.0, false, kDt, &d);
    IntegrateDrive(lim, kDt, &d);
    worst_change = std::max(worst_change, std::abs(d.speed - before));
    if (d.speed == lim.max_speed) ++steps_at_full_speed;
  }
  EXPECT_EQ(d.position, 1.5);
  EXPECT_EQ(d.speed, 0.0);
  EXPECT_GT(steps_at_full_speed, 5000);  // it did cruise before ramping down
  EXPECT_LE(worst_change, 2.5 * lim.max_accel * kDt);
  // The ramp-down starts where v^2 / (2 a) = 0.1 m remain: stopping from full speed at max_accel.
  DriveState e{1.5 - 0.2, lim.max_speed};
  UpdateDriveSpeed(lim, 1.0, false, kDt, &e);
  EXPECT_DOUBLE_EQ(e.speed, lim.max_speed);  // 0.2 m ahead: still at full speed
  DriveState f{1.5 - 0.05, lim.max_speed};
  UpdateDriveSpeed(lim, 1.0, false, kDt, &f);
  EXPECT_NEAR(f.speed, std::sqrt(2.0 * lim.max_accel * 0.05), 1e-12);
}

TEST(Drive, UnlimitedDriveIgnoresMinMax) {
  const DriveLimits lim{1.0, 1000.0, 0.0, 0.0, false};
  DriveState d;
  for (int i = 0; i < 1000; ++i) {
    UpdateDriveSpeed(lim, -1.0, false, kDt, &d);
    IntegrateDrive(lim, kDt, &d);
  }
  EXPECT_LT(d.position, -0.9);
}

}  // namespace
}  // namespace liftsim
