// Shared fixtures of the robot tests: the ISAC model and random configurations.
#pragma once

#include <cmath>
#include <random>

#include "robot/kinematics.h"

namespace cogil::test {

inline const RobotModel& isac() {
  static const RobotModel model = read_robot_model(default_robot_urdf());
  return model;
}

// Uniform within the joint limits, keeping `margin` (rad) away from each limit.
inline JointVector random_configuration(const RobotModel& model, Arm arm, std::mt19937& rng,
                                        double margin = 0) {
  const ArmModel& a = model.arm(arm);
  JointVector q = JointVector::Zero();
  for (int i = 0; i < a.dof; ++i) {
    q[i] = std::uniform_real_distribution<double>(a.lower[i] + margin, a.upper[i] - margin)(rng);
  }
  return q;
}

// A configuration whose tool point is in front of the body over the table (25 < x < x_max cm,
// -40 < z < 0), hand down, among those `keep` accepts.
template <class Keep>
JointVector random_reachable(const RobotModel& m, Arm arm, std::mt19937& rng, double x_max,
                             Keep keep) {
  KinematicsWorkspace ws;
  while (true) {
    const JointVector q = random_configuration(m, arm, rng, 0.05);
    if (!keep(q)) continue;
    forward_kinematics(m, arm, q, ws);
    const Vec3& p = ws.tool_position;
    if (p.x() > 25 && p.x() < x_max && p.z() > -40 && p.z() < 0 && ws.tool_axis().z() < -0.7)
      return q;
  }
}

// Reflection y -> -y that maps the right arm onto the left.
inline Eigen::Matrix3d mirror_y() {
  return Eigen::Vector3d(1, -1, 1).asDiagonal();
}

}  // namespace cogil::test
