#include "execution/controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cogil {

PidGains pid_gains(const JointVector& inertia, double bandwidth_hz) {
  const double w = 2 * std::numbers::pi * bandwidth_hz;
  PidGains g;
  g.kd = 3 * w * inertia;
  g.kp = 3 * w * w * inertia;
  g.ki = w * w * w * inertia;
  return g;
}

JointPid::JointPid(const PidGains& gains, const JointVector& torque_limit)
    : gains_(gains), limit_(torque_limit) {}

void JointPid::preload(const JointVector& tau) {
  integral_ = tau.cwiseMax(-limit_).cwiseMin(limit_);
}

JointVector JointPid::update(const JointVector& q_ref, const JointVector& qd_ref,
                             const JointVector& q_measured, const JointVector& qd_measured,
                             double dt) {
  const JointVector e = q_ref - q_measured;
  JointVector tau;
  for (int i = 0; i < kMaxArmDof; ++i) {  // an arm of six: the seventh's gains and limit are 0
    const double pd = gains_.kp[i] * e[i] + gains_.kd[i] * (qd_ref[i] - qd_measured[i]);
    const double next = std::clamp(integral_[i] + gains_.ki[i] * e[i] * dt, -limit_[i], limit_[i]);
    const double raw = pd + next;
    // Integrate only while the output is not pushing further into saturation.
    if (std::abs(raw) < limit_[i] || raw * e[i] < 0) integral_[i] = next;
    tau[i] = std::clamp(pd + integral_[i], -limit_[i], limit_[i]);
  }
  return tau;
}

void JointReference::add(double t, const JointVector& q) {
  if (!times_.empty() && t <= times_.back()) {
    knots_.back() = q;
    return;
  }
  times_.push_back(t);
  knots_.push_back(q);
}

JointVector JointReference::tangent(std::size_t k) const {
  // The ends and both ends of a hold (two equal knots) are at rest.
  if (k == 0 || k + 1 >= knots_.size() || knots_[k] == knots_[k - 1] || knots_[k] == knots_[k + 1])
    return JointVector::Zero();
  return (knots_[k + 1] - knots_[k - 1]) / (times_[k + 1] - times_[k - 1]);
}

void JointReference::evaluate(double t, JointVector& q, JointVector& qd) const {
  if (times_.empty() || t <= times_.front() || times_.size() == 1) {
    q = knots_.empty() ? JointVector::Zero() : knots_.front();
    qd.setZero();
    return;
  }
  if (t >= times_.back()) {
    q = knots_.back();
    qd.setZero();
    return;
  }
  const std::size_t k = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin() - 1;
  const double h = times_[k + 1] - times_[k], s = (t - times_[k]) / h;
  const JointVector m0 = tangent(k) * h, m1 = tangent(k + 1) * h;
  const double s2 = s * s, s3 = s2 * s;
  q = (2 * s3 - 3 * s2 + 1) * knots_[k] + (s3 - 2 * s2 + s) * m0 +
      (-2 * s3 + 3 * s2) * knots_[k + 1] + (s3 - s2) * m1;
  qd = ((6 * s2 - 6 * s) * knots_[k] + (3 * s2 - 4 * s + 1) * m0 +
        (-6 * s2 + 6 * s) * knots_[k + 1] + (3 * s2 - 2 * s) * m1) /
       h;
}

void GripperReference::add(double t, double closure) {
  if (!times_.empty() && t <= times_.back()) {
    closures_.back() = closure;
    return;
  }
  times_.push_back(t);
  closures_.push_back(closure);
}

double GripperReference::at(double t) const {
  if (times_.empty()) return 0;
  const auto after = std::upper_bound(times_.begin(), times_.end(), t);
  if (after == times_.begin()) return closures_.front();
  if (after == times_.end()) return closures_.back();
  const auto k = static_cast<std::size_t>(after - times_.begin());
  const double u = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
  return closures_[k - 1] + u * (closures_[k] - closures_[k - 1]);
}

}  // namespace cogil
