#include "liftsim/rt_core/drive.h"

#include <algorithm>
#include <cmath>

namespace liftsim {
namespace {

// The fastest the drive may move towards a limit d ahead and still stop there at max_accel:
// sqrt(2 a d), and no further than d in this step.
double StoppableSpeed(double distance, double max_accel, double dt_s) noexcept {
  if (!(distance > 0.0)) return 0.0;
  return std::min(std::sqrt(2.0 * max_accel * distance), distance / dt_s);
}

// Positions this close to a limit are at it (the last step of the ramp lands on it up to
// rounding).
double LimitTolerance(double limit) noexcept {
  return 1e-12 * std::max(1.0, std::abs(limit));
}

}  // namespace

void UpdateDriveSpeed(const DriveLimits& limits, double command, bool emergency_stop, double dt_s,
                      DriveState* drive) noexcept {
  if (emergency_stop) {
    drive->speed = 0.0;
    return;
  }
  const double target = std::clamp(command, -1.0, 1.0) * limits.max_speed;
  const double max_change = limits.max_accel * dt_s;
  drive->speed += std::clamp(target - drive->speed, -max_change, max_change);
  if (limits.limited) {
    const double up = StoppableSpeed(limits.max - drive->position, limits.max_accel, dt_s);
    const double down = StoppableSpeed(drive->position - limits.min, limits.max_accel, dt_s);
    drive->speed = std::clamp(drive->speed, -down, up);
  }
}

void IntegrateDrive(const DriveLimits& limits, double dt_s, DriveState* drive) noexcept {
  drive->position += drive->speed * dt_s;
  if (limits.limited) {
    if (drive->position >= limits.max - LimitTolerance(limits.max) && drive->speed >= 0.0) {
      drive->position = limits.max;
      drive->speed = 0.0;
    } else if (drive->position <= limits.min + LimitTolerance(limits.min) && drive->speed <= 0.0) {
      drive->position = limits.min;
      drive->speed = 0.0;
    }
  }
}

}  // namespace liftsim
