// execution: the arm control module of both arms of a World (the seed's PIDRight/PIDLeft), as the
// executor and the ROS body node run it.
#pragma once

#include <array>

#include "execution/controller.h"
#include "execution/world.h"

namespace cogil {

class ArmControl {
 public:
  // Computed torque (ExecutionOptions::computed_torque): the PID's output is an acceleration that
  // the arm's rows of the mass matrix turn into torques, the bias forces (gravity, Coriolis) added.
  // Otherwise the plain PID, gains from the mass matrix's diagonal now, gravity preloaded into its
  // integral. `world` holds the arms at their start.
  ArmControl(const World& world, double bandwidth_hz, bool computed_torque);

  // The torques (N m, within the limits) that drive `arm` toward q_ref, qd_ref from the measured
  // angles (the encoders' reading) and the true velocities.
  JointVector torques(const World& world, Arm arm, const JointVector& q_ref,
                      const JointVector& qd_ref, const JointVector& q_measured, double dt);

 private:
  std::array<JointPid, 2> pids_;
  std::array<JointVector, 2> limits_;  // N m, each arm's torque limits
  bool computed_torque_;
};

}  // namespace cogil
