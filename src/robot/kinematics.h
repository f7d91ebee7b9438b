// robot: forward kinematics, Jacobian and inverse kinematics of one arm (the IRS Kinematics
// Module, eqs 76-77). Free functions over an immutable RobotModel and a preallocated
// KinematicsWorkspace: no call allocates on the heap (only the InputError of a bad input does).
#pragma once

#include <array>

#include "robot/robot_model.h"

namespace cogil {

// Rows 0-2: tool point velocity (cm/rad); rows 3-5: angular velocity (rad/rad). Base frame.
// Columns past the arm's dof are zero.
using ArmJacobian = Eigen::Matrix<double, 6, kMaxArmDof>;

inline const Vec3 kToolDown(0, 0, -1);  // the push orientation: hand hanging straight down

// Scratch and results of the last call; one per thread. Not shared between threads.
struct KinematicsWorkspace {
  std::array<Vec3, kMaxArmDof> joint_positions;  // P1..P6 (P7) of eq 77 (cm, base frame)
  std::array<Vec3, kMaxArmDof> joint_axes;       // unit axes in the base frame
  Vec3 tool_position = Vec3::Zero();             // the manipulation point
  Eigen::Matrix3d tool_rotation = Eigen::Matrix3d::Identity();
  ArmJacobian jacobian = ArmJacobian::Zero();

  Vec3 tool_axis() const { return tool_rotation.col(2); }
};

// Eq 77: joint positions P1..P6, tool point and tool orientation for q. Fills `ws`.
void forward_kinematics(const RobotModel& model, Arm arm, const JointVector& q,
                        KinematicsWorkspace& ws);

// Eq 77 by the general chain (any joint axis and origin), which forward_kinematics takes for an
// arm that is not ArmModel::principal_chain: the reference its short path is tested against.
void forward_kinematics_general(const RobotModel& model, Arm arm, const JointVector& q,
                                KinematicsWorkspace& ws);

// Forward kinematics, then the geometric Jacobian of the tool point into ws.jacobian.
const ArmJacobian& tool_jacobian(const RobotModel& model, Arm arm, const JointVector& q,
                                 KinematicsWorkspace& ws);

// A tool point to reach, optionally with the tool axis pointing along `axis`. The rotation about
// the tool axis is free (the hand's roll joint keeps the seed's value).
struct ToolTarget {
  Vec3 position = Vec3::Zero();
  Vec3 axis = kToolDown;
  bool constrain_axis = true;
};

struct IkOptions {
  double position_tolerance = 0.01;  // cm
  double axis_tolerance = 1e-4;      // rad
  double axis_weight = 20.0;         // cm per unit of axis error in the least-squares cost
  int max_iterations = 100;          // per attempt
  int restarts = 12;                 // spread (Halton) starts tried after the seed and home
  bool from_home = true;             // after the seed, try from home (the roll kept); false: not
  // A redundant arm: steps in the task's null space toward home (the hand's roll excepted), each
  // followed by a return onto the target, until one no longer brings the arm nearer home.
  int null_space_steps = 20;
  double null_space_step = 0.1;  // rad, the largest joint change of one step
  // The workspace already holds the seed's forward kinematics (a caller walking a path): the
  // first attempt starts without computing it again.
  bool seed_in_workspace = false;
  // Levenberg-Marquardt's first damping from the seed (then /10 on success, x10 on failure), > 0.
  // The start from home and the restarts take the default; a redundant arm's returns onto the
  // target after a null-space step (at most null_space_step away) take this one.
  double damping = 1e-2;
};

struct IkResult {
  bool success = false;
  JointVector q = JointVector::Zero();  // always within the joint limits
  double position_error = 0;            // cm
  double axis_error = 0;                // rad; 0 when the axis is not constrained
  int iterations = 0;                   // over all attempts
  int attempts = 0;                     // the starts tried (seed, home, restarts)
};

// Eq 76: joint angles that put the tool point at `target` (damped least squares with the joint
// limits enforced), starting from `seed` (warm start from the previous via point), then from
// home (IkOptions::from_home) and from a fixed spread of configurations until one converges. On
// failure, the attempt with the smallest error. A redundant arm's answer is then moved toward home
// in the null space. InputError for a non-finite target or seed, or an axis not of unit length.
IkResult inverse_kinematics(const RobotModel& model, Arm arm, const ToolTarget& target,
                            const JointVector& seed, KinematicsWorkspace& ws,
                            const IkOptions& options = {});

// sin and cos of a joint angle together, within 2 ulp of std::sin and std::cos: for |angle| up to
// 1e5 rad by reduction to [-pi/4, pi/4] and the Taylor polynomials (to x^15 and x^16, below half an
// ulp there), beyond that by std::sin and std::cos. A third of glibc's sincos in instructions,
// which was a tenth of a plan.
void sin_cos(double angle, double& s, double& c);

bool within_limits(const RobotModel& model, Arm arm, const JointVector& q);
JointVector clamp_to_limits(const RobotModel& model, Arm arm, const JointVector& q);

}  // namespace cogil
