#include "robot/kinematics.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <string>

#include "core/error.h"

namespace cogil {
namespace {

// Restart seeds: a Halton sequence (bases 2, 3, 5, 7, 11) over the inner 80% of each range.
double halton(int index, int base) {
  double f = 1, r = 0;
  for (int i = index; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

JointVector restart_seed(const ArmModel& arm, int k, double hand_roll) {
  constexpr std::array<int, kMaxArmDof - 1> bases = {2, 3, 5, 7, 11, 13};
  JointVector q = JointVector::Zero();
  for (int i = 0; i < arm.dof - 1; ++i) {
    q[i] = arm.lower[i] + (0.1 + 0.8 * halton(k + 1, bases[i])) * (arm.upper[i] - arm.lower[i]);
  }
  q[arm.dof - 1] = hand_roll;
  return q;
}

// The axis error is computed when first asked for, which converged() does only once the position
// has converged.
struct Residual {
  Eigen::Matrix<double, 6, 1> r;
  double position_error;
  Vec3 axis = Vec3::Zero(), wanted = Vec3::Zero();  // the tool axis and the target's
  bool constrained = false;
  double cost;

  double axis_error() const {
    if (axis_error_ < 0)
      axis_error_ = constrained ? angle(axis.cross(wanted).norm(), axis.dot(wanted)) : 0.0;
    return axis_error_;
  }

  // atan2(y, x) for y >= 0; below 1e-2 rad by atan's series to z^7 (the first term left out is
  // at most 1.2e-17 of the angle; within about an ulp of atan2), a sixth of its instructions.
  static double angle(double y, double x) {
    if (!(x > 0 && y < 1e-2 * x)) return std::atan2(y, x);
    const double z = y / x, z2 = z * z;
    return z * (1 + z2 * (-1.0 / 3 + z2 * (1.0 / 5 - z2 / 7)));
  }

 private:
  mutable double axis_error_ = -1;
};

Residual residual(const KinematicsWorkspace& ws, const ToolTarget& target, double weight) {
  Residual res;
  res.r.head<3>() = target.position - ws.tool_position;
  res.position_error = res.r.head<3>().norm();
  if (target.constrain_axis) {
    const Vec3 a = ws.tool_axis();
    res.r.tail<3>() = weight * (target.axis - a);
    res.axis = a;
    res.wanted = target.axis;
    res.constrained = true;
  } else {
    res.r.tail<3>().setZero();
  }
  res.cost = res.r.squaredNorm();
  return res;
}

bool converged(const Residual& res, const IkOptions& options) {
  return res.position_error <= options.position_tolerance &&
         res.axis_error() <= options.axis_tolerance;
}

// Column k of the tool point's Jacobian (cm/rad) at the configuration `ws` holds.
Vec3 tool_point_column(const KinematicsWorkspace& ws, int k) {
  return ws.joint_axes[k].cross(ws.tool_position - ws.joint_positions[k]);
}

// The tool Jacobian at the configuration whose forward kinematics `ws` holds.
void fill_jacobian(int dof, KinematicsWorkspace& ws) {
  for (int k = dof; k < kMaxArmDof; ++k) ws.jacobian.col(k).setZero();
  for (int k = 0; k < dof; ++k) {
    ws.jacobian.block<3, 1>(0, k) = tool_point_column(ws, k);
    ws.jacobian.block<3, 1>(3, k) = ws.joint_axes[k];
  }
}

// The Jacobian of the residual: tool point rows, then w (axis_k x a) rows (d a / d q_k), at the
// configuration whose forward kinematics `ws` holds.
template <int N>
Eigen::Matrix<double, 6, N> residual_jacobian(const ToolTarget& target, double w,
                                              const KinematicsWorkspace& ws) {
  Eigen::Matrix<double, 6, N> j;
#pragma GCC unroll 8
  for (int k = 0; k < N; ++k) j.template block<3, 1>(0, k) = tool_point_column(ws, k);
  if (target.constrain_axis) {
    const Vec3 axis = ws.tool_axis();
#pragma GCC unroll 8
    for (int k = 0; k < N; ++k) j.template block<3, 1>(3, k) = w * ws.joint_axes[k].cross(axis);
  } else {
    j.template bottomRows<3>().setZero();
  }
  return j;
}

// h x = g in place for a symmetric positive definite h (the damped normal equations), by Cholesky
// factorization unrolled for N: a seventh of the instructions of Eigen's pivoting LDLT for 6 x 6.
// False, x untouched, when h is not positive definite to rounding.
template <int N>
bool solve_spd(Eigen::Matrix<double, N, N> h, Eigen::Matrix<double, N, 1>& x) {
#pragma GCC unroll 8
  for (int j = 0; j < N; ++j) {
    double d = h(j, j);
#pragma GCC unroll 8
    for (int k = 0; k < j; ++k) d -= h(j, k) * h(j, k);
    if (!(d > 0)) return false;               // rounding: no step, more damping
    const double inverse = 1 / std::sqrt(d);  // one division a column: they are slow and serial
    h(j, j) = inverse;                        // the diagonal holds 1 / L(j, j)
#pragma GCC unroll 8
    for (int i = j + 1; i < N; ++i) {
      double v = h(i, j);
#pragma GCC unroll 8
      for (int k = 0; k < j; ++k) v -= h(i, k) * h(j, k);
      h(i, j) = v * inverse;
    }
  }
#pragma GCC unroll 8
  for (int i = 0; i < N; ++i) {  // L y = g
#pragma GCC unroll 8
    for (int k = 0; k < i; ++k) x[i] -= h(i, k) * x[k];
    x[i] *= h(i, i);
  }
#pragma GCC unroll 8
  for (int i = N - 1; i >= 0; --i) {  // L^T x = y
#pragma GCC unroll 8
    for (int k = i + 1; k < N; ++k) x[i] -= h(k, i) * x[k];
    x[i] *= h(i, i);
  }
  return true;
}

// Levenberg-Marquardt on the residual [p* - p; w (a* - a)], projected onto the joint limits, for
// an arm of N joints. Eq 76 is solved numerically; the IRS only needs a solution and its residual.
// Short of the tolerances (a target out of reach) an attempt ends at a local minimum: five
// consecutive steps that each cut the cost by under 0.1 %, one that cuts it by under kSettled
// (relative), or a step that would move no joint by kSmallestStep.
constexpr double kSettled = 1e-9, kSmallestStep = 1e-9;  // relative; rad
template <int N>
IkResult solve_from(const RobotModel& model, Arm arm, const ToolTarget& target, JointVector q,
                    KinematicsWorkspace& ws, const IkOptions& options) {
  using Vector = Eigen::Matrix<double, N, 1>;
  const ArmModel& a = model.arm(arm);
  const double w = options.axis_weight;
  const JointVector seed = q;
  q = q.cwiseMax(a.lower).cwiseMin(a.upper);
  if (!options.seed_in_workspace || q != seed) forward_kinematics(model, arm, q, ws);
  Residual best = residual(ws, target, w);
  double lambda = options.damping;
  int stalled = 0;  // consecutive iterations that cut the cost by less than 0.1%
  IkResult result;
  bool ws_at_q = true;  // ws holds the forward kinematics of q (not of a rejected trial)
  for (; result.iterations < options.max_iterations && !converged(best, options);
       ++result.iterations) {
    if (!ws_at_q) forward_kinematics(model, arm, q, ws);
    ws_at_q = true;
    const Eigen::Matrix<double, 6, N> j = residual_jacobian<N>(target, w, ws);
    // Joints held at a limit by the descent direction g = J^T r leave the problem (active set):
    // their rows and columns of J^T J and their g are zero. Written out, J^T J is its upper
    // triangle mirrored, a third of Eigen's fixed-size product in instructions.
    Vector g;
    std::array<bool, N> active;
#pragma GCC unroll 8
    for (int k = 0; k < N; ++k) {
      g[k] = j.col(k).dot(best.r);
      active[k] = !((q[k] <= a.lower[k] && g[k] < 0) || (q[k] >= a.upper[k] && g[k] > 0));
      if (!active[k]) g[k] = 0;
    }
    Eigen::Matrix<double, N, N> jtj;
#pragma GCC unroll 8
    for (int c = 0; c < N; ++c)
#pragma GCC unroll 8
      for (int r = 0; r <= c; ++r)
        jtj(r, c) = jtj(c, r) = active[r] && active[c] ? j.col(r).dot(j.col(c)) : 0.0;
    bool improved = false, settled = false;
    while (!improved && lambda < 1e8) {
      Eigen::Matrix<double, N, N> h = jtj;
      h.diagonal().array() += lambda * (1.0 + jtj.diagonal().array());
      Vector step = g;
      if (!solve_spd<N>(h, step)) {
        lambda *= 10;
        continue;
      }
      const double largest = step.cwiseAbs().maxCoeff();
      if (largest > 0.5) step *= 0.5 / largest;  // at most 0.5 rad per joint per iteration
      if (largest < kSmallestStep) break;        // rounding: q is where the cost is least
      JointVector trial = q;
      trial.template head<N>() += step;
      trial = trial.cwiseMax(a.lower).cwiseMin(a.upper);
      forward_kinematics(model, arm, trial, ws);
      ws_at_q = false;
      const Residual res = residual(ws, target, w);
      if (res.cost < best.cost) {
        ws_at_q = true;
        stalled = res.cost > 0.999 * best.cost ? stalled + 1 : 0;
        settled = res.cost > (1 - kSettled) * best.cost;
        q = trial;
        best = res;
        lambda = std::max(lambda * 0.1, 1e-9);
        improved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!improved || stalled == 5 || settled) break;  // a local minimum (often at a joint limit)
  }
  if (!ws_at_q) forward_kinematics(model, arm, q, ws);  // leave the workspace at the answer
  result.success = converged(best, options);
  result.q = q;
  result.position_error = best.position_error;
  result.axis_error = best.axis_error();
  return result;
}

IkResult solve_from(const RobotModel& model, Arm arm, const ToolTarget& target,
                    const JointVector& q, KinematicsWorkspace& ws, const IkOptions& options) {
  return model.arm(arm).dof == 7 ? solve_from<7>(model, arm, target, q, ws, options)
                                 : solve_from<6>(model, arm, target, q, ws, options);
}

// A redundant arm's self-motion toward home: dq = (I - J+ J)(home - q), J+ the damped
// pseudo-inverse of the residual's Jacobian, scaled to at most `null_space_step`; then back onto
// the target from q + dq. The hand's roll keeps its value (the tool axis leaves it free).
IkResult prefer_home(const RobotModel& model, Arm arm, const ToolTarget& target, IkResult best,
                     KinematicsWorkspace& ws, const IkOptions& options) {
  constexpr int N = kMaxArmDof;
  const ArmModel& a = model.arm(arm);
  const auto distance = [&](const JointVector& q) {
    return (q - a.home).template head<N - 1>().squaredNorm();
  };
  IkOptions back = options;
  back.max_iterations = 20;
  back.seed_in_workspace = false;
  for (int step = 0; step < options.null_space_steps; ++step) {
    forward_kinematics(model, arm, best.q, ws);
    const Eigen::Matrix<double, 6, N> j = residual_jacobian<N>(target, options.axis_weight, ws);
    Eigen::Matrix<double, 6, 6> jjt = j * j.transpose();
    jjt.diagonal().array() += 1e-6;
    const Eigen::Matrix<double, N, N> projector =
        Eigen::Matrix<double, N, N>::Identity() - j.transpose() * jjt.ldlt().solve(j);
    JointVector toward = a.home - best.q;
    toward[N - 1] = 0;
    JointVector dq = projector * toward;
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest < 1e-4) break;
    if (largest > options.null_space_step) dq *= options.null_space_step / largest;
    IkResult next = solve_from<N>(model, arm, target, best.q + dq, ws, back);
    if (!next.success || distance(next.q) >= distance(best.q) - 1e-8) break;
    next.iterations += best.iterations;
    next.attempts = best.attempts;
    best = next;
  }
  return best;
}
}  // namespace

namespace {

// The two coordinate axes after axis i, in the right-handed order.
constexpr int kNext[3] = {1, 2, 0}, kAfter[3] = {2, 0, 1};

// r = r * R(axis, angle), s and c its sine and cosine. About a principal axis (every joint of an
// arm built from URDF boxes and cylinders) that is two columns turned in their plane, a sixth of
// the general product.
void turn(Eigen::Matrix3d& r, const Vec3& axis, int principal, double s, double c) {
  if (principal < 0) {  // Rodrigues: c I + s [axis]x + (1 - c) axis axis^T
    Eigen::Matrix3d cross;
    cross << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
    r = r * (c * Eigen::Matrix3d::Identity() + s * cross + (1 - c) * axis * axis.transpose());
    return;
  }
  const int j = kNext[principal], k = kAfter[principal];
  s *= axis[principal];
  const Vec3 cj = r.col(j), ck = r.col(k);
  r.col(j) = c * cj + s * ck;
  r.col(k) = c * ck - s * cj;
}

// sin_cos (kinematics.h), defined here so that the chain below can inline it.
inline void sin_cos_kernel(double angle, double& s, double& c) {
  if (!(std::abs(angle) <= 1e5)) {
    s = std::sin(angle);
    c = std::cos(angle);
    return;
  }
  // angle = n pi/2 + r, |r| <= pi/4 (Cody-Waite): pi/2 as 33 bits, so that n times them is exact
  // for |n| < 2^20, and the rest, which carries to about 1e-27.
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPiOver2High = 1.57079632673412561417e+00;
  constexpr double kPiOver2Low = 6.07710050650619224932e-11;
  // Rounded to the nearest integer (ties to even) by adding and taking away 1.5 * 2^52, exact
  // for |x| < 2^51: std::nearbyint is a call into libm without SSE4.1 (895 calls a plan).
  constexpr double kRound = 6755399441055744.0;
  const double n = (angle * kTwoOverPi + kRound) - kRound;
  const double r = (angle - n * kPiOver2High) - n * kPiOver2Low;
  const double r2 = r * r;
  // 1/k! for the odd (sin) and even (cos) terms, Horner from the highest.
  const double sin_r =
      r + r * r2 *
              (-1.0 / 6 +
               r2 * (1.0 / 120 +
                     r2 * (-1.0 / 5040 +
                           r2 * (1.0 / 362880 +
                                 r2 * (-1.0 / 39916800 +
                                       r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000)))))));
  const double cos_r =
      1 + r2 * (-0.5 +
                r2 * (1.0 / 24 +
                      r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
                                               r2 * (-1.0 / 3628800 +
                                                     r2 * (1.0 / 479001600 +
                                                           r2 * (-1.0 / 87178291200 +
                                                                 r2 * (1.0 / 20922789888000))))))));
  switch (static_cast<long long>(n) & 3) {
    case 0:
      s = sin_r, c = cos_r;
      break;
    case 1:
      s = cos_r, c = -sin_r;
      break;
    case 2:
      s = -sin_r, c = -cos_r;
      break;
    default:
      s = -cos_r, c = sin_r;
  }
}

// The chain of eq 77 for an arm of N joints (a trip count the compiler knows).
template <int N>
void chain(const ArmModel& a, const JointVector& q, KinematicsWorkspace& ws) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();  // orientation of the current frame
  Vec3 p = Vec3::Zero();                            // its origin
  // The joints' sines and cosines first: independent of each other and of the chain, so that
  // their polynomials overlap instead of waiting in it.
  std::array<double, N> sines, cosines;
  for (int k = 0; k < N; ++k) sin_cos_kernel(q[k], sines[k], cosines[k]);
  for (int k = 0; k < N; ++k) {
    const JointModel& joint = a.joints[k];
    p += r * joint.origin.translation();
    if (joint.origin_turns) r = r * joint.origin.linear();
    ws.joint_positions[k] = p;
    const int principal = joint.principal_axis;
    ws.joint_axes[k] =
        principal < 0 ? Vec3(r * joint.axis) : Vec3(joint.axis[principal] * r.col(principal));
    turn(r, joint.axis, principal, sines[k], cosines[k]);
  }
  ws.tool_position = p + r * a.tool.translation();
  ws.tool_rotation = r * a.tool.linear();
}

// chain<N> for an ArmModel::principal_chain, the same arithmetic on the frame's columns: a
// translation along one axis adds one column times its length (the other two products are
// zeros), and the turn is inlined. Bit for bit chain<N>'s results, in half its instructions.
template <int N>
void principal_chain(const ArmModel& a, const JointVector& q, KinematicsWorkspace& ws) {
  std::array<Vec3, 3> r = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};  // the frame's columns
  Vec3 p = Vec3::Zero();
  std::array<double, N> sines, cosines;
  for (int k = 0; k < N; ++k) sin_cos_kernel(q[k], sines[k], cosines[k]);
  for (int k = 0; k < N; ++k) {
    const JointModel& joint = a.joints[k];
    const int along = joint.translation_axis;
    if (along < 3) p += r[along] * joint.origin.translation()[along];
    ws.joint_positions[k] = p;
    const int principal = joint.principal_axis;
    const double sign = joint.axis[principal];
    ws.joint_axes[k] = sign * r[principal];
    const int j = kNext[principal], i = kAfter[principal];
    const double s = sines[k] * sign, c = cosines[k];
    const Vec3 cj = r[j], ci = r[i];
    r[j] = c * cj + s * ci;
    r[i] = c * ci - s * cj;
  }
  Eigen::Matrix3d frame;
  frame << r[0], r[1], r[2];
  ws.tool_position = p + frame * a.tool.translation();
  ws.tool_rotation.noalias() = frame * a.tool.linear();
}

}  // namespace

void forward_kinematics(const RobotModel& model, Arm arm, const JointVector& q,
                        KinematicsWorkspace& ws) {
  const ArmModel& a = model.arm(arm);
  if (a.principal_chain) {
    if (a.dof == 7) return principal_chain<7>(a, q, ws);
    return principal_chain<6>(a, q, ws);
  }
  forward_kinematics_general(model, arm, q, ws);
}

void forward_kinematics_general(const RobotModel& model, Arm arm, const JointVector& q,
                                KinematicsWorkspace& ws) {
  const ArmModel& a = model.arm(arm);
  if (a.dof == 7) return chain<7>(a, q, ws);
  chain<6>(a, q, ws);  // an arm has six or seven joints (robot_model.h)
}

const ArmJacobian& tool_jacobian(const RobotModel& model, Arm arm, const JointVector& q,
                                 KinematicsWorkspace& ws) {
  forward_kinematics(model, arm, q, ws);
  fill_jacobian(model.arm(arm).dof, ws);
  return ws.jacobian;
}

IkResult inverse_kinematics(const RobotModel& model, Arm arm, const ToolTarget& target,
                            const JointVector& seed, KinematicsWorkspace& ws,
                            const IkOptions& options) {
  if (!target.position.allFinite()) {
    throw_input_error("inverse_kinematics", "target.position", "", "is not finite");
  }
  if (target.constrain_axis && !(std::abs(target.axis.norm() - 1.0) < 1e-6)) {
    throw_input_error("inverse_kinematics", "target.axis", std::to_string(target.axis.norm()),
                      "is not a unit vector");
  }
  if (!seed.allFinite()) throw_input_error("inverse_kinematics", "seed", "", "is not finite");
  if (!(options.damping > 0) || !std::isfinite(options.damping))
    throw_input_error("inverse_kinematics", "damping", std::to_string(options.damping),
                      "is not positive");
  const ArmModel& a = model.arm(arm);
  const auto error = [](const IkResult& r) { return r.position_error + 10.0 * r.axis_error; };
  IkResult best;
  int iterations = 0;
  bool ws_at_best = false;  // solve_from leaves the workspace at its answer
  IkOptions later = options;
  later.seed_in_workspace = false;
  later.damping = IkOptions{}.damping;
  int attempts = 0;
  for (int attempt = 0; attempt <= options.restarts + 1; ++attempt) {
    if (attempt == 1 && !options.from_home) continue;
    ++attempts;
    JointVector start = seed;
    const double roll = seed[a.dof - 1];
    if (attempt == 1) {
      start = a.home;
      start[a.dof - 1] = roll;
    } else if (attempt > 1) {
      start = restart_seed(a, attempt - 2, roll);
    }
    IkResult r = solve_from(model, arm, target, start, ws, attempt == 0 ? options : later);
    iterations += r.iterations;
    ws_at_best = attempt == 0 || (r.success && !best.success) || error(r) < error(best);
    if (ws_at_best) best = r;
    best.attempts = attempts;
    if (best.success) break;
  }
  best.iterations = iterations;
  if (best.success && a.redundant()) {
    best = prefer_home(model, arm, target, best, ws, options);
    ws_at_best = false;
  }
  if (!ws_at_best) forward_kinematics(model, arm, best.q, ws);  // leave the workspace at the answer
  return best;
}

void sin_cos(double angle, double& s, double& c) {
  sin_cos_kernel(angle, s, c);
}

bool within_limits(const RobotModel& model, Arm arm, const JointVector& q) {
  const ArmModel& a = model.arm(arm);
  return (q.array() >= a.lower.array()).all() && (q.array() <= a.upper.array()).all();
}

JointVector clamp_to_limits(const RobotModel& model, Arm arm, const JointVector& q) {
  const ArmModel& a = model.arm(arm);
  return q.cwiseMax(a.lower).cwiseMin(a.upper);
}

}  // namespace cogil
