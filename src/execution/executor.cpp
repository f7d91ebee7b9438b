#include "execution/executor.h"

#include <mujoco/mujoco.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/error.h"
#include "execution/controller.h"
#include "robot/kinematics.h"

namespace cogil {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
int index(Arm arm) {
  return arm == Arm::right ? 0 : 1;
}

void validate(const std::vector<BehaviorMotion>& motion, const std::vector<Arm>& arms,
              const std::vector<JointVector>& joint_path) {
  if (motion.empty()) throw_input_error("motion", "", "", "is empty: nothing to execute");
  if (arms.size() != motion.size())
    throw_input_error("motion", "arms", std::to_string(arms.size()),
                      "arms given for " + std::to_string(motion.size()) + " behaviors");
  std::size_t total = 0;
  for (std::size_t b = 0; b < motion.size(); ++b) {
    const std::string where = "motion[" + std::to_string(b) + "] '" + motion[b].behavior + "'";
    const Trajectory& tr = motion[b].trajectory;
    if (tr.empty()) throw_input_error(where, "points", "", "is empty");
    tr.validate(where);
    for (std::size_t j = 0; j < tr.size(); ++j)
      if (!tr.points[j].allFinite())
        throw_input_error(where, "points[" + std::to_string(j) + "]", "", "is not finite");
    total += tr.size();
  }
  if (joint_path.size() > total)
    throw_input_error("joint_path", "", std::to_string(joint_path.size()),
                      "entries for " + std::to_string(total) + " via points");
  for (std::size_t k = 0; k < joint_path.size(); ++k)
    if (!joint_path[k].allFinite())
      throw_input_error("joint_path[" + std::to_string(k) + "]", "", "", "is not finite");
}

// The commanded joint motion of both arms: rehearsed or IK-solved angles at the via points'
// times, each behavior followed by a hold; the arm without a behavior holds where it is.
struct Schedule {
  std::array<JointReference, 2> refs;
  std::vector<double> start, end;  // per behavior: time of its first via point, end of its hold
};

Schedule make_schedule(const RobotModel& robot, const std::vector<BehaviorMotion>& motion,
                       const std::vector<Arm>& arms, const std::vector<JointVector>& joint_path,
                       const ExecutionOptions& options) {
  Schedule s;
  std::array<JointVector, 2> q{robot.arm(Arm::right).home, robot.arm(Arm::left).home};
  for (Arm arm : kArms) s.refs[index(arm)].add(0, q[index(arm)]);
  KinematicsWorkspace ws;
  double t0 = 0;
  std::size_t k = 0;
  for (std::size_t b = 0; b < motion.size(); ++b) {
    const Trajectory& tr = motion[b].trajectory;
    const int a = index(arms[b]);
    for (Arm other : kArms)
      if (index(other) != a) s.refs[index(other)].add(t0, q[index(other)]);  // keep holding
    for (std::size_t j = 0; j < tr.size(); ++j, ++k) {
      if (k < joint_path.size()) {
        q[a] = joint_path[k];
      } else {  // eq 76, from the previous via point; the closest attempt when none converges
        q[a] = inverse_kinematics(robot, arms[b], ToolTarget{tr.points[j]}, q[a], ws, options.ik).q;
      }
      s.refs[a].add(t0 + tr.times[j] - tr.times.front(), q[a]);
    }
    s.start.push_back(t0);
    t0 += tr.duration() + options.settle_time;
    s.refs[a].add(t0, q[a]);
    s.end.push_back(t0);
  }
  return s;
}

// The behavior whose end eq 29 measures: the last reach (post-result 1, "minimize the distance
// between the hand and the target", moving no object) before the first push, else the behavior
// before the first push, else the last one.
std::size_t reach_index(const std::vector<BehaviorMotion>& motion) {
  std::size_t push = motion.size();
  for (std::size_t b = 0; b < motion.size() && push == motion.size(); ++b)
    if (motion[b].pushes_target) push = b;
  for (std::size_t b = push; b-- > 0;)
    if (motion[b].features.post == Condition::minimize_distance &&
        motion[b].features.pre != Condition::object_in_hand)
      return b;
  if (push > 0 && push < motion.size()) return push - 1;
  return push == motion.size() ? motion.size() - 1 : 0;
}

}  // namespace

ExecutionResult execute(const RobotModel& robot, const Scene& scene, const Box& target,
                        const std::vector<BehaviorMotion>& motion, const std::vector<Arm>& arms,
                        const std::vector<JointVector>& joint_path,
                        const ExecutionOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  validate(motion, arms, joint_path);
  bool one_arm = true;
  for (Arm a : arms) one_arm = one_arm && a == arms.front();
  static const std::vector<JointVector> kNone;
  const Schedule s = make_schedule(robot, motion, arms, one_arm ? joint_path : kNone, options);

  World world(robot, scene, target, options.world);
  const mjModel* m = world.model();
  mjData* d = world.data();
  std::array<JointVector, 2> offset;
  for (Arm arm : kArms) {
    offset[index(arm)] = options.encoder_offset_deg(arm) * kDeg;
    JointVector q0, qd0;
    s.refs[index(arm)].evaluate(0, q0, qd0);
    world.set_arm(arm, q0 - offset[index(arm)]);  // the encoders read the commanded start
  }
  world.check_start_clear();
  std::vector<JointPid> pids;
  for (Arm arm : kArms) {
    pids.emplace_back(pid_gains(world.mass_diagonal(arm), options.control_bandwidth_hz),
                      world.torque_limits(arm));
    pids.back().preload(world.gravity_torques(arm));
  }

  ExecutionResult r;
  r.arm = one_arm ? strategy_of(arms.front()) : Strategy::both;
  double push_start = std::numeric_limits<double>::infinity();
  Vec3 push_direction = Vec3::Zero();
  for (std::size_t b = 0; b < motion.size(); ++b)
    if (motion[b].pushes_target && std::isinf(push_start)) {
      push_start = s.start[b];
      push_direction = motion[b].push_direction;
    }
  const std::size_t reach = reach_index(motion);
  r.reach_behavior = motion[reach].behavior;
  r.reach_commanded = motion[reach].trajectory.points.back();
  bool reach_measured = false;

  KinematicsWorkspace fk;
  auto end_behavior = [&] {
    const std::size_t b = r.ends.size();
    const int a = index(arms[b]);
    forward_kinematics(robot, arms[b], world.joint_angles(arms[b]) + offset[a], fk);
    r.ends.push_back({motion[b].behavior, arms[b], s.start[b], s.end[b],
                      motion[b].trajectory.points.back(), world.tool_point(arms[b]),
                      fk.tool_position});
  };
  const Vec3 target0 = world.target_position();
  const double t_end = s.end.back() + options.final_time;
  const double dt = m->opt.timestep;
  double next_record = 0;
  std::size_t active = 0;
  JointVector q_ref, qd_ref;
  while (d->time < t_end) {
    const double t = d->time;
    while (active + 1 < motion.size() && s.start[active + 1] <= t) ++active;
    while (r.ends.size() < motion.size() && t >= s.end[r.ends.size()]) end_behavior();
    if (!reach_measured && t >= s.end[reach]) {
      r.reach_actual = world.tool_point(arms[reach]);
      reach_measured = true;
    }
    if (options.record_dt > 0 && t >= next_record) {
      next_record += options.record_dt;
      const Arm arm = arms[active];
      const Trajectory& tr = motion[active].trajectory;
      r.samples.push_back({t, arm, world.joint_angles(arm) / kDeg, world.tool_point(arm),
                           position_at(tr, tr.times.front() + t - s.start[active]),
                           world.target_position()});
    }
    const BehaviorMotion& now = motion[active];
    const double grip =
        gripper_at(now.trajectory, now.trajectory.times.front() + t - s.start[active]);
    if (world.holding_target() && grip < 0.5) world.release_target();
    if (!world.holding_target() && grip > 0.5 && now.touches_target &&
        world.tool_to_target(arms[active]) <= options.grip_reach) {
      world.grip_target(arms[active]);
      if (!r.grasped) r.grasp_time = t;
      r.grasped = true;
    }
    for (Arm arm : kArms) {
      const int a = index(arm);
      s.refs[a].evaluate(t, q_ref, qd_ref);
      world.set_torques(arm, pids[a].update(q_ref, qd_ref, world.joint_angles(arm) + offset[a],
                                            world.joint_velocities(arm), dt));
    }
    world.step();
    if (d->warning[mjWARN_BADQACC].number > 0 || !std::isfinite(d->qpos[0]))
      throw std::runtime_error("execution: the simulation diverged at t = " + std::to_string(t));
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (con.dist > 0) continue;
      GeomRole g1 = world.role(con.geom1), g2 = world.role(con.geom2);
      int robot_geom = con.geom1, other = con.geom2;
      if (g2 == GeomRole::robot) std::swap(robot_geom, other), std::swap(g1, g2);
      if (g1 == GeomRole::target && g2 == GeomRole::obstacle) r.target_obstacle_contact = true;
      if (g1 == GeomRole::obstacle && g2 == GeomRole::target) r.target_obstacle_contact = true;
      if (g1 != GeomRole::robot) continue;
      if (g2 == GeomRole::table) r.table_contact = true;
      const bool grasping = world.holding_target() ||
                            (now.touches_target && robot_geom == world.end_effector(arms[active]));
      if (g2 == GeomRole::target && d->time < push_start && !grasping)
        r.early_target_contact = true;
      if (g2 == GeomRole::obstacle && !r.obstacle_contact) {
        r.obstacle_contact = true;
        r.contact_link = world.label(robot_geom);
        r.contact_with = world.label(other);
        r.contact_time = d->time;
      }
    }
  }
  if (!reach_measured) r.reach_actual = world.tool_point(arms[reach]);
  while (r.ends.size() < motion.size()) end_behavior();
  r.reach_error = (r.reach_commanded - r.reach_actual).norm();
  r.target_displacement = world.target_position() - target0;
  r.displacement_along = r.target_displacement.dot(push_direction);
  const bool clean = !r.obstacle_contact && !r.early_target_contact;
  bool holds = false;
  for (const BehaviorMotion& b : motion) holds = holds || b.holds_target;
  r.success = clean && (std::isinf(push_start)
                            ? r.reach_error <= options.reach_threshold && (r.grasped || !holds)
                            : r.displacement_along >= options.success_distance);
  r.sim_time = d->time;
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

ExecutionResult execute(const RobotModel& robot, const Scene& scene, const Box& target, Arm arm,
                        const std::vector<BehaviorMotion>& motion,
                        const std::vector<JointVector>& joint_path,
                        const ExecutionOptions& options) {
  return execute(robot, scene, target, motion, std::vector<Arm>(motion.size(), arm), joint_path,
                 options);
}

ExecutionResult execute_plan(const RobotModel& robot, const Scene& scene, const Box& target,
                             const Plan& plan, const ExecutionOptions& options) {
  if (plan.motion.empty())
    throw_input_error("plan", "motion", to_string(plan.decision), "has no motion to execute");
  return execute(robot, scene, target, plan.motion, plan.motion_arms, plan.joint_path, options);
}

namespace {
Json vec3(const Vec3& v) {
  return Json::array({v.x(), v.y(), v.z()});
}
}  // namespace

Json to_json(const ExecutionResult& r, bool with_trajectory) {
  Json j = {{"arm", to_string(r.arm)},
            {"success", r.success},
            {"target_displacement", vec3(r.target_displacement)},
            {"displacement_along", r.displacement_along},
            {"obstacle_contact", r.obstacle_contact},
            {"early_target_contact", r.early_target_contact},
            {"table_contact", r.table_contact},
            {"target_obstacle_contact", r.target_obstacle_contact},
            {"reach_error", r.reach_error},
            {"grasped", r.grasped},
            {"grasp_time", r.grasp_time},
            {"reach",
             {{"behavior", r.reach_behavior},
              {"commanded", vec3(r.reach_commanded)},
              {"actual", vec3(r.reach_actual)}}},
            {"sim_time", r.sim_time},
            {"wall_time", r.wall_time}};
  Json ends = Json::array();
  for (const BehaviorEnd& e : r.ends)
    ends.push_back({{"behavior", e.behavior},
                    {"arm", to_string(e.arm)},
                    {"start", e.start},
                    {"end", e.end},
                    {"commanded", vec3(e.commanded)},
                    {"actual", vec3(e.actual)},
                    {"encoder", vec3(e.encoder)}});
  j["behaviors"] = std::move(ends);
  if (r.obstacle_contact)
    j["contact"] = {{"link", r.contact_link}, {"with", r.contact_with}, {"time", r.contact_time}};
  if (with_trajectory) {
    Json samples = Json::array();
    for (const ExecutionSample& s : r.samples)
      samples.push_back({{"t", s.t},
                         {"arm", to_string(s.arm)},
                         {"q", std::vector<double>(s.q.data(), s.q.data() + kArmDof)},
                         {"hand", vec3(s.hand)},
                         {"commanded", vec3(s.commanded)},
                         {"target", vec3(s.target)}});
    j["trajectory"] = std::move(samples);
  }
  return j;
}

}  // namespace cogil
