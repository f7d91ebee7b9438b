// primitives: the 2nd-order attractor of eqs 66-67 / 71-72 and its exact one-step integration.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/json_field.h"
#include "core/types.h"

namespace cogil {

// tau z' = alpha_z (beta_z (g - y) - z) + f,  tau y' = z  (eqs 66-67 with f = 0, eqs 71-72).
struct SpringDamper {
  double alpha_z = 25.0;
  double beta_z = 25.0 / 4.0;  // alpha_z = 4 beta_z: critically damped

  // InputError unless both are positive and alpha_z >= 4 beta_z (critically or over-damped, as
  // eqs 66 and 71 require: no overshoot of the goal).
  void validate(const std::string& where) const;
};

// Rows: y (position, cm) and z = tau * dy/dt; one column per axis.
using SpringState = Eigen::Matrix<double, 2, 3>;

// The exact transition of the linear system above over one step dt, for a goal held constant over
// the step and a forcing term equal to the cubic through its values one step before, at both
// ends, and one step after. Error O(dt^4) in f only (RK4's order), none in the spring itself.
class ExactStep {
 public:
  ExactStep() = default;
  ExactStep(const SpringDamper& gains, double tau, double dt);
  // The same, remembered per thread for the last few (gains, tau, dt): a planner rolls out the
  // same behaviors' DMPs for every command, and a transition costs 2-12 thousand instructions.
  static const ExactStep& cached(const SpringDamper& gains, double tau, double dt);

  double dt() const { return dt_; }
  // From t to t + dt, given f at t - dt, t, t + dt, t + 2 dt. Never allocates.
  void advance(SpringState& state, const Vec3& goal, const Vec3& f_before, const Vec3& f0,
               const Vec3& f1, const Vec3& f_after) const;
  // The same toward a goal at the origin, its term left out (rollout()'s forced response).
  void advance_to_origin(SpringState& state, const Vec3& f_before, const Vec3& f0, const Vec3& f1,
                         const Vec3& f_after) const;
  // The spring alone (g = 0, f = 0) over one step: (y, z) of one axis times the transition.
  Eigen::Vector2d advance_free(const Eigen::Vector2d& state) const { return phi_ * state; }

 private:
  Eigen::Matrix2d phi_ = Eigen::Matrix2d::Identity();
  // Responses to the goal and to the four values of f (columns).
  Eigen::Matrix<double, 2, 5> gamma_ = Eigen::Matrix<double, 2, 5>::Zero();
  double dt_ = 0;
};

Json to_json(const SpringDamper& gains);
SpringDamper parse_spring_damper(const JsonField& field);

}  // namespace cogil
