#include "primitives/dmp.h"

#include <algorithm>
#include <array>

#include "core/error.h"
#include "core/files.h"

namespace cogil {

Vec3 Dmp::spatial_scale(const Vec3& start_now, const Vec3& goal_now) const {
  Vec3 k = Vec3::Ones();
  for (int i = 0; i < 3; ++i)
    if (amplitude[i] != 0) k[i] = (goal_now[i] - start_now[i]) / amplitude[i];
  return k;
}

void Dmp::validate(const std::string& where) const {
  gains.validate(where);
  if (!(alpha_x > 0) || !std::isfinite(alpha_x))
    throw_input_error(where, "alpha_x", std::to_string(alpha_x), "is not positive");
  if (!(tau > 0) || !std::isfinite(tau))
    throw_input_error(where, "tau", std::to_string(tau), "is not positive");
  if (!start.allFinite() || !goal.allFinite() || !amplitude.allFinite())
    throw_input_error(where, "start/goal/amplitude", "", "are not all finite");
  if (forcing.kind != BasisKind::gaussian)
    throw_input_error(where, "forcing.kind", to_string(forcing.kind), "is not gaussian");
  forcing.validate(where, "forcing");
}

Dmp attractor(const SpringDamper& gains, double tau) {
  Dmp dmp;
  dmp.gains = gains;
  dmp.tau = tau;
  dmp.forcing = basis_with_centers(BasisKind::gaussian, Eigen::VectorXd(0));
  dmp.validate("attractor");
  return dmp;
}

Dmp learn_dmp(const Trajectory& demonstration, const DmpOptions& options) {
  return learn_dmp(std::span<const Trajectory>(&demonstration, 1), options);
}

Dmp learn_dmp(std::span<const Trajectory> demonstrations, const DmpOptions& options) {
  if (demonstrations.empty()) throw_input_error("learn_dmp", "demonstrations", "", "are empty");
  if (options.basis_count < 1)
    throw_input_error("learn_dmp", "basis_count", std::to_string(options.basis_count),
                      "is below 1");
  if (!(options.rest >= 0) || !(options.min_amplitude >= 0))
    throw_input_error("learn_dmp", "rest/min_amplitude", "", "are negative");
  Dmp dmp;
  dmp.gains = options.gains;
  dmp.alpha_x = options.alpha_x;
  dmp.tau = 0;
  Vec3 sign_min = Vec3::Constant(1e300), sign_max = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < demonstrations.size(); ++i) {
    const Trajectory& demo = demonstrations[i];
    const std::string where = "demonstration " + std::to_string(i);
    demo.validate(where);
    if (demo.size() < 3) throw_input_error(where, "points", std::to_string(demo.size()), "< 3");
    const Vec3 amp = demo.points.back() - demo.points.front();
    dmp.tau += demo.duration();
    dmp.start += demo.points.front();
    dmp.goal += demo.points.back();
    sign_min = sign_min.cwiseMin(amp);
    sign_max = sign_max.cwiseMax(amp);
  }
  const double count = static_cast<double>(demonstrations.size());
  dmp.tau /= count;
  dmp.start /= count;
  dmp.goal /= count;
  // A per axis; 0 where some demonstration barely moves or the demonstrations disagree in sign.
  dmp.amplitude = dmp.goal - dmp.start;
  for (int d = 0; d < 3; ++d)
    if (sign_min[d] < options.min_amplitude && sign_max[d] > -options.min_amplitude)
      dmp.amplitude[d] = 0;

  dmp.forcing = gaussian_basis(options.basis_count, 0, 1, options.overlap);  // eq 69 over u
  dmp.validate("learn_dmp");

  std::vector<double> us;
  std::vector<Vec3> targets, scales;
  const double ab = dmp.gains.alpha_z * dmp.gains.beta_z;
  for (const Trajectory& demo : demonstrations) {
    const Trajectory uniform = resample_uniform(demo, std::max<std::size_t>(demo.size(), 50));
    const double tau = demo.duration();
    const double dt = tau / static_cast<double>(uniform.size() - 1);
    const std::vector<Vec3> yd = differentiate(uniform.points, dt);
    const std::vector<Vec3> ydd = differentiate(yd, dt);
    const Vec3 goal = demo.points.back();
    const Vec3 k = dmp.spatial_scale(demo.points.front(), goal);
    for (std::size_t n = 0; n < uniform.size(); ++n) {
      const double u = (uniform.times[n] - uniform.times[0]) / tau;
      const double x = dmp.phase(u, 1.0);
      // Eq 71 solved for f with z = tau y'.
      const Vec3 f =
          tau * tau * ydd[n] - ab * (goal - uniform.points[n]) + dmp.gains.alpha_z * tau * yd[n];
      us.push_back(u);
      targets.push_back(f);
      scales.push_back(x * k);
    }
    // The demonstration ends at rest at g; continuing that rest teaches F to vanish past the end,
    // where it would otherwise be extrapolated and pull the arm off the goal it has reached.
    const auto rest = static_cast<std::size_t>(std::round(options.rest * (uniform.size() - 1)));
    for (std::size_t n = 1; n <= rest; ++n) {
      const double u = 1 + static_cast<double>(n) * dt / tau;
      const double x = dmp.phase(u, 1.0);
      us.push_back(u);
      targets.push_back(Vec3::Zero());
      scales.push_back(x * k);
    }
  }
  fit_lwr(dmp.forcing, us, targets, scales, options.fit);
  return dmp;
}

RolloutSpec demonstrated_spec(const Dmp& dmp) {
  RolloutSpec spec;
  spec.start = dmp.start;
  spec.goal = dmp.goal;
  spec.tau = dmp.tau;
  return spec;
}

DmpIntegrator::DmpIntegrator(const Dmp& dmp, const Vec3& start, const Vec3& goal, double tau,
                             double dt)
    : DmpIntegrator(dmp, start, goal, dmp.spatial_scale(start, goal), tau, dt) {}

DmpIntegrator::DmpIntegrator(const Dmp& dmp, const Vec3& start, const Vec3& goal, const Vec3& scale,
                             double tau, double dt)
    : evaluator_(dmp.forcing),
      exact_(ExactStep::cached(dmp.gains, tau, dt)),
      goal_(goal),
      scale_(scale),
      tau_(tau) {
  state_.row(0) = start.transpose();
  state_.row(1).setZero();
  decay_ = std::exp(-dmp.alpha_x * dt / tau);
  for (int i = 0; i < 4; ++i)  // f before t = 0 continues the same formula
    f_[i] = forcing((i - 1) * dt, std::exp(-dmp.alpha_x * (i - 1) * dt / tau));
  walk_ = LwrWalk(evaluator_, 3 * dt / tau, dt / tau);
  goal_at_origin_ = goal.isZero(0);
}

Vec3 DmpIntegrator::forcing(double t, double x) const {
  return x * scale_.cwiseProduct(evaluator_(t / tau_));
}

void DmpIntegrator::step() {
  if (!goal_at_origin_) return step(goal_);
  exact_.advance_to_origin(state_, f_[0], f_[1], f_[2], f_[3]);
  next_forcing();
}

void DmpIntegrator::step(const Vec3& goal_now) {
  exact_.advance(state_, goal_now, f_[0], f_[1], f_[2], f_[3]);
  next_forcing();
}

void DmpIntegrator::next_forcing() {
  const double dt = exact_.dt();
  t_ += dt;
  x_ *= decay_;  // the canonical system, solved exactly
  f_[0] = f_[1];
  f_[1] = f_[2];
  f_[2] = f_[3];
  f_[3] = (x_ * decay_ * decay_) * scale_.cwiseProduct(walk_.next(evaluator_));
}

namespace {

// a_n and c_n of rollout()'s superposition, with the times of the steps.
// The times are kept too: copied, they cost a fifth of summing them again (a chain of 100 adds).
struct Response {
  std::vector<double> times, free;  // t_n, a_n
  std::vector<Vec3> forced;         // c_n
};

// a_n and t_n for n = 1..steps, handed to at(n, t_n, a_n).
template <class At>
void walk_free(const Dmp& dmp, double tau, double dt, std::size_t steps, At&& at) {
  const ExactStep& exact = ExactStep::cached(dmp.gains, tau, dt);  // throws on a bad tau or dt
  Eigen::Vector2d offset(1, 0);
  double t = 0;
  for (std::size_t n = 1; n <= steps; ++n) {
    offset = exact.advance_free(offset);
    at(n, t += dt, offset[0]);  // t as DmpIntegrator::time() counts
  }
}

void respond(const Dmp& dmp, double tau, double dt, std::size_t steps, Response& r) {
  r.times.resize(steps + 1);
  r.free.resize(steps + 1);
  r.times[0] = 0;
  r.free[0] = 1;
  walk_free(dmp, tau, dt, steps, [&](std::size_t n, double t, double a) {
    r.times[n] = t;
    r.free[n] = a;
  });
  r.forced.resize(steps + 1);
  DmpIntegrator forced(dmp, Vec3::Zero(), Vec3::Zero(), Vec3::Ones(), tau, dt);
  r.forced[0].setZero();
  for (std::size_t n = 1; n <= steps; ++n) {
    forced.step();
    r.forced[n] = forced.position();
  }
}

bool same_values(const auto& a, const auto& b) {
  return a.size() == b.size() && std::equal(a.data(), a.data() + a.size(), b.data());
}

// The weights first: DMPs of one basis (every behavior's) differ there, and a miss ends sooner.
bool same_forcing(const Lwr& a, const Lwr& b) {
  return a.kind == b.kind && same_values(a.offsets, b.offsets) &&
         same_values(a.centers, b.centers) && same_values(a.widths, b.widths) &&
         same_values(a.slopes, b.slopes);
}

// About 160 KB an entry at the cap, so at most 1.3 MB a thread; a longer rollout is not kept.
constexpr std::size_t kMaxKeptSteps = 4096;

// The responses kept for this DMP and spec, computed and kept (replacing the oldest of eight) if
// none are. The reference holds until the next call on this thread.
const Response& kept_response(const Dmp& dmp, double tau, double dt, std::size_t steps) {
  struct Entry {
    SpringDamper gains;
    double alpha_x = 0, tau = 0, dt = 0;  // dt 0: unused
    std::size_t steps = 0;
    Lwr forcing;
    Response response;
  };
  constexpr int kSize = 8;
  thread_local std::array<Entry, kSize> entries;
  thread_local int next = 0;
  for (const Entry& e : entries)
    if (e.dt == dt && e.tau == tau && e.steps == steps && e.alpha_x == dmp.alpha_x &&
        e.gains.alpha_z == dmp.gains.alpha_z && e.gains.beta_z == dmp.gains.beta_z && dt > 0 &&
        same_forcing(e.forcing, dmp.forcing))
      return e.response;
  Entry& slot = entries[next];
  slot.dt = 0;  // unused until every field is filled: respond() or a copy may throw
  respond(dmp, tau, dt, steps, slot.response);
  slot.gains = dmp.gains;
  slot.alpha_x = dmp.alpha_x;
  slot.tau = tau;
  slot.steps = steps;
  slot.forcing = dmp.forcing;
  slot.dt = dt;
  next = (next + 1) % kSize;
  return slot.response;
}

}  // namespace

Trajectory rollout(const Dmp& dmp, const RolloutSpec& spec) {
  if (!(spec.dt > 0)) throw_input_error("dmp", "dt", std::to_string(spec.dt), "is not positive");
  const double duration = spec.duration > 0 ? spec.duration : spec.tau;
  const std::size_t steps = rollout_steps(duration, spec.dt);
  Trajectory out;  // written in place: a push_back's capacity checks cost a tenth of a rollout
  out.times.resize(steps + 1);
  out.points.resize(steps + 1);
  out.gripper.assign(steps + 1, spec.gripper);
  const Vec3 offset = spec.start - spec.goal;
  out.times[0] = 0;
  out.points[0] = spec.start;
  // An attractor is a_n alone, not kept: its tau changes with every reach's length.
  if (dmp.forcing.size() == 0) {
    walk_free(dmp, spec.tau, spec.dt, steps, [&](std::size_t n, double t, double a) {
      out.times[n] = t;
      out.points[n] = spec.goal + a * offset;
    });
    return out;
  }
  Response unkept;
  const bool keep = steps <= kMaxKeptSteps;
  if (!keep) respond(dmp, spec.tau, spec.dt, steps, unkept);
  const Response& r = keep ? kept_response(dmp, spec.tau, spec.dt, steps) : unkept;
  std::copy(r.times.begin(), r.times.end(), out.times.begin());
  const Vec3 k = dmp.spatial_scale(spec.start, spec.goal);
  for (std::size_t n = 1; n <= steps; ++n)
    out.points[n] = spec.goal + r.free[n] * offset + k.cwiseProduct(r.forced[n]);
  return out;
}

Json to_json(const Dmp& dmp) {
  return {{"type", "dmp"},
          {"gains", to_json(dmp.gains)},
          {"alpha_x", dmp.alpha_x},
          {"tau", dmp.tau},
          {"start", to_json(dmp.start)},
          {"goal", to_json(dmp.goal)},
          {"amplitude", to_json(dmp.amplitude)},
          {"forcing", to_json(dmp.forcing)}};
}

Dmp parse_dmp(const JsonField& field) {
  const JsonField type = field.at("type");
  if (type.string() != "dmp") type.fail("is not \"dmp\"");
  Dmp dmp;
  dmp.gains = parse_spring_damper(field.at("gains"));
  dmp.alpha_x = field.at("alpha_x").number();
  dmp.tau = field.at("tau").number();
  dmp.start = field.at("start").vec3();
  dmp.goal = field.at("goal").vec3();
  dmp.amplitude = field.at("amplitude").vec3();
  dmp.forcing = parse_lwr(field.at("forcing"));
  dmp.validate(field.file() + (field.path().empty() ? "" : ": " + field.path()));
  return dmp;
}

}  // namespace cogil
