// experiments: the experiments' plans run on the simulated body (execution/executor.h). Every arm
// the executive rehearsed is executed, the rejected ones forced against the rehearsal, so a table
// shows how often the rehearsal's verdict agrees with physics (rehearsal ok <=> physics success)
// and whether the rehearsal ever approved a motion that touched an obstacle or hit the target
// before the push ("unsafe approval").
#pragma once

#include <string>
#include <vector>

#include "core/json_field.h"
#include "execution/executor.h"
#include "experiments/table.h"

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

// Table 15 for one executed push of Experiment 1A ("1-L1" ... "1-R4"), in cm.
struct PushEvaluation {
  std::string id;
  bool success = false;
  bool early_target_contact = false;  // the hand touched the box before the push
  double reaching = 0;                // eq 29: true tool point against the reaching goal
  double pushing_dtw = 0;      // DTW of the executed push path against the demonstrations here
  double overall_encoder = 0;  // mean error at the ends of reaching and pushing, from encoders
  double overall_box = 0;      // the box's final position against the rehearsed one (the seed's
                               // Kinect column: it sees where the box went)
  Vec3 displacement = Vec3::Zero();
};

// Executes `plan` (a chosen single-arm push) with `options` and scores it as Table 15 does;
// `demonstrations` are the pushes demonstrated at this location.
PushEvaluation evaluate_push(const std::string& id, const RobotModel& robot, const Scene& scene,
                             const Box& target, const Plan& plan,
                             const std::vector<Demonstration>& demonstrations,
                             const ExecutionOptions& options);

// Table 15 as table `id`: a row per push beside the printed one, this run's averages and the
// printed averages (data/experiments/printed.json); and as JSON {pushes, average,
// dissertation_average}.
Table table15(const std::string& id, const std::vector<PushEvaluation>& pushes);
Json table15_json(const std::vector<PushEvaluation>& pushes);

}  // namespace cogil
