// primitives: the discrete dynamic movement primitive (eqs 71-72) and, without a forcing term,
// the 2nd-order attractor (eqs 66-67).
#pragma once

#include <cmath>
#include <span>

#include "primitives/lwr.h"
#include "primitives/spring_damper.h"
#include "primitives/trajectory.h"

namespace cogil {

// Canonical system tau x' = -alpha_x x, x(0) = 1: x(t) = exp(-alpha_x t / tau).
// Forcing term (Ijspeert scaling): f = x * k .* F(u), F the LWR of eq 68, k = (g - y0) ./ A per
// axis, A the demonstrated g - y0. This is sum psi w / sum psi * x * (g - y0) with w = F / A.
// - The basis functions (eq 69) are Gaussians in the phase's own time u = -ln(x) / alpha_x
//   = t / tau, evenly spaced on [0, 1] with one width: Ijspeert's "evenly spaced in time", and
//   cheap to evaluate (LwrEvaluator's recurrence).
// - F is kept in demonstration units, so an axis whose demonstrated displacement is below
//   `min_amplitude` (an out-and-back yo-yo) gets A = 0 and k = 1: its shape is reproduced
//   unscaled instead of vanishing with g - y0.
struct Dmp {
  SpringDamper gains;
  double alpha_x = 4.0;
  Lwr forcing;                    // F(u); no basis functions: the plain attractor of eqs 66-67
  double tau = 1.0;               // demonstrated duration, s
  Vec3 start = Vec3::Zero();      // demonstrated y0 (mean over the demonstrations)
  Vec3 goal = Vec3::Zero();       // demonstrated g
  Vec3 amplitude = Vec3::Zero();  // A; 0 on an axis means k = 1 there

  double phase(double t, double tau_now) const { return std::exp(-alpha_x * t / tau_now); }
  Vec3 spatial_scale(const Vec3& start_now, const Vec3& goal_now) const;  // k
  // f at time t for the given tau and k (the integrator's own evaluation is faster).
  Vec3 forcing_term(double t, double tau_now, const Vec3& k) const {
    return phase(t, tau_now) * k.cwiseProduct(forcing(t / tau_now));
  }
  void validate(const std::string& where) const;
};

struct DmpOptions {
  SpringDamper gains;
  double alpha_x = 4.0;
  int basis_count = 10;
  double overlap = 0.5;  // neighbouring basis functions cross at this value
  LwrFit fit;
  double min_amplitude = 1.0;  // cm
  double rest = 0.5;           // fraction of tau: rest at the goal appended to the demonstration
};

// The attractor of eqs 66-67 as a DMP without forcing term: tau sets its speed.
Dmp attractor(const SpringDamper& gains = {}, double tau = 1.0);

// Fits F to f_target = tau^2 y'' - alpha_z (beta_z (g - y) - tau y'), y' and y'' by central
// differences of the uniformly resampled demonstration; several demonstrations are stacked into
// one regression, each with its own tau (duration), y0 and g.
Dmp learn_dmp(const Trajectory& demonstration, const DmpOptions& options = {});
Dmp learn_dmp(std::span<const Trajectory> demonstrations, const DmpOptions& options = {});

struct RolloutSpec {
  Vec3 start = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
  double tau = 1.0;       // s; the demonstrated tau reproduces the demonstrated timing
  double dt = 0.01;       // s
  double duration = 0.0;  // s; 0 means tau
  double gripper = 0.0;   // value written on every point
};
// The demonstration's own start, goal and tau.
RolloutSpec demonstrated_spec(const Dmp& dmp);

// Steps eqs 71-72 by ExactStep, the phase solved exactly, f evaluated once per step (two steps
// ahead, for the cubic through four values). Construction precomputes everything; step() never
// allocates. `dmp` must outlive the integrator and stay unchanged; copies share it.
class DmpIntegrator {
 public:
  DmpIntegrator(const Dmp& dmp, const Vec3& start, const Vec3& goal, double tau, double dt);
  // The same with the forcing term's spatial scale k given instead of Dmp::spatial_scale's.
  DmpIntegrator(const Dmp& dmp, const Vec3& start, const Vec3& goal, const Vec3& scale, double tau,
                double dt);

  void step();                      // toward the goal it was made with
  void step(const Vec3& goal_now);  // toward a moved (virtual) goal, eq 73

  double time() const { return t_; }
  double phase() const { return x_; }
  Vec3 position() const { return state_.row(0).transpose(); }
  Vec3 velocity() const { return state_.row(1).transpose() / tau_; }
  const Vec3& goal() const { return goal_; }
  double tau() const { return tau_; }
  double dt() const { return exact_.dt(); }

 private:
  Vec3 forcing(double t, double x) const;  // f at time t with phase x
  void next_forcing();                     // t and x one step on, f two steps ahead

  LwrEvaluator evaluator_;
  LwrWalk walk_;  // F at t + 2 dt, step by step
  ExactStep exact_;
  SpringState state_;
  Vec3 goal_, scale_;
  bool goal_at_origin_ = false;  // its term is left out of each step (rollout()'s forced response)
  Vec3 f_[4];                    // f at t - dt, t, t + dt, t + 2 dt
  double tau_, t_ = 0;
  double x_ = 1, decay_ = 1;  // phase at t and its factor per step, exp(-alpha_x dt / tau)
};

// Eqs 71-72 from spec.start toward a goal held at spec.goal. The equations are linear in y - g, z
// and f, and f is linear in k, so the rollout is y_n = g + a_n (y0 - g) + k .* c_n: a_n the
// spring's response to a unit offset from its goal (ExactStep's transition), c_n its response
// from rest to f = x F(u) with k = 1 (DmpIntegrator's steps). Neither depends on y0, g or k, so
// each thread keeps c_n for the last eight (DMP, tau, dt, step count), the oldest replaced first,
// keyed by the gains, alpha_x, F, tau, dt and step count: a planner rolls the same behaviors out
// for every command. Equal to DmpIntegrator's steps within rounding.
Trajectory rollout(const Dmp& dmp, const RolloutSpec& spec);

Json to_json(const Dmp& dmp);
Dmp parse_dmp(const JsonField& field);

}  // namespace cogil
