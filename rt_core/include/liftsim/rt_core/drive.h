#pragma once
// Rate- and position-limited crane drives (slew, luff, hoist), kinematic: the drive follows its
// speed target exactly within its acceleration limit (the drive dynamics and power limits come
// with the crane issue).

#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/state.h"

namespace liftsim {

// speed <- speed + clamp(command * max_speed - speed, -max_accel dt, +max_accel dt),
// with command clamped to [-1, 1]; an emergency stop sets speed to 0 at once (brakes).
// At a position limit the speed is not allowed to point further out.
void UpdateDriveSpeed(const DriveLimits& limits, double command, bool emergency_stop, double dt_s,
                      DriveState* drive) noexcept;

// position <- position + speed dt, clamped to [min, max] when limited (speed zeroed there).
void IntegrateDrive(const DriveLimits& limits, double dt_s, DriveState* drive) noexcept;

}  // namespace liftsim
