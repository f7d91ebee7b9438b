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
    arms[to_string(a)] = {{"joints", std::move(joints)},
                          {"home", std::vector<double>(arm.home.data(), arm.home.data() + arm.dof)},
                          {"tool", arm.tool_link},
                          {"home_tool",
                           {ws.tool_position.x(), ws.tool_position.y(), ws.tool_position.z()}}};
  }
  return {{"name", robot.name()}, {"urdf", "/api/robot.urdf"}, {"arms", std::move(arms)}};
}

Json rehearsal_views(const Plan& plan, const RobotModel& robot) {
  KinematicsWorkspace ws;
  Json views = Json::object();
  for (const Attempt& a : plan.attempts) {
    if (a.arm == Strategy::both || a.motion.empty()) continue;
    Json hand = Json::array(), times = Json::array(), joints = Json::array(), tool = Json::array();
    double start = 0;  // each behavior's via points follow the one before
    for (const BehaviorMotion& m : a.motion) {
      const Trajectory& tr = m.trajectory;
      for (std::size_t k = 0; k < tr.size(); ++k) {
        hand.push_back({tr.points[k].x(), tr.points[k].y(), tr.points[k].z()});
        times.push_back(start + tr.times[k] - tr.times.front());
      }
      start += tr.duration();
    }
    const Arm arm = a.arm == Strategy::left ? Arm::left : Arm::right;
    const int dof = robot.arm(arm).dof;
    for (const JointVector& q : a.rehearsal.joint_path) {
      joints.push_back(std::vector<double>(q.data(), q.data() + dof));
      forward_kinematics(robot, arm, q, ws);
      tool.push_back({ws.tool_position.x(), ws.tool_position.y(), ws.tool_position.z()});
    }
    views[to_string(a.arm)] = {{"hand_path", std::move(hand)},
                               {"times", std::move(times)},
                               {"joint_path", std::move(joints)},
                               {"tool_path", std::move(tool)}};
  }
  // A command with two goals, both arms at once: each goal's arm on the executor's clock, as
  // rehearse_arms checked them against each other.
  if (plan.decision == Decision::both && !plan.goals.empty()) {
    Json both = Json::object();
    for (const GoalPlan& g : plan.goals) {
      Json hand = Json::array(), joints = Json::array(), tool = Json::array();
      for (const BehaviorMotion& m : g.motion)
        for (const Vec3& p : m.trajectory.points) hand.push_back({p.x(), p.y(), p.z()});
      const int dof = robot.arm(g.arm).dof;
      for (const JointVector& q : g.joint_path) {
        joints.push_back(std::vector<double>(q.data(), q.data() + dof));
        forward_kinematics(robot, g.arm, q, ws);
        tool.push_back({ws.tool_position.x(), ws.tool_position.y(), ws.tool_position.z()});
      }
      both[to_string(g.arm)] = {{"target", g.target.name},
                                {"hand_path", std::move(hand)},
                                {"times", via_point_times(g.motion, PlanOptions{}.settle_time)},
                                {"joint_path", std::move(joints)},
                                {"tool_path", std::move(tool)}};
    }
    views["both"] = std::move(both);
  }
  return views;
}

Json hand_paths(const Plan& plan) {
  Json paths = Json::object();
  for (const Attempt& a : plan.attempts) {
    Json path = Json::array();
    for (const BehaviorMotion& m : a.motion)
      for (const Vec3& p : m.trajectory.points) path.push_back({p.x(), p.y(), p.z()});
    paths[to_string(a.arm)] = std::move(path);
  }
  return paths;
}

}  // namespace cogil
