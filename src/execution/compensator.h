// execution: the compensator's error measured on the simulated body (eqs 29-30).
// The body's systematic error is an encoder offset per joint (a miscalibrated arm: the PID drives
// the encoder reading, not the true angle, to the command), so the hand ends a few cm from where
// the kinematics put it, by an amount that depends on the pose. The executor measures eq 29; the
// caller stores it and shifts the plan's goals by it (eq 30, Task::compensation).
#pragma once

#include "execution/executor.h"

namespace cogil {

// Eq 29: error = P_desired - P_actual.
inline Vec3 compensation_error(const Vec3& desired, const Vec3& actual) {
  return desired - actual;
}
// Eq 29 at the end of an execution's reaching behavior.
inline Vec3 compensation_error(const ExecutionResult& r) {
  return compensation_error(r.reach_commanded, r.reach_actual);
}

// ISAC-like calibration errors (degrees, joints 1..6) of each arm: 0.5-2 degrees per joint, as
// an air-muscle arm's potentiometer zero drifts; about 2-5 cm at the hand.
JointVector isac_encoder_offset_deg(Arm arm);
// `options` with both arms given isac_encoder_offset_deg.
ExecutionOptions with_isac_body_error(ExecutionOptions options = {});

}  // namespace cogil
