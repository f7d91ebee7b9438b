// Shared plans for the execution tests: Table 4's behaviors, generated and rehearsed as the
// executive would.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "execution/executor.h"
#include "memory/library.h"
#include "motion/task.h"
#include "robot/test/robot_test_util.h"

namespace cogil::test {

inline const RobotModel& robot() {
  return isac();
}

inline Behavior table4(const std::string& name) {
  for (const Behavior& b : table4_behaviors())
    if (b.name == name) return b;
  throw std::logic_error("no behavior " + name);
}

struct PushPlan {
  Scene scene;
  Box box;
  Arm arm = Arm::right;
  std::vector<BehaviorMotion> motion;
  Rehearsal rehearsal;
};

// "reaching" then "pushing <direction>" of `box` with `arm`, rehearsed.
inline PushPlan push_plan(const Box& box, Arm arm, const std::string& direction = "right",
                          const std::vector<Box>& obstacles = {}) {
  PushPlan p;
  p.box = box;
  p.arm = arm;
  p.scene.objects = {box};
  p.scene.obstacles = obstacles;
  Task task;
  task.target = box;
  task.direction = *direction_from_string(direction);
  task.obstacles = obstacles;
  KinematicsWorkspace ws;
  forward_kinematics(robot(), arm, robot().arm(arm).home, ws);
  p.motion =
      generate_motion({table4("reaching"), table4("pushing " + direction)}, task, ws.tool_position);
  p.rehearsal = rehearse(robot(), arm, p.motion, p.scene, box);
  return p;
}

// A straight hand motion from a to b in `points` via points over `seconds`.
inline BehaviorMotion straight(const std::string& behavior, const Vec3& a, const Vec3& b,
                               int points, double seconds) {
  BehaviorMotion m;
  m.behavior = behavior;
  for (int i = 0; i < points; ++i) {
    const double s = static_cast<double>(i) / (points - 1);
    m.trajectory.push_back(s * seconds, a + (b - a) * s, 0);
  }
  return m;
}

inline const Box kBox{"box", Vec3(40, -40, -46), Vec3(18, 18, 12), "yellow"};

}  // namespace cogil::test
