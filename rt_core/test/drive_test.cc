#include "liftsim/rt_core/drive.h"

#include <gtest/gtest.h>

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
