#pragma once
// Rate- and position-limited crane drives (slew, luff, hoist), kinematic: the drive follows its
// speed target exactly within its acceleration limit (the drive dynamics and power limits come
// with the crane issue).

#include "liftsim/rt_core/model.h"
#include "liftsim/rt_core/state.h"

namespace liftsim {

// speed <- speed + clamp(command * max_speed - speed, -max_accel dt, +max_accel dt),
// with command clamped to [-1, 1]; an emergency stop sets speed to 0 at once (brakes).
// A limited drive ramps down into its end limits (a soft end limit, as crane drives have):
// moving towards a limit d away, |speed| <= min(sqrt(2 max_accel d), d / dt), so it stops at the
// limit decelerating at max_accel (the last step by at most about 2 max_accel dt) and the joint
// acceleration the crane's dynamics see stays bounded. At a limit the speed cannot point out.
void UpdateDriveSpeed(const DriveLimits& limits, double command, bool emergency_stop, double dt_s,
                      DriveState* drive) noexcept;

// position <- position + speed dt; a limited drive that reaches min or max (to rounding) stops
// there (speed zeroed).
void IntegrateDrive(const DriveLimits& limits, double dt_s, DriveState* drive) noexcept;

}  // namespace liftsim
