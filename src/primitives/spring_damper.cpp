#include "primitives/spring_damper.h"

#include <cmath>

#include "core/error.h"

namespace cogil {

void SpringDamper::validate(const std::string& where) const {
  if (!(alpha_z > 0) || !std::isfinite(alpha_z))
    throw_input_error(where, "alpha_z", std::to_string(alpha_z), "is not positive");
  if (!(beta_z > 0) || !std::isfinite(beta_z))
    throw_input_error(where, "beta_z", std::to_string(beta_z), "is not positive");
  if (alpha_z < 4 * beta_z * (1 - 1e-12))
    throw_input_error(where, "beta_z", std::to_string(beta_z),
                      "exceeds alpha_z / 4 = " + std::to_string(alpha_z / 4) +
                          " (under-damped: the motion would overshoot the goal)");
}

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// Scaling and squaring with a degree-16 Taylor polynomial; ample for these small, stable systems.
Mat6 expm(const Mat6& m) {
  const double norm = m.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Mat6 a = m / std::ldexp(1.0, squarings);
  Mat6 term = Mat6::Identity(), sum = Mat6::Identity();
  for (int k = 1; k <= 16; ++k) {
    term = term * a / k;
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

}  // namespace

ExactStep::ExactStep(const SpringDamper& gains, double tau, double dt)
    : dt_(dt), alpha_beta_(gains.alpha_z * gains.beta_z) {
  if (!(tau > 0)) throw_input_error("dmp", "tau", std::to_string(tau), "is not positive");
  if (!(dt > 0)) throw_input_error("dmp", "dt", std::to_string(dt), "is not positive");
  // In the step's normalised time s = (t - t_k) / dt, with input u(s) = sum_i c_i s^i entering as
  // z' = u / tau: exp of [[A dt, B dt e0^T], [0, N]], N the generator of the monomials
  // (superdiagonal 1, 2, 3), holds the transition (top left) and the responses to s^i (top right).
  Mat6 m = Mat6::Zero();
  m(0, 1) = dt / tau;
  m(1, 0) = -alpha_beta_ * dt / tau;
  m(1, 1) = -gains.alpha_z * dt / tau;
  m(1, 2) = dt / tau;
  m(2, 3) = 1;
  m(3, 4) = 2;
  m(4, 5) = 3;
  const Mat6 e = expm(m);
  phi_ = e.topLeftCorner<2, 2>();
  gamma_ = e.topRightCorner<2, 4>();
}

void ExactStep::advance(SpringState& state, const Vec3& goal, const Vec3& f0, const Vec3& df0,
                        const Vec3& f1, const Vec3& df1) const {
  Eigen::Matrix<double, 4, 3> c;
  c.row(0) = (alpha_beta_ * goal + f0).transpose();
  c.row(1) = (dt_ * df0).transpose();
  c.row(2) = (3 * (f1 - f0) - dt_ * (2 * df0 + df1)).transpose();
  c.row(3) = (2 * (f0 - f1) + dt_ * (df0 + df1)).transpose();
  state = (phi_ * state + gamma_ * c).eval();
}

Json to_json(const SpringDamper& gains) {
  return {{"alpha_z", gains.alpha_z}, {"beta_z", gains.beta_z}};
}

SpringDamper parse_spring_damper(const JsonField& field) {
  SpringDamper gains{field.at("alpha_z").number(), field.at("beta_z").number()};
  gains.validate(field.file() + (field.path().empty() ? "" : ": " + field.path()));
  return gains;
}

}  // namespace cogil
