#include "liftsim/rt_core/drive.h"

#include <algorithm>

namespace liftsim {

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
    if (drive->position >= limits.max && drive->speed > 0.0) drive->speed = 0.0;
    if (drive->position <= limits.min && drive->speed < 0.0) drive->speed = 0.0;
  }
}

void IntegrateDrive(const DriveLimits& limits, double dt_s, DriveState* drive) noexcept {
  drive->position += drive->speed * dt_s;
  if (limits.limited) {
    if (drive->position > limits.max) {
      drive->position = limits.max;
      drive->speed = 0.0;
    } else if (drive->position < limits.min) {
      drive->position = limits.min;
      drive->speed = 0.0;
    }
  }
}

}  // namespace liftsim
