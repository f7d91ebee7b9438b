// experiments: Chapter IV's experiments, each re-run into an ExperimentReport
// (experiments/table.h).
#pragma once

#include <string>
#include <vector>

#include "core/files.h"
#include "core/json_field.h"
#include "executive/executive.h"
#include "experiments/table.h"

namespace cogil {

// The library of Experiment 3: Table 4's behaviors with "starting" and "ending".
std::vector<Behavior> experiment_behaviors();

// 3A and 3B re-run from the settings in data/experiments/ (3a.json, 3b.json).
ExperimentReport experiment_3a(const RobotModel& robot, bool avoiding = false);
ExperimentReport experiment_3b(const RobotModel& robot, bool avoiding = false);

// "1a", "1b", "1c", "2", "3a" or "3b"; any other id is an InputError.
// `avoiding`: 3A and 3B are commanded "... while avoiding obstacles" (the potential field, then
// the global planner where an arm's reach still hits an obstacle).
ExperimentReport run_experiment(const std::string& id, const RobotModel& robot,
                                bool avoiding = false);

}  // namespace cogil
