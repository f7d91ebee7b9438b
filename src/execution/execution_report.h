// execution: what `cogil execute --json` reports, shared by the command line and the dashboard
// (src/server): the plan document with the physics outcome ("execution", with "forced",
// "approved" and "rehearsal_verdict"). A plan the rehearsal did not approve (learn, refuse) runs
// only when an arm is forced.
#pragma once

#include <string>

#include "execution/executor.h"

namespace cogil {

// Where the plan's inputs came from, for error lines.
struct ExecutionSources {
  std::string library;
  std::string scene;
};

struct ExecutionReport {
  Json document;           // the plan document plus "execution"
  ExecutionResult result;  // what physics did (empty when nothing ran)
  bool executed = false;
};

// Runs the plan's chosen motion, or `forced_arm` ("right"/"left"; empty: the plan's choice)
// against the rehearsal. The plan must have been made with every arm rehearsed when an arm is
// forced (PlanOptions::rehearse_every_arm). InputError when the arm cannot be forced, or when no
// arm is forced and the decision is learn or refuse (the execution guard).
ExecutionReport execute_report(const RobotModel& robot, const Scene& scene, const Plan& plan,
                               const std::string& forced_arm, const ExecutionOptions& options,
                               const ExecutionSources& sources);

}  // namespace cogil
