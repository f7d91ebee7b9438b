#include "robot/robot_model.h"

#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "core/files.h"
#include "robot/kinematics.h"

namespace cogil {
namespace {

// Home: the tool point kHomeForward in front of the shoulder and kHomeDrop below it (30 cm above
// the table), tool axis down, hand roll 0; solved once by IK from a bent-arm guess (the middle of
// each joint's range; a redundant arm's solution is the one nearest it in the null space).
constexpr double kHomeForward = 30.0;
constexpr double kHomeDrop = 16.0;

// The coordinate axis a non-zero `v` lies along (either sign), else -1.
int coordinate_axis(const Vec3& v) {
  for (int i = 0; i < 3; ++i)
    if (v[i] != 0 && v[(i + 1) % 3] == 0 && v[(i + 2) % 3] == 0) return i;
  return -1;
}

void derive(ArmModel& arm) {
  const Eigen::Isometry3d x2 = arm.joints[0].origin * arm.joints[1].origin;
  arm.shoulder = x2.translation();
  for (JointModel& j : arm.joints) {
    const int along = coordinate_axis(j.axis);
    j.principal_axis = along >= 0 && std::abs(j.axis[along]) == 1 ? along : -1;
    j.origin_turns = j.origin.linear() != Eigen::Matrix3d::Identity();
    const Vec3 t = j.origin.translation();
    j.translation_axis = t.isZero(0) ? 3 : coordinate_axis(t);
  }
  arm.principal_chain = true;
  for (int k = 0; k < arm.dof; ++k) {
    const JointModel& j = arm.joints[k];
    if (j.principal_axis < 0 || j.origin_turns || j.translation_axis < 0)
      arm.principal_chain = false;
  }
}

}  // namespace

RobotModel::RobotModel(std::string name, std::string source, ArmModel right, ArmModel left,
                       std::array<std::optional<JointVector>, 2> home, std::string urdf)
    : name_(std::move(name)),
      source_(std::move(source)),
      urdf_(urdf.empty() ? source_ : std::move(urdf)),
      arms_{std::move(right), std::move(left)} {
  for (int k = 0; k < 2; ++k) {
    ArmModel& arm = arms_[k];
    derive(arm);
    if (home[k]) {
      arm.home = *home[k];
      continue;
    }
    JointVector guess = 0.5 * (arm.lower + arm.upper);
    guess[arm.dof - 1] = 0;
    if (arm.redundant()) arm.home = guess;  // the null space then prefers mid-range
    KinematicsWorkspace ws;
    const ToolTarget target{arm.shoulder + Vec3(kHomeForward, 0, -kHomeDrop)};
    arm.home = inverse_kinematics(*this, arm.arm, target, guess, ws).q;
  }
}

WorkspaceParameters RobotModel::workspace(Arm which) const {
  KinematicsWorkspace ws;
  forward_kinematics(*this, which, JointVector::Zero(), ws);
  WorkspaceParameters p;
  p.length_shoulder = ws.joint_positions[1].norm();
  const int dof = arm(which).dof;
  for (int k = 1; k + 1 < dof; ++k) {
    p.length_arm += (ws.joint_positions[k + 1] - ws.joint_positions[k]).norm();
  }
  p.length_arm += (ws.tool_position - ws.joint_positions[dof - 1]).norm();
  return p;
}

std::string default_robot_urdf() {
  return data_path("robot/isac.urdf");
}

}  // namespace cogil
