// execution: measuring the compensator's error on the simulated body (eqs 29-30, Experiment 1C).
// The body's systematic error is an encoder offset per joint (a miscalibrated arm: the PID drives
// the encoder reading, not the true angle, to the command), so the hand ends a few cm from where
// the kinematics put it, by an amount that depends on the pose. The executor measures eq 29; the
// caller stores it and shifts the plan's goals by it (eq 30, Task::compensation).
#pragma once

#include <string>
#include <vector>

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

// One case of Table 16: reach the push point of a box to push it to the left (L, left arm) or to
// the right (R, right arm), without and with the compensator.
struct CompensatorCase {
  std::string id;  // "1C-L1" ...
  Arm arm = Arm::right;
  std::string direction;        // "left" | "right"
  Vec3 box = Vec3::Zero();      // footprint centre, cm
  Vec3 desired = Vec3::Zero();  // the push point approach (reaching goal), cm
  Vec3 actual_without = Vec3::Zero();
  Vec3 error = Vec3::Zero();        // eq 29, stored in the compensator
  Vec3 actual_with = Vec3::Zero();  // after eq 30 shifted the goal by `error`
  double error_without = 0;         // cm, |desired - actual_without|
  double error_with = 0;            // cm, |desired - actual_with|
  double ratio() const { return error_without > 0 ? error_with / error_without : 0; }
};

struct CompensatorExperiment {
  std::vector<CompensatorCase> cases;
  double mean_without = 0, mean_with = 0;
  double ratio() const { return mean_without > 0 ? mean_with / mean_without : 0; }  // seed: 19.9%
};

// Table 16's 8 cases: the 18 x 18 x 12 cm box at 4 locations per arm (the seed's Figure 66 does
// not give coordinates; the locations are mirror images within each arm's workspace).
std::vector<CompensatorCase> experiment_1c_cases();

// Runs each case twice with `options` (default: with_isac_body_error()): the reaching behavior
// of Table 4 toward the push point (motion/task.h), then the same with Task::compensation = the
// measured error.
CompensatorExperiment experiment_1c(const RobotModel& robot,
                                    const ExecutionOptions& options = with_isac_body_error());

Json to_json(const CompensatorExperiment& experiment);

}  // namespace cogil
