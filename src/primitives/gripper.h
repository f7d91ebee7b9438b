// primitives: the open / close end-effector primitives of Table 5 (post-results 3 and 4).
#pragma once

#include "primitives/trajectory.h"

namespace cogil {

// The hand holds `position` while the gripper value moves smoothly (minimum-jerk profile) from
// 0 to 1 (close) or 1 to 0 (open) over `duration` seconds.
Trajectory gripper_motion(const Vec3& position, bool close, double duration = 1.0,
                          double dt = 0.01);

}  // namespace cogil
