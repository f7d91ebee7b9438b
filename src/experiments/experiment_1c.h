// experiments: Experiment 1C (Table 16), the compensator (eqs 29-30) on a miscalibrated body.
#pragma once

#include <string>
#include <vector>

#include "core/json_field.h"
#include "execution/calibration.h"
#include "experiments/table.h"

namespace cogil {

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
  double ratio() const { return mean_without > 0 ? mean_with / mean_without : 0; }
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

// Runs experiment_1c and tabulates it beside Table 16's printed ratio.
ExperimentReport experiment_1c_report(const RobotModel& robot);

}  // namespace cogil
