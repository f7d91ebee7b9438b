// executive: the central executive's Decision Making Mechanism (Fig. 38, Experiment 3B's rules):
// not learned -> ask to be taught; learned -> sequence -> motion -> rehearse with the right arm
// -> on failure the left arm -> on failure both arms (end of Chapter III) -> on failure refuse.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "global_planning/tool_path.h"
#include "language/command.h"
#include "memory/library.h"
#include "planning/behavior_graph.h"
#include "rehearsal/arms.h"
#include "rehearsal/rehearsal.h"

namespace cogil {

enum class Decision { right, left, both, refuse, learn };
const char* to_string(Decision decision);

// The arms an attempt rehearsed.
enum class Strategy { right, left, both };
const char* to_string(Strategy strategy);
inline Strategy strategy_of(Arm arm) {
  return arm == Arm::right ? Strategy::right : Strategy::left;
}

struct Attempt {
  Strategy arm = Strategy::right;
  Rehearsal rehearsal;
  std::vector<BehaviorMotion> motion;  // what was rehearsed (single-arm attempts)
  std::string skipped = {};   // why the arm was not rehearsed (its error over the threshold)
  int goal = 0;               // which goal of the command (Command::also) it tried
  double arm_clearance = -1;  // both arms at once: their smallest gap over the motion (cm)
};

// One goal of a command with two goals and the arm that carries it out.
struct GoalPlan {
  Command command;  // the goal alone
  SequenceResult sequence;
  Box target;
  Arm arm = Arm::right;
  std::vector<BehaviorMotion> motion;
  std::vector<JointVector> joint_path;  // rehearsed (empty: the executor solves the via points)
};

struct Plan {
  Command command;
  SequenceResult sequence;
  std::vector<Attempt> attempts;
  Decision decision = Decision::refuse;
  std::vector<std::string> missing;
  std::string message;
  std::vector<BehaviorMotion> motion;   // of the chosen strategy (or of the last attempt)
  std::vector<Arm> motion_arms;         // the arm of each behavior motion
  std::vector<JointVector> joint_path;  // rehearsed joint angles of the chosen strategy
  // A command with two goals: one per goal, in the command's order, when the decision is `both`
  // (the two arms run at once).
  std::vector<GoalPlan> goals;
};

struct PlanOptions {
  Task task_defaults;  // push distance, clearance, speed, dt
  RehearsalOptions rehearsal = [] {
    RehearsalOptions o;
    o.check_idle_arm = true;  // the other arm waits at home while one arm works
    return o;
  }();
  bool use_compensator = true;
  // An arm whose motion hits an obstacle is tried again with the potential field before it is given
  // up, as if the command had said "while avoiding obstacles" (false: only when it says so).
  bool avoid_when_blocked = true;
  // Where the avoiding reach still hits an obstacle, plan its way with the global planner (OMPL)
  // and rehearse again.
  bool global_planning = true;
  GlobalPlanOptions global;
  // The potential field steers the tool point around each obstacle grown by the hand's radius and
  // the rehearsal's margin (Task::hand_clearance), so the hand clears it; false: around the bare
  // obstacle, as Appendix B writes it for the hand's point.
  bool field_keeps_hand_clear = true;
  // Rehearse the left arm even when the right one succeeds (to execute a forced arm, or to compare
  // the rehearsal with physics); the decision is the same.
  bool rehearse_every_arm = false;
  // s each arm holds the end of a behavior before the next (ExecutionOptions::settle_time): the
  // two arms of a two-goal command are rehearsed against each other on the executor's clock.
  double settle_time = 0.5;
  // Told of each stage as it happens (the dashboard's live status): "sequencing" (detail: the
  // sequence), "generation" (the arm), "rehearsal" (the arm and its verdict). Empty: not told.
  std::function<void(const std::string& stage, const std::string& detail)> on_stage;
};

// The dual-arm assignment rule at the end of Chapter III: a behavior whose pre-condition is not 0
// needs the post-result of the one before it by the same arm, so the sequence falls into chains
// that must each stay on one arm; a new chain may move to the other arm. ("starting" and
// "ending" are left out.)
std::vector<BehaviorSequence> arm_chains(const BehaviorSequence& sequence);

// Plans `command` in `scene` (named `scene_file` in errors) with the library's behaviors.
// InputError when the command names an object the scene lacks. A command with two goals (eq 57's
// main goals joined by "and") gives each goal an arm, the first goal's the right one where both
// assignments rehearse well; each arm treats the other goal's object as an obstacle, and the two
// arms are rehearsed against each other over time; the decision is then `both` or `refuse`.
Plan plan_task(const BehaviorLibrary& library, const RobotModel& robot, const Scene& scene,
               const std::string& scene_file, const Command& command,
               const PlanOptions& options = {});

// The same, with the behaviors already read (the library stays untouched).
Plan plan_task(const std::vector<Behavior>& behaviors, const Compensation& right,
               const Compensation& left, const RobotModel& robot, const Scene& scene,
               const std::string& scene_file, const Command& command,
               const PlanOptions& options = {});

}  // namespace cogil
