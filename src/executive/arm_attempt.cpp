#include "executive/arm_attempt.h"

#include <cstdio>

namespace cogil {
namespace {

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

}  // namespace

std::string ArmPlanner::over_threshold(Arm arm) const {
  const Compensation& c = compensation(arm);
  if (!options_.use_compensator || c.error.norm() <= c.threshold) return "";
  char why[160];
  std::snprintf(why, sizeof why,
                "has a stored error of %.1f cm, over its %.1f cm threshold (it needs "
                "calibrating: cogil calibrate)",
                c.error.norm(), c.threshold);
  return why;
}

std::vector<BehaviorMotion> ArmPlanner::generate_for(Arm arm, const BehaviorSequence& part,
                                                     const Task& task, bool compensate,
                                                     bool avoid) const {
  Task t = task;
  t.avoid_obstacles = t.avoid_obstacles || avoid;
  if (options_.field_keeps_hand_clear)
    t.hand_clearance = robot_.arm(arm).hand_radius + options_.rehearsal.obstacle_margin;
  if (options_.use_compensator && compensate) t.compensation = compensation(arm).error;
  KinematicsWorkspace ws;
  forward_kinematics(robot_, arm, robot_.arm(arm).home, ws);
  return generate_motion(part, t, ws.tool_position);
}

// Eq 30 corrects the body, not the internal model: with an error stored the rehearsal judges the
// motion the corrected body is expected to make, the uncompensated one, and its joint path is that
// motion's, so the executor solves the compensated via points itself.
Attempt ArmPlanner::try_arm(Arm arm, const BehaviorSequence& part, const Task& task,
                            const Scene& scene, bool avoid) const {
  const auto tell = [&](const char* stage, const std::string& detail) {
    if (options_.on_stage) options_.on_stage(stage, detail);
  };
  tell("generation", to_string(arm));
  std::vector<BehaviorMotion> motion = generate_for(arm, part, task, true, avoid);
  if (!options_.use_compensator || compensation(arm).error.isZero()) {
    Rehearsal r = rehearse(robot_, arm, motion, scene, task.target, options_.rehearsal);
    tell("rehearsal", std::string(to_string(arm)) + ": " + to_string(r.verdict));
    return Attempt{strategy_of(arm), std::move(r), std::move(motion)};
  }
  Rehearsal r = rehearse(robot_, arm, generate_for(arm, part, task, false, avoid), scene,
                         task.target, options_.rehearsal);
  tell("rehearsal", std::string(to_string(arm)) + ": " + to_string(r.verdict));
  r.joint_path.clear();
  return Attempt{strategy_of(arm), std::move(r), std::move(motion)};
}

Attempt ArmPlanner::attempt(Arm arm, const BehaviorSequence& part, const Task& task,
                            const Scene& scene) const {
  Attempt first = try_arm(arm, part, task, scene, false);
  if (first.rehearsal.verdict != Verdict::collision_obstacle) return first;
  if (!task.avoid_obstacles && !options_.avoid_when_blocked) return first;
  Attempt avoiding = first;
  if (!task.avoid_obstacles) {
    avoiding = try_arm(arm, part, task, scene, true);
    if (avoiding.rehearsal.ok()) return avoiding;
  }
  if (!options_.global_planning || avoiding.rehearsal.verdict != Verdict::collision_obstacle)
    return first;
  if (auto way = around_obstacles(robot_, arm, avoiding.motion, avoiding.rehearsal, scene,
                                  task.target, options_)) {
    Rehearsal again = rehearse(robot_, arm, *way, scene, task.target, options_.rehearsal);
    if (again.ok()) return Attempt{strategy_of(arm), std::move(again), std::move(*way)};
  }
  return first;
}

TimedJointPath ArmPlanner::body_path(Arm arm, const Attempt& a) const {
  TimedJointPath path{via_point_times(a.motion, options_.settle_time), a.rehearsal.joint_path};
  if (path.q.size() == path.times.size()) return path;
  path.q.clear();
  KinematicsWorkspace ws;
  JointVector q = robot_.arm(arm).home;
  for (const BehaviorMotion& m : a.motion)
    for (const Vec3& p : m.trajectory.points) {
      q = inverse_kinematics(robot_, arm, ToolTarget{p, kToolDown, true}, q, ws,
                             options_.rehearsal.ik)
              .q;
      path.q.push_back(q);
    }
  return path;
}

}  // namespace cogil
