#include "rehearsal/arms.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cogil {
namespace {

// The distance between segments p0-p1 and q0-q1: minimise |p(s) - q(t)| over the unit square,
// clamping s, then t, then s again (the minimum of a convex quadratic on a box).
double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = u.dot(u), b = u.dot(v), c = v.dot(v), d = u.dot(w), e = v.dot(w);
  const double denominator = a * c - b * b;
  double s = 0, t = 0;
  if (a <= 1e-12 && c <= 1e-12) return w.norm();
  if (a <= 1e-12) {
    t = std::clamp(e / c, 0.0, 1.0);
  } else if (c <= 1e-12) {
    s = std::clamp(-d / a, 0.0, 1.0);
  } else {
    s = denominator > 1e-12 ? std::clamp((b * e - c * d) / denominator, 0.0, 1.0) : 0.0;
    t = (b * s + e) / c;
    if (t < 0) {
      t = 0;
      s = std::clamp(-d / a, 0.0, 1.0);
    } else if (t > 1) {
      t = 1;
      s = std::clamp((b - d) / a, 0.0, 1.0);
    }
  }
  return (w + u * s - v * t).norm();
}

JointVector at(const TimedJointPath& path, double t) {
  const auto& ts = path.times;
  if (t <= ts.front()) return path.q.front();
  if (t >= ts.back()) return path.q.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) -
                                                 ts.begin());  // ts[k-1] <= t < ts[k]
  const double span = ts[k] - ts[k - 1];
  const double f = span > 0 ? (t - ts[k - 1]) / span : 1.0;
  return path.q[k - 1] + (path.q[k] - path.q[k - 1]) * f;
}

}  // namespace

namespace {

template <class Joints>
ArmCapsules capsules(const ArmModel& a, const Joints& p, const Vec3& tool) {
  ArmCapsules out;
  for (const ArmLink& l : a.links) {
    const Vec3& from = p[l.from];
    const Vec3 to = l.to == a.dof ? hand_capsule_end(from, tool, l.radius) : p[l.to];
    out.push_back({l.name.c_str(), from, to, l.radius});
  }
  return out;
}

}  // namespace

ArmCapsules link_capsules(const ArmModel& a, const KinematicsWorkspace& ws) {
  return capsules(a, ws.joint_positions, ws.tool_position);
}

ArmCapsules link_capsules(const ArmModel& a, const ArmPoints& points) {
  return capsules(a, points, points[a.dof]);
}

double capsule_gap(const LinkCapsule& x, const LinkCapsule& y) {
  return segment_distance(x.a, x.b, y.a, y.b) - x.radius - y.radius;
}

ArmPoints arm_points(const KinematicsWorkspace& ws, int dof) {
  ArmPoints points;
  for (int i = 0; i < dof; ++i) points[i] = ws.joint_positions[i];
  points[dof] = ws.tool_position;
  return points;
}

double largest_motion(const ArmPoints& from, const ArmPoints& to, int dof) {
  // One square root: a correctly rounded sqrt is monotonic, so this is the largest of the norms.
  double most = (to[dof] - from[dof]).squaredNorm();
  for (int i = 0; i < dof; ++i) most = std::max(most, (to[i] - from[i]).squaredNorm());
  return std::sqrt(most);
}

double largest_motion(const RobotModel& model, Arm arm, const JointVector& q0,
                      const JointVector& q1, KinematicsWorkspace& ws) {
  const int dof = model.arm(arm).dof;
  forward_kinematics(model, arm, q0, ws);
  const ArmPoints before = arm_points(ws, dof);
  forward_kinematics(model, arm, q1, ws);
  return largest_motion(before, arm_points(ws, dof), dof);
}

std::vector<double> via_point_times(const std::vector<BehaviorMotion>& motion, double settle_time) {
  std::vector<double> times;
  double t0 = 0;
  for (const BehaviorMotion& m : motion) {
    const Trajectory& tr = m.trajectory;
    for (double t : tr.times) times.push_back(t0 + t - tr.times.front());
    if (!tr.empty()) t0 += tr.duration() + settle_time;
  }
  return times;
}

ArmsRehearsal rehearse_arms(const RobotModel& model, const TimedJointPath& right,
                            const TimedJointPath& left, const RehearsalOptions& options) {
  ArmsRehearsal out;
  out.clearance = std::numeric_limits<double>::infinity();
  if (right.q.empty() || left.q.empty() || right.q.size() != right.times.size() ||
      left.q.size() != left.times.size())
    return out;
  std::vector<double> times = right.times;
  times.insert(times.end(), left.times.begin(), left.times.end());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  KinematicsWorkspace ws;
  const ArmModel& ra = model.arm(Arm::right);
  const ArmModel& la = model.arm(Arm::left);
  // An arm that holds one pose (waiting at home) is turned into capsules once.
  auto capsules_at = [&](Arm arm, const TimedJointPath& path, double t) {
    forward_kinematics(model, arm, at(path, t), ws);
    return link_capsules(arm == Arm::right ? ra : la, ws);
  };
  const bool right_still = right.q.size() == 1, left_still = left.q.size() == 1;
  const ArmCapsules right_held = capsules_at(Arm::right, right, 0);
  const ArmCapsules left_held = capsules_at(Arm::left, left, 0);
  auto check = [&](double t) {
    const ArmCapsules r = right_still ? right_held : capsules_at(Arm::right, right, t);
    const ArmCapsules l = left_still ? left_held : capsules_at(Arm::left, left, t);
    for (const LinkCapsule& x : r)
      for (const LinkCapsule& y : l) {
        const double gap = capsule_gap(x, y);
        out.clearance = std::min(out.clearance, gap);
        if (gap < options.arm_margin && out.ok) {
          out.ok = false;
          out.time = t;
          out.right_link = x.link;
          out.left_link = y.link;
        }
      }
    return out.ok;
  };
  auto moves = [&](Arm arm, const TimedJointPath& path, bool still, double t0, double t1) {
    return still ? 0.0 : largest_motion(model, arm, at(path, t0), at(path, t1), ws);
  };
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (k == 0) {
      if (!check(times[0])) return out;
      continue;
    }
    const double t0 = times[k - 1], t1 = times[k];
    const double most = std::max(moves(Arm::right, right, right_still, t0, t1),
                                 moves(Arm::left, left, left_still, t0, t1));
    const int steps = std::max(1, static_cast<int>(std::ceil(most / options.swept_step)));
    for (int s = 1; s <= steps; ++s)
      if (!check(t0 + (t1 - t0) * s / steps)) return out;
  }
  return out;
}

}  // namespace cogil
