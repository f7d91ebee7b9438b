#include "primitives/potential_field.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace cogil {

BoxObstacle box_obstacle(const Box& box) {
  return {box.centre(), box.size};
}

double surface_distance(const BoxObstacle& box, const Vec3& p, Vec3* normal) {
  const Vec3 half = box.size / 2;
  const Vec3 q = p - box.centre;
  const Vec3 outside = (q.cwiseAbs() - half).cwiseMax(0.0);
  const double out = outside.norm();
  if (out > 0) {
    if (normal) *normal = outside.cwiseProduct(q.cwiseSign()) / out;
    return out;
  }
  // Inside: the nearest face.
  Eigen::Index axis;
  const double depth = (half - q.cwiseAbs()).minCoeff(&axis);
  if (normal) *normal = Vec3::Unit(axis) * (q[axis] < 0 ? -1.0 : 1.0);
  return -depth;
}

bool segment_hits(const BoxObstacle& box, double margin, const Vec3& a, const Vec3& b) {
  const Vec3 lo = box.centre - box.size / 2 - Vec3::Constant(margin);
  const Vec3 hi = box.centre + box.size / 2 + Vec3::Constant(margin);
  double t0 = 0, t1 = 1;
  const Vec3 d = b - a;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d[i], tb = (hi[i] - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

void ImpedanceField::validate(const std::string& where) const {
  const auto positive = [&](const char* name, double v) {
    if (!(v > 0) || !std::isfinite(v))
      throw_input_error(where, name, std::to_string(v), "is not positive");
  };
  positive("area", area);
  positive("min_distance", min_distance);
  positive("max_shift", max_shift);
  positive("gamma", gamma);
  if (!(clearance >= 0 && clearance < area))
    throw_input_error(where, "clearance", std::to_string(clearance), "is not in [0, area)");
  if (!(lookahead >= 0) || !std::isfinite(lookahead))
    throw_input_error(where, "lookahead", std::to_string(lookahead), "is negative");
  if (!(alpha >= 0) || !(beta >= 0)) throw_input_error(where, "alpha/beta", "", "are negative");
}

namespace {
// The part of v across the unit normal n, normalised; zero when it is below `fraction` of |v|.
Vec3 across(const Vec3& v, const Vec3& n, double fraction) {
  const Vec3 t = v - v.dot(n) * n;
  const double norm = t.norm();
  return norm > fraction * v.norm() && norm > 1e-9 ? Vec3(t / norm) : Vec3::Zero();
}
}  // namespace

Vec3 goal_impedance(const ImpedanceField& field, std::span<const BoxObstacle> obstacles,
                    const Vec3& y, const Vec3& velocity, const Vec3& goal) {
  Vec3 shift = Vec3::Zero();
  const double pull = (goal - y).norm();
  for (const BoxObstacle& box : obstacles) {
    Vec3 n;
    double distance = surface_distance(box, y, &n);
    // Where the hand will be `lookahead` seconds on: the spring needs that long to respond.
    const Vec3 ahead = y + field.lookahead * velocity;
    if (segment_hits(box, 0, y, ahead)) distance = std::min(distance, 0.0);
    distance = std::min(
        {distance, surface_distance(box, 0.5 * (y + ahead)), surface_distance(box, ahead)});
    if (distance >= field.area) continue;  // eq B.20
    // Eq B.21; a goal close to the box must stay reachable, so the margin never exceeds half its
    // distance from the box.
    const double margin =
        std::min(field.clearance, 0.5 * std::max(0.0, surface_distance(box, goal)));
    if (!segment_hits(box, margin, y, goal)) continue;
    Vec3 t = across(velocity, n, 0.02);
    if (t.isZero()) t = across(goal - y, n, 1e-6);
    if (t.isZero()) t = across(Vec3::UnitZ(), n, 1e-6);
    if (t.isZero()) t = across(Vec3::UnitX(), n, 1e-6);
    const double d = std::max(distance, field.min_distance);
    const double strength = 1.0 / (d * d) - 1.0 / (field.area * field.area);
    shift += field.gamma * strength * pull * (field.alpha * n + field.beta * t);  // eqs B.22-B.25
  }
  const double norm = shift.norm(), cap = field.max_shift * pull;
  return norm > cap ? Vec3(shift * (cap / norm)) : shift;
}

Trajectory rollout_avoiding(const Dmp& dmp, const RolloutSpec& spec,
                            std::span<const BoxObstacle> obstacles, const ImpedanceField& field) {
  field.validate("impedance field");
  const double duration = spec.duration > 0 ? spec.duration : 2 * spec.tau;
  DmpIntegrator integrator(dmp, spec.start, spec.goal, spec.tau, spec.dt);  // throws on a bad dt
  const std::size_t steps = rollout_steps(duration, spec.dt);
  Trajectory out;
  out.reserve(steps + 1);
  out.push_back(0, spec.start, spec.gripper);
  for (std::size_t k = 0; k < steps; ++k) {
    const Vec3 y = integrator.position();
    const Vec3 g_temp =  // eq 73
        spec.goal + goal_impedance(field, obstacles, y, integrator.velocity(), spec.goal);
    integrator.step(g_temp);
    out.push_back(integrator.time(), integrator.position(), spec.gripper);
  }
  return out;
}

Trajectory potential_field(const RolloutSpec& spec, std::span<const BoxObstacle> obstacles,
                           const ImpedanceField& field, const SpringDamper& gains) {
  const Dmp spring = attractor(gains, spec.tau);
  return rollout_avoiding(spring, spec, obstacles, field);
}

Json to_json(const ImpedanceField& field) {
  return {{"area", field.area},           {"clearance", field.clearance},
          {"alpha", field.alpha},         {"beta", field.beta},
          {"gamma", field.gamma},         {"min_distance", field.min_distance},
          {"max_shift", field.max_shift}, {"lookahead", field.lookahead}};
}

ImpedanceField parse_impedance_field(const JsonField& json) {
  ImpedanceField field;
  field.area = json.at("area").number();
  field.clearance = json.at("clearance").number();
  field.alpha = json.at("alpha").number();
  field.beta = json.at("beta").number();
  field.gamma = json.at("gamma").number();
  field.min_distance = json.at("min_distance").number();
  field.max_shift = json.at("max_shift").number();
  field.lookahead = json.at("lookahead").number();
  field.validate(json.file() + (json.path().empty() ? "" : ": " + json.path()));
  return field;
}

}  // namespace cogil
