#include "server/robot_view.h"

#include "robot/kinematics.h"

namespace cogil {

Json robot_json(const RobotModel& robot) {
  Json arms = Json::object();
  KinematicsWorkspace ws;
  for (Arm a : kArms) {
    const ArmModel& arm = robot.arm(a);
    forward_kinematics(robot, a, arm.home, ws);
    Json joints = Json::array();
    for (int i = 0; i < arm.dof; ++i) joints.push_back(arm.joints[i].name);
    arms[to_string(a)] = {
        {"joints", std::move(joints)},
        {"home", std::vector<double>(arm.home.data(), arm.home.data() + arm.dof)},
        {"tool", arm.tool_link},
        {"home_tool", {ws.tool_position.x(), ws.tool_position.y(), ws.tool_position.z()}}};
  }
  return {{"name", robot.name()}, {"urdf", "/api/robot.urdf"}, {"arms", std::move(arms)}};
}

namespace {

Json point(const Vec3& p) {
  return {p.x(), p.y(), p.z()};
}

// The via points of every behavior of a motion, in order (cm).
Json hand_path(const std::vector<BehaviorMotion>& motion) {
  Json hand = Json::array();
  for (const BehaviorMotion& m : motion)
    for (const Vec3& p : m.trajectory.points) hand.push_back(point(p));
  return hand;
}

// One arm's view: the motion's hand path, the via points' times, the rehearsed joint path and the
// tool point of each of its poses (eq 77).
Json arm_view(const RobotModel& robot, Arm arm, const std::vector<BehaviorMotion>& motion,
              const std::vector<double>& times, const std::vector<JointVector>& joint_path) {
  Json joints = Json::array(), tool = Json::array();
  KinematicsWorkspace ws;
  const int dof = robot.arm(arm).dof;
  for (const JointVector& q : joint_path) {
    joints.push_back(std::vector<double>(q.data(), q.data() + dof));
    forward_kinematics(robot, arm, q, ws);
    tool.push_back(point(ws.tool_position));
  }
  return {{"hand_path", hand_path(motion)},
          {"times", times},
          {"joint_path", std::move(joints)},
          {"tool_path", std::move(tool)}};
}

}  // namespace

Json rehearsal_views(const Plan& plan, const RobotModel& robot) {
  Json views = Json::object();
  for (const Attempt& a : plan.attempts) {
    if (a.arm == Strategy::both || a.motion.empty()) continue;
    std::vector<double> times;
    double start = 0;  // each behavior's via points follow the one before
    for (const BehaviorMotion& m : a.motion) {
      const Trajectory& tr = m.trajectory;
      for (double t : tr.times) times.push_back(start + t - tr.times.front());
      start += tr.duration();
    }
    const Arm arm = a.arm == Strategy::left ? Arm::left : Arm::right;
    views[to_string(a.arm)] = arm_view(robot, arm, a.motion, times, a.rehearsal.joint_path);
  }
  // A command with two goals, both arms at once: each goal's arm on the executor's clock, as
  // rehearse_arms checked them against each other.
  if (plan.decision == Decision::both && !plan.goals.empty()) {
    Json both = Json::object();
    for (const GoalPlan& g : plan.goals) {
      Json view = arm_view(robot, g.arm, g.motion,
                           via_point_times(g.motion, PlanOptions{}.settle_time), g.joint_path);
      view["target"] = g.target.name;
      both[to_string(g.arm)] = std::move(view);
    }
    views["both"] = std::move(both);
  }
  return views;
}

Json hand_paths(const Plan& plan) {
  Json paths = Json::object();
  for (const Attempt& a : plan.attempts) paths[to_string(a.arm)] = hand_path(a.motion);
  return paths;
}

}  // namespace cogil
