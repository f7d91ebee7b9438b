#include "execution/arm_control.h"

namespace cogil {
namespace {

JointPid arm_pid(const World& world, Arm arm, double bandwidth_hz, bool computed_torque) {
  const JointVector limits = world.torque_limits(arm);
  // Computed torque: gains per unit inertia and no limit of its own; torques() clamps the torques,
  // so the integral's anti-windup does not see that clamp.
  if (computed_torque) {
    const JointVector unit = (limits.array() > 0).cast<double>();
    return JointPid(pid_gains(unit, bandwidth_hz), unit * 1e6);
  }
  JointPid pid(pid_gains(world.mass_diagonal(arm), bandwidth_hz), limits);
  pid.preload(world.gravity_torques(arm));
  return pid;
}

}  // namespace

ArmControl::ArmControl(const World& world, double bandwidth_hz, bool computed_torque)
    : pids_{arm_pid(world, Arm::right, bandwidth_hz, computed_torque),
            arm_pid(world, Arm::left, bandwidth_hz, computed_torque)},
      limits_{world.torque_limits(Arm::right), world.torque_limits(Arm::left)},
      computed_torque_(computed_torque) {}

JointVector ArmControl::torques(const World& world, Arm arm, const JointVector& q_ref,
                                const JointVector& qd_ref, const JointVector& q_measured,
                                double dt) {
  const int a = arm == Arm::right ? 0 : 1;
  const JointVector u = pids_[a].update(q_ref, qd_ref, q_measured, world.joint_velocities(arm), dt);
  if (!computed_torque_) return u;
  return (world.inertia_times(arm, u) + world.gravity_torques(arm))
      .cwiseMax(-limits_[a])
      .cwiseMin(limits_[a]);
}

}  // namespace cogil
