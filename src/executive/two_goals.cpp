#include "executive/two_goals.h"

#include <array>

#include "core/beside.h"
#include "core/error.h"
#include "executive/arm_attempt.h"
#include "executive/goal.h"

namespace cogil {
namespace {

std::string both_words(const std::array<Command, 2>& goals, const std::array<Arm, 2>& arms) {
  return task_words(goals[0]) + " with my " + to_string(arms[0]) + " arm and " +
         task_words(goals[1]) + " with my " + to_string(arms[1]) + " arm";
}

}  // namespace

Plan plan_two_goals(const std::vector<Behavior>& behaviors, const Compensation& right,
                    const Compensation& left, const RobotModel& robot, const Scene& scene,
                    const std::string& scene_file, const Command& command,
                    const PlanOptions& options) {
  const std::string where = "command \"" + command.text + "\"";
  if (command.also.size() > 1)
    throw_input_error(where, "goals", std::to_string(command.also.size() + 1),
                      "are more than two arms carry out at once (at most two goals)");
  Plan plan;
  plan.command = command;
  std::array<Command, 2> goals{command, command.also.front()};
  goals[0].also.clear();
  for (Command& g : goals) g.text = task_words(g);
  // "while avoiding obstacles", said once, is said of the whole command.
  const bool avoid = goals[0].wants("avoid", "obstacles") || goals[1].wants("avoid", "obstacles");
  const std::array<const Box*, 2> targets{&find_target(scene, scene_file, goals[0]),
                                          &find_target(scene, scene_file, goals[1])};
  if (targets[0] == targets[1])
    throw_input_error(where, "goal 2", "'" + goals[1].object + "'",
                      "names the object of goal 1 ('" + targets[0]->name +
                          "'); two goals need two objects, one for each arm");
  const BehaviorGraph graph(behaviors);
  std::array<SequenceResult, 2> sequences;
  std::array<BehaviorSequence, 2> parts;
  std::array<Task, 2> tasks;
  std::array<Scene, 2> scenes{scene, scene};
  for (int g = 0; g < 2; ++g) {
    sequences[g] = find_sequence(graph, goals[g].goal);
    if (sequences[g].sequence.empty()) {
      plan.sequence = sequences[g];
      ask_to_be_taught(plan, goals[g], sequences[g]);
      return plan;
    }
    parts[g] = sequence_behaviors(behaviors, sequences[g]);
    scenes[g].obstacles.push_back(*targets[1 - g]);  // the other arm's object
    tasks[g] = goal_task(options, goals[g], *targets[g], scenes[g]);
    tasks[g].avoid_obstacles = avoid;
  }
  plan.sequence = sequences[0];

  PlanOptions together_options = options;  // the other arm moves too: rehearse_arms below
  together_options.rehearsal.check_idle_arm = false;
  const ArmPlanner planner(robot, right, left, together_options);
  // The second goal's attempt runs beside the first's (core/beside.h): its stages are told once
  // the first's are, and it is left out unseen when the first fails, as if it had not run (on
  // one thread it is then not run at all).
  std::vector<std::pair<std::string, std::string>> second_stages;
  PlanOptions second_options = together_options;
  if (options.on_stage)
    second_options.on_stage = [&second_stages](const std::string& stage,
                                               const std::string& detail) {
      second_stages.emplace_back(stage, detail);
    };
  const ArmPlanner second_planner(robot, right, left, second_options);
  const auto attempt_goal = [&](const ArmPlanner& p, Arm arm, int g) {
    Attempt a;
    if (std::string why = p.over_threshold(arm); !why.empty()) {
      a = Attempt{strategy_of(arm), {}, {}, std::move(why), g};
      a.rehearsal.verdict = Verdict::unreachable;
    } else {
      a = p.attempt(arm, parts[g], tasks[g], scenes[g]);
      a.goal = g;
    }
    return a;
  };
  const auto passed = [](const Attempt& a) { return a.skipped.empty() && a.rehearsal.ok(); };
  for (const std::array<Arm, 2> arms :
       {std::array{Arm::right, Arm::left}, std::array{Arm::left, Arm::right}}) {
    std::array<Attempt, 2> tried;
    second_stages.clear();
    Beside<Attempt> second = beside([&] { return attempt_goal(second_planner, arms[1], 1); });
    tried[0] = attempt_goal(planner, arms[0], 0);
    plan.attempts.push_back(tried[0]);
    if (!passed(tried[0])) continue;
    second.wait();
    for (const auto& [stage, detail] : second_stages) options.on_stage(stage, detail);
    tried[1] = second.get();
    plan.attempts.push_back(tried[1]);
    if (!passed(tried[1])) continue;
    const int r = arms[0] == Arm::right ? 0 : 1;
    const ArmsRehearsal together =
        rehearse_arms(robot, planner.body_path(Arm::right, tried[r]),
                      planner.body_path(Arm::left, tried[1 - r]), options.rehearsal);
    Attempt both{Strategy::both, {}, {}};
    both.arm_clearance = together.clearance;
    if (!together.ok) {
      both.rehearsal.verdict = Verdict::collision_arm;
      both.rehearsal.link = std::string("right ") + together.right_link;
      both.rehearsal.obstacle = std::string("left ") + together.left_link;
    }
    for (int g = 0; g < 2; ++g)
      both.motion.insert(both.motion.end(), tried[g].motion.begin(), tried[g].motion.end());
    plan.attempts.push_back(both);
    if (!together.ok) continue;
    plan.decision = Decision::both;
    plan.message = "I will " + both_words(goals, arms) + ", both at once.";
    for (int g = 0; g < 2; ++g) {
      plan.goals.push_back({goals[g], sequences[g], *targets[g], arms[g], tried[g].motion,
                            tried[g].rehearsal.joint_path});
      for (const BehaviorMotion& m : tried[g].motion) {
        plan.motion.push_back(m);
        plan.motion_arms.push_back(arms[g]);
      }
    }
    return plan;
  }
  plan.decision = Decision::refuse;
  plan.message = "I cannot " + task_words(goals[0]) + " and " + task_words(goals[1]) + " at once.";
  for (const Attempt& a : plan.attempts)
    if (!a.rehearsal.ok() || !a.skipped.empty())
      plan.message += a.arm == Strategy::both
                          ? " Together the arms " + what(a) + "."
                          : std::string(" To ") + task_words(goals[a.goal]) + ", my " +
                                to_string(a.arm) + " arm " + what(a) + ".";
  return plan;
}

}  // namespace cogil
