#include "executive/executive.h"

#include <cstdio>

#include "core/error.h"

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

namespace {

const Box& find_target(const Scene& scene, const std::string& scene_file, const Command& command) {
  if (const Box* box = scene.find_object(command.object)) return *box;
  // "the object" names the scene's only object.
  if ((command.object == "object" || command.object.empty()) && scene.objects.size() == 1)
    return scene.objects.front();
  std::string names;
  for (const Box& b : scene.objects) names += (names.empty() ? "" : ", ") + b.name;
  throw_input_error(scene_file, "objects", "'" + command.object + "'",
                    "is not in the scene (it has: " + (names.empty() ? "nothing" : names) + ")");
}

std::vector<Behavior> sequence_behaviors(const std::vector<Behavior>& all,
                                         const SequenceResult& sequence) {
  std::vector<Behavior> out;
  for (const std::string& name : sequence.sequence)
    for (const Behavior& b : all)
      if (b.name == name) out.push_back(b);
  return out;
}

std::string what(const Rehearsal& r) {
  std::string s = describe(r.verdict);
  if (r.verdict == Verdict::collision_object || r.verdict == Verdict::collision_obstacle)
    s += " (" + r.link + " against " + r.obstacle + ")";
  if (r.via_point >= 0) s += " at via point " + std::to_string(r.via_point) + " of " + r.behavior;
  return s;
}

// The motion with the reach that hit an obstacle replaced by the global planner's way from its
// start to its end (the same goal, so what follows is unchanged); nothing when the failing
// behavior is no plain reach (it pushes or closes on the target) or no way is found.
std::optional<std::vector<BehaviorMotion>> around_obstacles(const RobotModel& robot, Arm arm,
                                                            std::vector<BehaviorMotion> motion,
                                                            const Rehearsal& failed,
                                                            const Scene& scene, const Box& target,
                                                            const PlanOptions& options) {
  for (BehaviorMotion& m : motion) {
    if (m.behavior != failed.behavior) continue;
    if (m.pushes_target || m.touches_target || m.holds_target || m.trajectory.size() < 2) break;
    GlobalPlanOptions o = options.global;
    o.dt = options.task_defaults.dt;
    o.speed = options.task_defaults.speed;
    const auto way = plan_tool_path(robot, arm, m.trajectory.points.front(),
                                    m.trajectory.points.back(), scene, target, o);
    if (!way) break;
    m.trajectory = timed_path(*way, o, m.trajectory.gripper.front());
    m.method = GenerationMethod::ompl;
    return motion;
  }
  return std::nullopt;
}

std::string what(const Attempt& a) {
  return a.skipped.empty() ? what(a.rehearsal) : a.skipped;
}

std::string task_words(const Command& c) {
  std::string s = c.verb.empty() ? c.goal : c.verb + " the " + c.object;
  const std::string d = to_string(c.direction);
  if (c.direction == Direction::left || c.direction == Direction::right) s += " to the " + d;
  if (c.direction == Direction::forward || c.direction == Direction::backward) s += " " + d;
  return s;
}

}  // namespace

std::vector<std::vector<Behavior>> arm_chains(const std::vector<Behavior>& sequence) {
  std::vector<std::vector<Behavior>> out;
  for (const Behavior& b : sequence) {
    if (b.is_terminal()) continue;
    if (out.empty() || b.pre == Condition::unnecessary) out.emplace_back();
    out.back().push_back(b);
  }
  return out;
}

Plan plan_task(const std::vector<Behavior>& behaviors, const Compensation& right,
               const Compensation& left, const RobotModel& robot, const Scene& scene,
               const std::string& scene_file, const Command& command, const PlanOptions& options) {
  Plan plan;
  plan.command = command;
  const Box& target = find_target(scene, scene_file, command);
  plan.sequence = find_sequence(BehaviorGraph(behaviors), command.goal);
  if (command.learning || plan.sequence.sequence.empty()) {
    plan.decision = Decision::learn;
    plan.missing =
        command.learning ? std::vector<std::string>{command.goal} : plan.sequence.missing;
    plan.message =
        command.learning ? "Please show me how to do '" + command.goal + "'."
        : plan.missing.empty()
            ? "I cannot build a behavior sequence: " + plan.sequence.reason + "."
            : "I have not learned '" + plan.missing.front() + "' yet. Please demonstrate it.";
    return plan;
  }
  const std::vector<Behavior> sequence = sequence_behaviors(behaviors, plan.sequence);
  Task task = options.task_defaults;
  task.target = target;
  task.direction = command.direction;
  task.obstacles = scene.obstacles;
  task.avoid_obstacles = command.wants("avoid", "obstacles");

  auto generate_for = [&](Arm arm, const std::vector<Behavior>& part, bool compensate, bool avoid) {
    Task t = task;
    t.avoid_obstacles = t.avoid_obstacles || avoid;
    if (options.use_compensator && compensate)
      t.compensation = (arm == Arm::right ? right : left).error;
    KinematicsWorkspace ws;
    forward_kinematics(robot, arm, robot.arm(arm).home, ws);
    return generate_motion(part, t, ws.tool_position);
  };
  // An arm's motion and its rehearsal. Eq 30 corrects the body, not the internal model: with an
  // error stored the rehearsal judges the motion the corrected body is expected to make, the
  // uncompensated one, and its joint path is that motion's, so the executor solves the compensated
  // via points itself.
  auto try_arm = [&](Arm arm, const std::vector<Behavior>& part, bool avoid) {
    std::vector<BehaviorMotion> motion = generate_for(arm, part, true, avoid);
    if (!options.use_compensator || (arm == Arm::right ? right : left).error.isZero()) {
      Rehearsal r = rehearse(robot, arm, motion, scene, target, options.rehearsal);
      return Attempt{strategy_of(arm), std::move(r), std::move(motion)};
    }
    Rehearsal r = rehearse(robot, arm, generate_for(arm, part, false, avoid), scene, target,
                           options.rehearsal);
    r.joint_path.clear();
    return Attempt{strategy_of(arm), std::move(r), std::move(motion)};
  };
  // The compensator's threshold: an arm whose stored error (eq 29) exceeds it is too far off for
  // eq 30 to correct and is left out until it is calibrated again.
  auto over_threshold = [&](Arm arm) {
    const Compensation& c = arm == Arm::right ? right : left;
    if (!options.use_compensator || c.error.norm() <= c.threshold) return std::string();
    char why[160];
    std::snprintf(why, sizeof why,
                  "has a stored error of %.1f cm, over its %.1f cm threshold (it needs "
                  "calibrating: cogil calibrate)",
                  c.error.norm(), c.threshold);
    return std::string(why);
  };

  // An arm's attempt. Whenever its motion hits an obstacle, ISAC avoids it before giving the arm
  // up (the dissertation's text: trajectories that avoid a detected obstacle): the potential field
  // (what "while avoiding obstacles" asks for from the start), then the global planner's way for
  // the reach, each rehearsed again. A failed attempt keeps the first motion's verdict.
  auto attempt_for = [&](Arm arm, const std::vector<Behavior>& part) {
    Attempt first = try_arm(arm, part, false);
    if (first.rehearsal.verdict != Verdict::collision_obstacle) return first;
    if (!task.avoid_obstacles && !options.avoid_when_blocked) return first;
    Attempt avoiding = first;
    if (!task.avoid_obstacles) {
      avoiding = try_arm(arm, part, true);
      if (avoiding.rehearsal.ok()) return avoiding;
    }
    if (!options.global_planning || avoiding.rehearsal.verdict != Verdict::collision_obstacle)
      return first;
    if (auto way = around_obstacles(robot, arm, avoiding.motion, avoiding.rehearsal, scene, target,
                                    options)) {
      Rehearsal again = rehearse(robot, arm, *way, scene, target, options.rehearsal);
      if (again.ok()) return Attempt{strategy_of(arm), std::move(again), std::move(*way)};
    }
    return first;
  };

  int chosen = -1;  // index into plan.attempts
  for (Arm arm : kArms) {
    if (std::string why = over_threshold(arm); !why.empty()) {
      Attempt skipped{strategy_of(arm), {}, {}};
      skipped.rehearsal.verdict = Verdict::unreachable;
      skipped.skipped = std::move(why);
      plan.attempts.push_back(std::move(skipped));
      continue;
    }
    Attempt attempt = attempt_for(arm, sequence);
    plan.attempts.push_back(std::move(attempt));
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
        if (!over_threshold(arm).empty()) continue;
        Attempt a = try_arm(arm, part, false);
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
