#include "execution/executor.h"

#include <mujoco/mujoco.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/error.h"
#include "execution/arm_control.h"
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
  std::array<GripperReference, 2> grippers;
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
      s.grippers[a].add(t0 + tr.times[j] - tr.times.front(), tr.gripper[j]);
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

namespace {

// One goal's behaviors, one after another, each on its arm, with the state of its run.
struct Track {
  const std::vector<BehaviorMotion>& motion;
  std::vector<Arm> arms;
  std::string target;  // the box it works on ("" for the world's target)
  int box = 0;         // its index among the world's free boxes
  Schedule s;
  ExecutionResult r;
  double push_start = std::numeric_limits<double>::infinity();
  Vec3 push_direction = Vec3::Zero();
  std::size_t reach = 0, active = 0;
  bool reach_measured = false;
  Vec3 box0 = Vec3::Zero();

  Track(const RobotModel& robot, const std::vector<BehaviorMotion>& m, std::vector<Arm> a,
        const std::vector<JointVector>& joint_path, const ExecutionOptions& options)
      : motion(m), arms(std::move(a)) {
    validate(motion, arms, joint_path);
    bool one_arm = true;
    for (Arm x : arms) one_arm = one_arm && x == arms.front();
    static const std::vector<JointVector> kNone;
    s = make_schedule(robot, motion, arms, one_arm ? joint_path : kNone, options);
    r.arm = one_arm ? strategy_of(arms.front()) : Strategy::both;
    for (std::size_t b = 0; b < motion.size(); ++b)
      if (motion[b].pushes_target && std::isinf(push_start)) {
        push_start = s.start[b];
        push_direction = motion[b].push_direction;
      }
    reach = reach_index(motion);
    r.reach_behavior = motion[reach].behavior;
    r.reach_commanded = motion[reach].trajectory.points.back();
  }
  bool uses(Arm arm) const {
    for (Arm a : arms)
      if (a == arm) return true;
    return false;
  }
  double end_time() const { return s.end.back(); }
};

void note_obstacle(ExecutionResult& r, const std::string& link, const std::string& with, double t) {
  if (r.obstacle_contact) return;
  r.obstacle_contact = true;
  r.contact_link = link;
  r.contact_with = with;
  r.contact_time = t;
}

// Runs the tracks at once on one body: each arm follows the track that uses it (the first track
// moves an arm no track uses: it holds it).
void run(const RobotModel& robot, const Scene& scene, const Box& target, std::vector<Track>& tracks,
         const ExecutionOptions& options, ExecutionResult& all) {
  World world(robot, scene, target, options.world);
  for (Track& k : tracks)
    if (!k.target.empty()) k.box = world.box_index(k.target);
  const mjModel* m = world.model();
  mjData* d = world.data();
  std::array<Track*, 2> owner{&tracks.front(), &tracks.front()};
  for (Track& k : tracks)
    for (Arm arm : kArms)
      if (k.uses(arm)) owner[index(arm)] = &k;
  std::array<JointVector, 2> offset;
  for (Arm arm : kArms) {
    offset[index(arm)] = options.encoder_offset_deg(arm) * kDeg;
    JointVector q0, qd0;
    owner[index(arm)]->s.refs[index(arm)].evaluate(0, q0, qd0);
    world.set_arm(arm, q0 - offset[index(arm)]);  // the encoders read the commanded start
  }
  world.check_start_clear();
  ArmControl control(world, options.control_bandwidth_hz, options.computed_torque);
  double t_end = 0;
  for (Track& k : tracks) {
    k.box0 = world.box_position(k.box);
    t_end = std::max(t_end, k.end_time() + options.final_time);
  }
  KinematicsWorkspace fk;
  auto end_behavior = [&](Track& k) {
    const std::size_t b = k.r.ends.size();
    const int a = index(k.arms[b]);
    forward_kinematics(robot, k.arms[b], world.joint_angles(k.arms[b]) + offset[a], fk);
    k.r.ends.push_back({k.motion[b].behavior, k.arms[b], k.s.start[b], k.s.end[b],
                        k.motion[b].trajectory.points.back(), world.tool_point(k.arms[b]),
                        fk.tool_position});
  };
  auto track_of_box = [&](int box) -> Track* {
    for (Track& k : tracks)
      if (k.box == box) return &k;
    return nullptr;
  };
  const double dt = m->opt.timestep;
  double next_record = 0, next_progress = 0;
  JointVector q_ref, qd_ref;
  while (d->time < t_end) {
    const double t = d->time;
    if (options.on_progress && t >= next_progress) {
      options.on_progress(t, t_end);
      next_progress += options.progress_dt;
    }
    const bool record = options.record_dt > 0 && t >= next_record;
    if (record) next_record += options.record_dt;
    for (Track& k : tracks) {
      while (k.active + 1 < k.motion.size() && k.s.start[k.active + 1] <= t) ++k.active;
      while (k.r.ends.size() < k.motion.size() && t >= k.s.end[k.r.ends.size()]) end_behavior(k);
      if (!k.reach_measured && t >= k.s.end[k.reach]) {
        k.r.reach_actual = world.tool_point(k.arms[k.reach]);
        k.reach_measured = true;
      }
      const Arm arm = k.arms[k.active];
      const Trajectory& tr = k.motion[k.active].trajectory;
      const double local = tr.times.front() + t - k.s.start[k.active];
      if (record)
        all.samples.push_back({t, arm, world.joint_angles(arm) / kDeg, world.tool_point(arm),
                               position_at(tr, local), world.box_position(k.box),
                               robot.arm(arm).dof});
      const double grip = gripper_at(tr, local);
      for (Arm holder : kArms)
        if (world.held_by(holder) == k.box && grip < 0.5) world.release(holder);
      if (world.held_by(arm) != k.box && grip > 0.5 && k.motion[k.active].touches_target &&
          world.tool_to_box(arm, k.box) <= options.grip_reach) {
        world.grip(arm, k.box);
        if (!k.r.grasped) k.r.grasp_time = t;
        k.r.grasped = true;
      }
    }
    for (Arm arm : kArms) {
      const int a = index(arm);
      owner[a]->s.refs[a].evaluate(t, q_ref, qd_ref);
      world.set_torques(
          arm, control.torques(world, arm, q_ref, qd_ref, world.joint_angles(arm) + offset[a], dt));
    }
    world.step();
    if (d->warning[mjWARN_BADQACC].number > 0 || !std::isfinite(d->qpos[0]))
      throw std::runtime_error("execution: the simulation diverged at t = " + std::to_string(t));
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (con.dist > 0) continue;
      int g1 = con.geom1, g2 = con.geom2;
      if (world.role(g2) == GeomRole::robot && world.role(g1) != GeomRole::robot) std::swap(g1, g2);
      const GeomRole r1 = world.role(g1), r2 = world.role(g2);
      if (r1 == GeomRole::robot && r2 == GeomRole::robot) {  // the two arms
        for (Track& k : tracks)
          if (!k.r.arm_contact) {
            k.r.arm_contact = true;
            k.r.arm_contact_time = d->time;
          }
        continue;
      }
      if (r1 != GeomRole::robot) {  // a pushed or carried box against an obstacle or another box
        Track* k1 = world.box_of(g1) >= 0 ? track_of_box(world.box_of(g1)) : nullptr;
        Track* k2 = world.box_of(g2) >= 0 ? track_of_box(world.box_of(g2)) : nullptr;
        if (k1 && (k2 || r2 == GeomRole::obstacle)) k1->r.target_obstacle_contact = true;
        if (k2 && (k1 || r1 == GeomRole::obstacle)) k2->r.target_obstacle_contact = true;
        continue;
      }
      const Arm arm = *world.arm_of(g1);
      Track& k = *owner[index(arm)];
      const int box = world.box_of(g2);
      if (r2 == GeomRole::table) k.r.table_contact = true;
      if (r2 == GeomRole::obstacle) note_obstacle(k.r, world.label(g1), world.label(g2), d->time);
      if (box < 0) continue;
      if (box != k.box) {  // another goal's box is this arm's obstacle
        if (track_of_box(box)) note_obstacle(k.r, world.label(g1), world.label(g2), d->time);
        continue;
      }
      const BehaviorMotion& now = k.motion[k.active];
      const bool grasping =
          world.held_by(arm) == k.box || (now.touches_target && g1 == world.end_effector(arm));
      if (d->time < k.push_start && !grasping && !k.r.early_target_contact) {
        k.r.early_target_contact = true;
        k.r.early_contact_link = world.label(g1);
        k.r.early_contact_behavior = now.behavior;
        k.r.early_contact_time = d->time;
      }
    }
  }
  for (Track& k : tracks) {
    ExecutionResult& r = k.r;
    if (!k.reach_measured) r.reach_actual = world.tool_point(k.arms[k.reach]);
    while (r.ends.size() < k.motion.size()) end_behavior(k);
    r.reach_error = (r.reach_commanded - r.reach_actual).norm();
    r.target_displacement = world.box_position(k.box) - k.box0;
    r.displacement_along = r.target_displacement.dot(k.push_direction);
    const bool clean = !r.obstacle_contact && !r.early_target_contact && !r.arm_contact;
    bool holds = false;
    for (const BehaviorMotion& b : k.motion) holds = holds || b.holds_target;
    r.success = clean && (std::isinf(k.push_start)
                              ? r.reach_error <= options.reach_threshold && (r.grasped || !holds)
                              : r.displacement_along >= options.success_distance);
    r.sim_time = d->time;
  }
}

}  // namespace

ExecutionResult execute(const RobotModel& robot, const Scene& scene, const Box& target,
                        const std::vector<BehaviorMotion>& motion, const std::vector<Arm>& arms,
                        const std::vector<JointVector>& joint_path,
                        const ExecutionOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  std::vector<Track> tracks;
  tracks.emplace_back(robot, motion, arms, joint_path, options);
  ExecutionResult samples;
  run(robot, scene, target, tracks, options, samples);
  ExecutionResult r = std::move(tracks.front().r);
  r.target = target.name;
  r.samples = std::move(samples.samples);
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

ExecutionResult execute_together(const RobotModel& robot, const Scene& scene,
                                 const std::vector<GoalRun>& goals,
                                 const ExecutionOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (goals.size() != 2)
    throw_input_error("plan", "goals", std::to_string(goals.size()), "are not two goals");
  if (goals[0].arm == goals[1].arm)
    throw_input_error("plan", "goals", to_string(goals[0].arm), "is the arm of both goals");
  std::vector<Track> tracks;
  for (const GoalRun& g : goals)
    tracks.emplace_back(robot, g.motion, std::vector<Arm>(g.motion.size(), g.arm), g.joint_path,
                        options);
  ExecutionResult all;
  {  // The world's target is the first goal's; the second goal's is one of the scene's objects.
    const Box* second = scene.find_object(goals[1].target.name);
    if (!second || goals[1].target.name == goals[0].target.name)
      throw_input_error("scene", "objects", "'" + goals[1].target.name + "'",
                        "is not an object of the scene besides the first goal's");
    tracks[1].target = goals[1].target.name;
  }
  run(robot, scene, goals[0].target, tracks, options, all);
  all.arm = Strategy::both;
  all.success = true;
  for (std::size_t g = 0; g < tracks.size(); ++g) {
    ExecutionResult& r = tracks[g].r;
    r.target = goals[g].target.name;
    all.success = all.success && r.success;
    all.obstacle_contact = all.obstacle_contact || r.obstacle_contact;
    if (r.early_target_contact && !all.early_target_contact) {
      all.early_contact_link = r.early_contact_link;
      all.early_contact_behavior = r.early_contact_behavior;
      all.early_contact_time = r.early_contact_time;
    }
    all.early_target_contact = all.early_target_contact || r.early_target_contact;
    all.table_contact = all.table_contact || r.table_contact;
    all.target_obstacle_contact = all.target_obstacle_contact || r.target_obstacle_contact;
    all.arm_contact = all.arm_contact || r.arm_contact;
    all.grasped = all.grasped || r.grasped;
    if (r.obstacle_contact && all.contact_link.empty()) {
      all.contact_link = r.contact_link;
      all.contact_with = r.contact_with;
      all.contact_time = r.contact_time;
    }
    all.ends.insert(all.ends.end(), r.ends.begin(), r.ends.end());
    all.sim_time = r.sim_time;
  }
  const ExecutionResult& first = tracks.front().r;
  all.target = first.target;
  all.target_displacement = first.target_displacement;
  all.displacement_along = first.displacement_along;
  all.reach_behavior = first.reach_behavior;
  all.reach_commanded = first.reach_commanded;
  all.reach_actual = first.reach_actual;
  all.reach_error = first.reach_error;
  all.arm_contact_time = first.arm_contact_time;
  for (Track& k : tracks) all.goals.push_back(std::move(k.r));
  all.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return all;
}

ExecutionResult execute(const RobotModel& robot, const Scene& scene, const Box& target, Arm arm,
                        const std::vector<BehaviorMotion>& motion,
                        const std::vector<JointVector>& joint_path,
                        const ExecutionOptions& options) {
  return execute(robot, scene, target, motion, std::vector<Arm>(motion.size(), arm), joint_path,
                 options);
}

PlanSchedule plan_schedule(const RobotModel& robot, const Plan& plan,
                           const ExecutionOptions& options) {
  if (plan.decision == Decision::learn || (plan.motion.empty() && plan.goals.empty()))
    throw_input_error("plan", "motion", "", "is empty: nothing to execute");
  PlanSchedule out;
  if (plan.goals.empty()) {
    validate(plan.motion, plan.motion_arms, plan.joint_path);
    bool one_arm = true;
    for (Arm x : plan.motion_arms) one_arm = one_arm && x == plan.motion_arms.front();
    Schedule s = make_schedule(robot, plan.motion, plan.motion_arms,
                               one_arm ? plan.joint_path : std::vector<JointVector>{}, options);
    return {s.refs, s.grippers};
  }
  for (const GoalPlan& g : plan.goals) {
    const std::vector<Arm> arms(g.motion.size(), g.arm);
    validate(g.motion, arms, g.joint_path);
    Schedule s = make_schedule(robot, g.motion, arms, g.joint_path, options);
    out.joints[index(g.arm)] = s.refs[index(g.arm)];
    out.grippers[index(g.arm)] = s.grippers[index(g.arm)];
  }
  for (Arm arm : kArms)
    if (out.joints[index(arm)].empty()) out.joints[index(arm)].add(0, robot.arm(arm).home);
  return out;
}

ExecutionResult execute_plan(const RobotModel& robot, const Scene& scene, const Box& target,
                             const Plan& plan, const ExecutionOptions& options) {
  if (plan.motion.empty())
    throw_input_error("plan", "motion", to_string(plan.decision), "has no motion to execute");
  // The execution guard: a plan's motion runs only when the rehearsal approved it (a refused
  // plan still carries its last attempt's motion); forcing an arm goes through execute().
  if (plan.decision == Decision::refuse)
    throw_input_error("plan", "decision", to_string(plan.decision),
                      "approved no motion: it is not executed");
  if (!plan.goals.empty()) {
    std::vector<GoalRun> goals;
    for (const GoalPlan& g : plan.goals) goals.push_back({g.target, g.arm, g.motion, g.joint_path});
    return execute_together(robot, scene, goals, options);
  }
  return execute(robot, scene, target, plan.motion, plan.motion_arms, plan.joint_path, options);
}

namespace {
Json vec3(const Vec3& v) {
  return Json::array({v.x(), v.y(), v.z()});
}
}  // namespace

Json to_json(const ExecutionResult& r, bool with_trajectory) {
  Json j = {{"arm", to_string(r.arm)},
            {"target", r.target},
            {"success", r.success},
            {"target_displacement", vec3(r.target_displacement)},
            {"displacement_along", r.displacement_along},
            {"obstacle_contact", r.obstacle_contact},
            {"early_target_contact", r.early_target_contact},
            {"table_contact", r.table_contact},
            {"arm_contact", r.arm_contact},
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
  if (r.early_target_contact)
    j["early_contact"] = {{"link", r.early_contact_link},
                          {"behavior", r.early_contact_behavior},
                          {"time", r.early_contact_time}};
  if (!r.goals.empty()) {
    j["goals"] = Json::array();
    for (const ExecutionResult& g : r.goals) j["goals"].push_back(to_json(g, false));
  }
  if (with_trajectory) {
    Json samples = Json::array();
    for (const ExecutionSample& s : r.samples)
      samples.push_back({{"t", s.t},
                         {"arm", to_string(s.arm)},
                         {"q", std::vector<double>(s.q.data(), s.q.data() + s.joints)},
                         {"hand", vec3(s.hand)},
                         {"commanded", vec3(s.commanded)},
                         {"target", vec3(s.target)}});
    j["trajectory"] = std::move(samples);
  }
  return j;
}

}  // namespace cogil
