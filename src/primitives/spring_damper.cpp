#include "primitives/spring_damper.h"

#include <array>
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

const ExactStep& ExactStep::cached(const SpringDamper& gains, double tau, double dt) {
  struct Entry {
    SpringDamper gains;
    double tau = 0, dt = 0;  // 0: unused (no valid step asks for it)
    ExactStep step;
  };
  constexpr int kSize = 8;
  thread_local std::array<Entry, kSize> entries;
  thread_local int next = 0;
  for (const Entry& e : entries)
    if (e.dt == dt && e.tau == tau && e.gains.alpha_z == gains.alpha_z &&
        e.gains.beta_z == gains.beta_z && dt > 0 && tau > 0)
      return e.step;
  Entry& slot = entries[next];
  slot = {gains, tau, dt, ExactStep(gains, tau, dt)};  // an invalid tau or dt throws here
  next = (next + 1) % kSize;
  return slot.step;
}

ExactStep::ExactStep(const SpringDamper& gains, double tau, double dt) : dt_(dt) {
  const double alpha_beta = gains.alpha_z * gains.beta_z;
  if (!(tau > 0)) throw_input_error("dmp", "tau", std::to_string(tau), "is not positive");
  if (!(dt > 0)) throw_input_error("dmp", "dt", std::to_string(dt), "is not positive");
  // In the step's normalised time s = (t - t_k) / dt the system is w' = F w + b u(s), with
  // u(s) = sum_i c_i s^i. Then phi = exp(F) and the response to s^i is
  // gamma_i = int_0^1 exp(F (1 - s)) b s^i ds = sum_k F^k b i! / (k + i + 1)!.
  Eigen::Matrix<double, 2, 4> monomial;  // responses to s^i
  Eigen::Matrix2d f;
  f << 0, dt / tau, -alpha_beta * dt / tau, -gains.alpha_z * dt / tau;
  const Eigen::Vector2d b(0, dt / tau);
  const double norm = f.cwiseAbs().rowwise().sum().maxCoeff();
  if (norm <= 4) {  // the series reaches machine precision within 40 terms
    Eigen::Matrix2d power = Eigen::Matrix2d::Identity();  // F^k / k!
    Eigen::Vector2d fb = b;                               // F^k b
    phi_.setIdentity();
    monomial.setZero();
    double inverse = 1;  // 1 / (k + 1)!
    for (int k = 0; k < 40 && (k < 2 || power.cwiseAbs().maxCoeff() > 1e-18); ++k) {
      if (k > 0) {
        power = (power * f / k).eval();
        phi_ += power;
      }
      inverse /= k + 1;
      double ratio = inverse;  // i! / (k + i + 1)!
      for (int i = 0; i < 4; ++i) {
        monomial.col(i) += fb * ratio;
        ratio *= static_cast<double>(i + 1) / static_cast<double>(k + i + 2);
      }
      fb = (f * fb).eval();
    }
  } else {
    // Large steps: exp of [[F, b e0^T], [0, N]], N the generator of the monomials
    // (superdiagonal 1, 2, 3), holds phi (top left) and the responses to s^i (top right).
    Mat6 m = Mat6::Zero();
    m.topLeftCorner<2, 2>() = f;
    m.block<2, 1>(0, 2) = b;
    m(2, 3) = 1;
    m(3, 4) = 2;
    m(4, 5) = 3;
    const Mat6 e = expm(m);
    phi_ = e.topLeftCorner<2, 2>();
    monomial = e.topRightCorner<2, 4>();
  }
  // u(s) = alpha_z beta_z g + the cubic through f at s = -1, 0, 1, 2; rows: its coefficients of
  // 1, s, s^2, s^3 (Lagrange basis), columns: g, f(-1), f(0), f(1), f(2).
  Eigen::Matrix<double, 4, 5> cubic;
  cubic << alpha_beta, 0, 1, 0, 0,         //
      0, -1.0 / 3, -1.0 / 2, 1, -1.0 / 6,  //
      0, 1.0 / 2, -1, 1.0 / 2, 0,          //
      0, -1.0 / 6, 1.0 / 2, -1.0 / 2, 1.0 / 6;
  gamma_ = monomial * cubic;
}

void ExactStep::advance(SpringState& state, const Vec3& goal, const Vec3& f_before, const Vec3& f0,
                        const Vec3& f1, const Vec3& f_after) const {
  // Column by column (y and z of one axis form one SIMD pair): a fraction of the instructions
  // of the general matrix product.
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d next = phi_.col(0) * state(0, i) + phi_.col(1) * state(1, i) +
                                 gamma_.col(0) * goal[i] + gamma_.col(1) * f_before[i] +
                                 gamma_.col(2) * f0[i] + gamma_.col(3) * f1[i] +
                                 gamma_.col(4) * f_after[i];
    state.col(i) = next;
  }
}

void ExactStep::advance_to_origin(SpringState& state, const Vec3& f_before, const Vec3& f0,
                                  const Vec3& f1, const Vec3& f_after) const {
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d next = phi_.col(0) * state(0, i) + phi_.col(1) * state(1, i) +
                                 gamma_.col(1) * f_before[i] + gamma_.col(2) * f0[i] +
                                 gamma_.col(3) * f1[i] + gamma_.col(4) * f_after[i];
    state.col(i) = next;
  }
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
