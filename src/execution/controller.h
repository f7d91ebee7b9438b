// execution: the arm control module (the seed's PIDRight/PIDLeft): a closed-loop PID on each
// joint, fed by a reference that interpolates the via points' joint angles in time.
#pragma once

#include <vector>

#include "robot/robot_model.h"

namespace cogil {

struct PidGains {
  JointVector kp = JointVector::Zero();  // N m / rad
  JointVector ki = JointVector::Zero();  // N m / (rad s)
  JointVector kd = JointVector::Zero();  // N m s / rad
};

// Gains that put each joint's closed loop (inertia M_ii, no coupling) at a triple pole -w,
// w = 2 pi bandwidth: kd = 3 w M, kp = 3 w^2 M, ki = w^3 M.
PidGains pid_gains(const JointVector& inertia, double bandwidth_hz);

// tau = kp e + ki integral(e) + kd (qd_ref - qd), e = q_ref - q_measured, each joint's torque
// clamped to its limit; the integral stops growing while its joint is saturated (anti-windup).
class JointPid {
 public:
  JointPid(const PidGains& gains, const JointVector& torque_limit);

  // Sets the integral term to hold `tau` (the arm was already holding its pose before the run).
  void preload(const JointVector& tau);
  JointVector update(const JointVector& q_ref, const JointVector& qd_ref,
                     const JointVector& q_measured, const JointVector& qd_measured, double dt);

 private:
  PidGains gains_;
  JointVector limit_;
  JointVector integral_ = JointVector::Zero();  // ki * integral(e), N m
};

// Joint angles through timed knots: cubic Hermite with Catmull-Rom tangents, zero velocity at
// the ends and at both knots of a hold (equal consecutive knots), constant outside the knots.
class JointReference {
 public:
  // Appends a knot; a time not after the last knot's replaces that knot.
  void add(double t, const JointVector& q);
  bool empty() const { return times_.empty(); }
  double end_time() const { return times_.empty() ? 0 : times_.back(); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<JointVector>& knots() const { return knots_; }
  const JointVector& last() const { return knots_.back(); }

  // Position and velocity at t.
  void evaluate(double t, JointVector& q, JointVector& qd) const;

 private:
  JointVector tangent(std::size_t k) const;

  std::vector<double> times_;
  std::vector<JointVector> knots_;
};

// The gripper's closure over time (0 open, 1 closed): the via points' values, linear between them
// as Trajectory's gripper_at, held before the first and after the last; 0 when empty.
class GripperReference {
 public:
  void add(double t, double closure);  // a time not after the last knot's replaces that knot
  bool empty() const { return times_.empty(); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<double>& closures() const { return closures_; }
  double at(double t) const;

 private:
  std::vector<double> times_, closures_;
};

}  // namespace cogil
