// apps: the experiments' plans run on the simulated body (execution/executor.h). Every arm the
// executive rehearsed is executed, the rejected ones forced against the rehearsal, so a table
// shows how often the rehearsal's verdict agrees with physics (rehearsal ok <=> physics success)
// and whether the rehearsal ever approved a motion that touched an obstacle or hit the target
// before the push ("unsafe approval").
#pragma once

#include <string>
#include <vector>

#include "core/json_field.h"
#include "execution/executor.h"

namespace cogil {

struct ArmTrial {
  std::string arm;   // right | left | both
  std::string role;  // chosen | approved (rehearsed ok, not chosen) | forced (rejected)
  Verdict verdict = Verdict::ok;
  std::string where;  // of a rejection: "link 3 against obstacle at via point 12 of reaching"
  ExecutionResult execution;

  bool approved() const { return verdict == Verdict::ok; }
  // The execution's success, and the pushed box did not run into an obstacle: the rehearsal
  // checks the moved target against the obstacles (eqs 78-80), so physics is judged the same way.
  bool physics_ok() const { return execution.success && !execution.target_obstacle_contact; }
  bool agrees() const { return approved() == physics_ok(); }
  bool unsafe() const {
    return approved() && (execution.obstacle_contact || execution.early_target_contact);
  }
};

// Each single-arm attempt of `plan` (plan it with PlanOptions::rehearse_every_arm) executed with
// its rehearsed joint path, and the both-arm motion when that was chosen.
std::vector<ArmTrial> arm_trials(const RobotModel& robot, const Scene& scene, const Box& target,
                                 const Plan& plan, const ExecutionOptions& options = {});

// "right ok -> success; left collision_obstacle -> failed (obstacle contact)".
std::string describe(const std::vector<ArmTrial>& trials);
Json to_json(const std::vector<ArmTrial>& trials);

// Agreement of rehearsal and physics over a whole experiment.
struct TrialTally {
  int trials = 0, agree = 0, unsafe = 0;
  Json disagreements = Json::array();  // {case, arm, verdict, execution summary}

  void add(const std::string& case_id, const std::vector<ArmTrial>& trials);
  double agreement() const { return trials ? static_cast<double>(agree) / trials : 1.0; }
  // summary.arm_trials, rehearsal_physics_agree, rehearsal_physics_agreement, unsafe_approvals,
  // disagreements
  void write_summary(Json& summary) const;
  std::string markdown() const;  // a paragraph and the list of disagreements
};

}  // namespace cogil
