// ros: ROS 1 nodes, one per computer of the dissertation's split (Chapter IV, "Communication",
// Fig. 48): perception (Sally), the central executive with memory (the laptop), and the body
// (Octavia's arm control; here MuJoCo as a simulated controller).
//
// Topics (docs/interface.md):
//  /cogil/scene                      std_msgs/String, the scene JSON (perception, latched)
//  /cogil/command                    std_msgs/String, a command (in)
//  /cogil/decision                   std_msgs/String, `cogil plan --json`'s document
//  /cogil/<arm>/joint_trajectory     trajectory_msgs/JointTrajectory, the executor's joint knots
//  /cogil/<arm>/gripper_trajectory   trajectory_msgs/JointTrajectory, joint "<arm>_gripper":
//                                    closure 0 (open) to 1 (closed) on the same clock and stamp
//  /cogil/rehearsal                  visualization_msgs/MarkerArray, the rehearsed hand paths (m)
//  /joint_states                     sensor_msgs/JointState, the body's joints (10 Hz when idle)
//  /cogil/body/result                std_msgs/String, {"target_displacement", "grasped", ...}
#pragma once

#include <array>
#include <functional>
#include <string>

#include "execution/executor.h"
#include "ros/ros_io.h"

namespace cogil::ros_nodes {

// The joint names of an arm's trajectory: the URDF's.
std::vector<std::string> joint_names(const RobotModel& robot, Arm arm);
rosio::JointTrajectory to_message(const RobotModel& robot, Arm arm, const JointReference& ref,
                                  double stamp);
// The arm a trajectory drives (by its joint names) and its knots. InputError for unknown or
// missing joints, a point of the wrong length, non-finite or decreasing values.
std::pair<Arm, JointReference> from_message(const RobotModel& robot,
                                            const rosio::JointTrajectory& message);
// An arm's gripper trajectory (joint "<arm>_gripper", one value in [0, 1] a point) and back.
// InputError for another joint, a point of the wrong length, a value outside [0, 1], a
// non-finite or decreasing time.
rosio::JointTrajectory to_message(Arm arm, const GripperReference& ref, double stamp);
GripperReference gripper_from_message(Arm arm, const rosio::JointTrajectory& message);

// The body: both arms follow their references under the executor's arm control in a MuJoCo world
// of the scene, each gripper taking hold of the nearest box within grip_reach as it closes;
// `on_state` sees the world every `state_dt` s of simulated time.
struct BodyRun {
  Vec3 target_start = Vec3::Zero(), target_end = Vec3::Zero();  // cm
  double target_rise = 0;                     // cm: the most the target rose above its start
  std::array<bool, 2> grasped{false, false};  // right, left: the gripper took hold of a box
  double sim_time = 0;                        // s
};
BodyRun follow(const RobotModel& robot, const Scene& scene, const Box& target,
               const std::array<JointReference, 2>& refs,
               const std::array<GripperReference, 2>& grippers, const ExecutionOptions& options,
               double state_dt, const std::function<void(const World&)>& on_state);

struct NodeOptions {
  std::string library, scene, robot, view;
  double realtime = 0;  // body: 1 runs the simulation at wall-clock speed; 0 as fast as it can
};
// Each runs until ROS shuts down (SIGINT, rosnode kill); InputError for bad files first.
void run_executive(rosio::Node& node, const NodeOptions& options);
void run_body(rosio::Node& node, const NodeOptions& options);
void run_perception(rosio::Node& node, const NodeOptions& options);

// A demonstration recorded as a bag (ros_io.h's topics under `prefix`, metres) and back.
void write_demonstration_bag(const std::string& path, const std::string& prefix,
                             const Demonstration& demonstration);
// InputError naming the bag when it cannot be read or lacks the topics.
Demonstration read_demonstration_bag(const std::string& path, const std::string& prefix);

}  // namespace cogil::ros_nodes
