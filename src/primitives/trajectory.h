// primitives: Table 5's generation toolbox (attractor, LWR reproduction, DMPs, potential fields,
// gripper) as one family of dynamical systems. Pure math: no behaviors, no robots. cm and s.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/json_field.h"
#include "core/types.h"

namespace cogil {

// A timed 3-D path of the hand with a gripper value per point (0 open, 1 closed); the output
// motion vector P of Chapter III's "Motion Trajectories Generation".
struct Trajectory {
  std::vector<double> times;
  std::vector<Vec3> points;
  std::vector<double> gripper;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  void reserve(std::size_t n);
  void push_back(double t, const Vec3& p, double grip);

  double duration() const;     // last time - first time; 0 when fewer than 2 points
  double path_length() const;  // sum of segment lengths
  // Throws InputError (naming `where`) unless the three lists have equal length, times are
  // finite and strictly increasing, and gripper values lie in [0, 1].
  void validate(const std::string& where = "trajectory") const;
};

// Linear interpolation of position and gripper at time t (clamped to the ends).
Vec3 position_at(const Trajectory& trajectory, double t);
double gripper_at(const Trajectory& trajectory, double t);

// `count` (>= 2) points evenly spaced in time over the same interval.
// The hand path and gripper of a demonstration, its time counted from the first sample.
Trajectory trajectory_of(const Demonstration& demonstration);

// The period of an oscillating motion along `axis` (0 x, 1 y, 2 z): the mean time between upward
// crossings of its mean, interpolated between samples; 0 with fewer than two crossings.
double oscillation_period(const Trajectory& trajectory, int axis = 2);

// The steps of dt (> 0) in a rollout of `duration` s: at least one.
inline std::size_t rollout_steps(double duration, double dt) {
  return static_cast<std::size_t>(std::max(1.0, std::round(duration / dt)));
}

Trajectory resample_uniform(const Trajectory& trajectory, std::size_t count);
// Evenly spaced by `dt` from the first time; the last point is the trajectory's end.
Trajectory resample_dt(const Trajectory& trajectory, double dt);

// Derivative of values sampled every dt: central differences, second-order one-sided at the ends
// (or wrapping around when `periodic`, the samples then being one cycle without its repeat).
std::vector<Vec3> differentiate(const std::vector<Vec3>& values, double dt, bool periodic = false);

Json to_json(const Trajectory& trajectory);
Trajectory parse_trajectory(const JsonField& field);

}  // namespace cogil
