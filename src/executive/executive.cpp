#include "executive/executive.h"

#include "executive/arm_attempt.h"
#include "executive/goal.h"
#include "executive/two_goals.h"

namespace cogil {

const char* to_string(Decision d) {
  switch (d) {
    case Decision::right:
      return "right";
    case Decision::left:
      return "left";
    case Decision::both:
      return "both";
    case Decision::refuse:
      return "refuse";
    case Decision::learn:
      return "learn";
  }
  return "?";
}

const char* to_string(Strategy strategy) {
  switch (strategy) {
    case Strategy::right:
      return "right";
    case Strategy::left:
      return "left";
    case Strategy::both:
      return "both";
  }
  return "unknown";
}

std::vector<BehaviorSequence> arm_chains(const BehaviorSequence& sequence) {
  std::vector<BehaviorSequence> out;
  for (const Behavior* b : sequence) {
    if (b->is_terminal()) continue;
    if (out.empty() || b->pre == Condition::unnecessary) out.emplace_back();
    out.back().push_back(b);
  }
  return out;
}

Plan plan_task(const std::vector<Behavior>& behaviors, const Compensation& right,
               const Compensation& left, const RobotModel& robot, const Scene& scene,
               const std::string& scene_file, const Command& command, const PlanOptions& options) {
  if (!command.also.empty())
    return plan_two_goals(behaviors, right, left, robot, scene, scene_file, command, options);
  Plan plan;
  plan.command = command;
  const Box& target = find_target(scene, scene_file, command);
  plan.sequence = find_sequence(BehaviorGraph(behaviors), command.goal);
  if (options.on_stage) {
    std::string names;
    for (const std::string& b : plan.sequence.sequence) names += (names.empty() ? "" : " -> ") + b;
    options.on_stage("sequencing", names.empty() ? "no sequence" : names);
  }
  if (command.learning || plan.sequence.sequence.empty()) {
    ask_to_be_taught(plan, command, plan.sequence);
    return plan;
  }
  const BehaviorSequence sequence = sequence_behaviors(behaviors, plan.sequence);
  const Task task = goal_task(options, command, target, scene);
  const ArmPlanner planner(robot, right, left, options);

  int chosen = -1;  // index into plan.attempts
  for (Arm arm : kArms) {
    if (std::string why = planner.over_threshold(arm); !why.empty()) {
      Attempt skipped{strategy_of(arm), {}, {}};
      skipped.rehearsal.verdict = Verdict::unreachable;
      skipped.skipped = std::move(why);
      plan.attempts.push_back(std::move(skipped));
      continue;
    }
    plan.attempts.push_back(planner.attempt(arm, sequence, task, scene));
    if (chosen < 0 && plan.attempts.back().rehearsal.ok()) {
      chosen = static_cast<int>(plan.attempts.size()) - 1;
      plan.decision = arm == Arm::right ? Decision::right : Decision::left;
      plan.message = "I will " + task_words(command) + " with my " + to_string(arm) + " arm.";
      if (arm == Arm::left)
        plan.message = "My right arm " + what(plan.attempts.front()) + ", so I will " +
                       task_words(command) + " with my left arm.";
      if (!options.rehearse_every_arm) break;
    }
  }
  const Attempt& used = plan.attempts[chosen < 0 ? plan.attempts.size() - 1 : chosen];
  plan.motion = used.motion;
  plan.motion_arms.assign(plan.motion.size(), used.arm == Strategy::left ? Arm::left : Arm::right);
  plan.joint_path = used.rehearsal.joint_path;
  if (plan.decision == Decision::right || plan.decision == Decision::left) return plan;

  // Both arms: each chain of dependent behaviors on whichever arm rehearses it successfully.
  const auto parts = arm_chains(sequence);
  if (parts.size() > 1) {
    std::vector<BehaviorMotion> motion;
    std::vector<Arm> arms;
    bool all_ok = true;
    for (const auto& part : parts) {
      bool part_ok = false;
      for (Arm arm : kArms) {
        if (!planner.over_threshold(arm).empty()) continue;
        Attempt a = planner.try_arm(arm, part, task, scene, false);
        if (a.rehearsal.ok()) {
          for (auto& x : a.motion) {
            motion.push_back(std::move(x));
            arms.push_back(arm);
          }
          part_ok = true;
          break;
        }
      }
      all_ok = all_ok && part_ok;
    }
    Attempt both{Strategy::both, {}, all_ok ? motion : std::vector<BehaviorMotion>{}};
    both.rehearsal.verdict = all_ok ? Verdict::ok : plan.attempts.back().rehearsal.verdict;
    plan.attempts.push_back(both);
    if (all_ok) {
      plan.decision = Decision::both;
      plan.motion = std::move(motion);
      plan.motion_arms = std::move(arms);
      plan.message = "Neither arm alone can " + task_words(command) + "; I will use both arms.";
      return plan;
    }
  }
  plan.decision = Decision::refuse;
  plan.message = "I cannot " + task_words(command) + ". Right arm: " + what(plan.attempts[0]) +
                 ". Left arm: " + what(plan.attempts[1]) + ".";
  return plan;
}

Plan plan_task(const BehaviorLibrary& library, const RobotModel& robot, const Scene& scene,
               const std::string& scene_file, const Command& command, const PlanOptions& options) {
  return plan_task(library.behaviors(), library.compensation(Arm::right),
                   library.compensation(Arm::left), robot, scene, scene_file, command, options);
}

}  // namespace cogil
