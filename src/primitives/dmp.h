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
// Forcing term (Ijspeert scaling): f(x) = x * k .* F(x), F the LWR of eq 68 over the phase and
// k = (g - y0) ./ A per axis, A the demonstrated g - y0. This is sum psi w / sum psi * x * (g - y0)
// with w = F / A; storing F in demonstration units keeps it meaningful on an axis whose
// demonstrated displacement is below `min_amplitude` (an out-and-back yo-yo): such an axis gets
// A = 0 and k = 1, i.e. the shape is reproduced unscaled instead of vanishing.
struct Dmp {
  SpringDamper gains;
  double alpha_x = 4.0;
  Lwr forcing;                    // F(x); no basis functions: the plain attractor of eqs 66-67
  double tau = 1.0;               // demonstrated duration, s
  Vec3 start = Vec3::Zero();      // demonstrated y0 (mean over the demonstrations)
  Vec3 goal = Vec3::Zero();       // demonstrated g
  Vec3 amplitude = Vec3::Zero();  // A; 0 on an axis means k = 1 there

  double phase(double t, double tau_now) const { return std::exp(-alpha_x * t / tau_now); }
  Vec3 spatial_scale(const Vec3& start_now, const Vec3& goal_now) const;  // k
  void validate(const std::string& where) const;
};

struct DmpOptions {
  SpringDamper gains;
  double alpha_x = 4.0;
  int basis_count = 10;
  double overlap = 0.5;  // neighbouring basis functions cross at this value
  double regularization = 1e-6;
  double min_amplitude = 1.0;  // cm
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

// Steps eqs 71-72 (with the phase solved exactly) by ExactStep. Construction precomputes
// everything; step() never allocates. `dmp` must outlive the integrator.
class DmpIntegrator {
 public:
  DmpIntegrator(const Dmp& dmp, const Vec3& start, const Vec3& goal, double tau, double dt);

  void step() { step(goal_); }
  void step(const Vec3& goal_now);  // toward a moved (virtual) goal, eq 73

  double time() const { return t_; }
  double phase() const { return phase_at(t_); }
  Vec3 position() const { return state_.row(0).transpose(); }
  Vec3 velocity() const { return state_.row(1).transpose() / tau_; }
  const Vec3& goal() const { return goal_; }
  double tau() const { return tau_; }
  double dt() const { return exact_.dt(); }

 private:
  double phase_at(double t) const { return dmp_->phase(t, tau_); }
  void forcing(double t, Vec3& f, Vec3& df) const;  // f(t) and df/dt

  const Dmp* dmp_;
  ExactStep exact_;
  SpringState state_;
  Vec3 goal_, scale_, f_, df_;
  double tau_, t_ = 0;
};

Trajectory rollout(const Dmp& dmp, const RolloutSpec& spec);

Json to_json(const Dmp& dmp);
Dmp parse_dmp(const JsonField& field);

}  // namespace cogil
