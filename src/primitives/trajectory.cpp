#include "primitives/trajectory.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace cogil {

void Trajectory::reserve(std::size_t n) {
  times.reserve(n);
  points.reserve(n);
  gripper.reserve(n);
}

void Trajectory::push_back(double t, const Vec3& p, double grip) {
  times.push_back(t);
  points.push_back(p);
  gripper.push_back(grip);
}

double Trajectory::duration() const {
  return times.size() < 2 ? 0.0 : times.back() - times.front();
}

double Trajectory::path_length() const {
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

void Trajectory::validate(const std::string& where) const {
  const auto n = std::to_string(points.size());
  if (times.size() != points.size())
    throw_input_error(where, "times", std::to_string(times.size()), "entries, expected " + n);
  if (gripper.size() != points.size())
    throw_input_error(where, "gripper", std::to_string(gripper.size()), "entries, expected " + n);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    if (!std::isfinite(times[i])) throw_input_error(where, "times" + at, "", "is not finite");
    if (i > 0 && times[i] <= times[i - 1])
      throw_input_error(where, "times" + at, std::to_string(times[i]), "is not increasing");
    if (!points[i].allFinite()) throw_input_error(where, "points" + at, "", "is not finite");
    if (!(gripper[i] >= 0 && gripper[i] <= 1))
      throw_input_error(where, "gripper" + at, std::to_string(gripper[i]), "is not in [0, 1]");
  }
}

namespace {
// Index i and weight a with t between times[i] and times[i + 1]; value = (1-a) v[i] + a v[i+1].
std::pair<std::size_t, double> locate(const std::vector<double>& times, double t) {
  if (times.size() < 2 || t <= times.front()) return {0, 0.0};
  if (t >= times.back()) return {times.size() - 2, 1.0};
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const auto i = static_cast<std::size_t>(it - times.begin()) - 1;
  return {i, (t - times[i]) / (times[i + 1] - times[i])};
}
}  // namespace

Vec3 position_at(const Trajectory& trajectory, double t) {
  if (trajectory.size() < 2) return trajectory.empty() ? Vec3::Zero() : trajectory.points[0];
  const auto [i, a] = locate(trajectory.times, t);
  return (1 - a) * trajectory.points[i] + a * trajectory.points[i + 1];
}

double gripper_at(const Trajectory& trajectory, double t) {
  if (trajectory.size() < 2) return trajectory.empty() ? 0.0 : trajectory.gripper[0];
  const auto [i, a] = locate(trajectory.times, t);
  return (1 - a) * trajectory.gripper[i] + a * trajectory.gripper[i + 1];
}

Trajectory trajectory_of(const Demonstration& d) {
  Trajectory t;
  t.reserve(d.samples.size());
  for (const Sample& s : d.samples) t.push_back(s.t - d.samples.front().t, s.hand, s.grip);
  return t;
}

double oscillation_period(const Trajectory& t, int axis) {
  double mean = 0;
  for (const Vec3& p : t.points) mean += p[axis] / double(t.size());
  std::vector<double> ups;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double a = t.points[k - 1][axis] - mean, b = t.points[k][axis] - mean;
    if (a < 0 && b >= 0)
      ups.push_back(t.times[k - 1] + (t.times[k] - t.times[k - 1]) * -a / (b - a));
  }
  return ups.size() < 2 ? 0 : (ups.back() - ups.front()) / double(ups.size() - 1);
}

Trajectory resample_uniform(const Trajectory& trajectory, std::size_t count) {
  if (count < 2) throw_input_error("resample", "count", std::to_string(count), "is below 2");
  if (trajectory.empty()) throw_input_error("resample", "trajectory", "", "is empty");
  Trajectory out;
  out.reserve(count);
  const double t0 = trajectory.times.front();
  const double span = trajectory.duration();
  for (std::size_t k = 0; k < count; ++k) {
    const double t = t0 + span * static_cast<double>(k) / static_cast<double>(count - 1);
    out.push_back(t, position_at(trajectory, t), gripper_at(trajectory, t));
  }
  return out;
}

Trajectory resample_dt(const Trajectory& trajectory, double dt) {
  if (!(dt > 0)) throw_input_error("resample", "dt", std::to_string(dt), "is not positive");
  const auto intervals =
      static_cast<std::size_t>(std::max(1.0, std::round(trajectory.duration() / dt)));
  return resample_uniform(trajectory, intervals + 1);
}

std::vector<Vec3> differentiate(const std::vector<Vec3>& values, double dt, bool periodic) {
  const std::size_t n = values.size();
  std::vector<Vec3> out(n, Vec3::Zero());
  if (n < 3) {
    if (n == 2 && !periodic) out[0] = out[1] = (values[1] - values[0]) / dt;
    return out;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) out[i] = (values[i + 1] - values[i - 1]) / (2 * dt);
  if (periodic) {
    out[0] = (values[1] - values[n - 1]) / (2 * dt);
    out[n - 1] = (values[0] - values[n - 2]) / (2 * dt);
  } else {
    out[0] = (-3 * values[0] + 4 * values[1] - values[2]) / (2 * dt);
    out[n - 1] = (3 * values[n - 1] - 4 * values[n - 2] + values[n - 3]) / (2 * dt);
  }
  return out;
}

Json to_json(const Trajectory& trajectory) {
  Json points = Json::array();
  for (const Vec3& p : trajectory.points) points.push_back({p.x(), p.y(), p.z()});
  return {{"times", trajectory.times}, {"points", points}, {"gripper", trajectory.gripper}};
}

Trajectory parse_trajectory(const JsonField& field) {
  Trajectory out;
  const JsonField times = field.at("times");
  const JsonField points = field.at("points");
  const JsonField gripper = field.at("gripper");
  for (std::size_t i = 0; i < times.size(); ++i) out.times.push_back(times.at(i).number());
  for (std::size_t i = 0; i < points.size(); ++i) out.points.push_back(points.at(i).vec3());
  for (std::size_t i = 0; i < gripper.size(); ++i) out.gripper.push_back(gripper.at(i).number());
  out.validate(field.file() + (field.path().empty() ? "" : ": " + field.path()));
  return out;
}

}  // namespace cogil
