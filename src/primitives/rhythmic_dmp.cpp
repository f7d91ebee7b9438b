#include "primitives/rhythmic_dmp.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/files.h"

namespace cogil {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
}

void RhythmicDmp::validate(const std::string& where) const {
  gains.validate(where);
  if (!(period > 0) || !std::isfinite(period))
    throw_input_error(where, "period", std::to_string(period), "is not positive");
  if (!anchor.allFinite() || !start_offset.allFinite() || !start_z.allFinite())
    throw_input_error(where, "anchor/start_offset/start_z", "", "are not all finite");
  if (forcing.kind != BasisKind::von_mises)
    throw_input_error(where, "forcing.kind", to_string(forcing.kind), "is not von_mises");
  forcing.validate(where, "forcing");
}

RhythmicDmp learn_rhythmic_dmp(const Trajectory& one_cycle, const RhythmicOptions& options) {
  one_cycle.validate("cycle");
  if (one_cycle.size() < 4)
    throw_input_error("cycle", "points", std::to_string(one_cycle.size()), "are fewer than 4");
  RhythmicDmp dmp;
  dmp.gains = options.gains;
  dmp.period = one_cycle.duration();
  dmp.forcing = von_mises_basis(options.basis_count, options.overlap);
  dmp.validate("learn_rhythmic_dmp");

  // n samples over [0, period): the resampled last point repeats the first and is dropped.
  const std::size_t n = std::max<std::size_t>(one_cycle.size(), 100);
  Trajectory uniform = resample_uniform(one_cycle, n + 1);
  uniform.points.pop_back();
  const double dt = dmp.period / static_cast<double>(n);
  const double tau = dmp.period / kTwoPi;
  for (const Vec3& p : uniform.points) dmp.anchor += p / static_cast<double>(n);
  const std::vector<Vec3> yd = differentiate(uniform.points, dt, true);
  const std::vector<Vec3> ydd = differentiate(yd, dt, true);
  std::vector<double> phases(n);
  std::vector<Vec3> targets(n);
  const double ab = dmp.gains.alpha_z * dmp.gains.beta_z;
  for (std::size_t k = 0; k < n; ++k) {
    phases[k] = kTwoPi * static_cast<double>(k) / static_cast<double>(n);
    // Eq 19 solved for f with z = tau y'.
    targets[k] = tau * tau * ydd[k] - ab * (dmp.anchor - uniform.points[k]) +
                 dmp.gains.alpha_z * tau * yd[k];
  }
  fit_lwr(dmp.forcing, phases, targets, {}, options.fit);
  dmp.start_offset = uniform.points[0] - dmp.anchor;
  dmp.start_z = tau * yd[0];
  return dmp;
}

RhythmicSpec demonstrated_spec(const RhythmicDmp& dmp) {
  RhythmicSpec spec;
  spec.anchor = dmp.anchor;
  spec.period = dmp.period;
  return spec;
}

Trajectory rollout(const RhythmicDmp& dmp, const RhythmicSpec& spec) {
  if (!(spec.period > 0))
    throw_input_error("rhythmic rollout", "period", std::to_string(spec.period), "is not positive");
  const double tau = spec.period / kTwoPi;
  const ExactStep exact(dmp.gains, tau, spec.dt);
  const double duration = spec.duration > 0 ? spec.duration : spec.period;
  const std::size_t steps = rollout_steps(duration, spec.dt);
  const double r = spec.amplitude;
  // dy/dphi is independent of tau, so the limit cycle in phi is the demonstrated one times r.
  SpringState state;
  state.row(0) = (spec.anchor + r * dmp.start_offset).transpose();
  state.row(1) = (r * dmp.start_z).transpose();
  const LwrEvaluator evaluator(dmp.forcing);
  auto forcing = [&](double t) { return Vec3(r * evaluator(t / tau)); };  // mod 2 pi: implicit
  Vec3 f[4] = {forcing(-spec.dt), forcing(0), forcing(spec.dt), forcing(2 * spec.dt)};
  Trajectory out;
  out.reserve(steps + 1);
  out.push_back(0, state.row(0).transpose(), spec.gripper);
  for (std::size_t k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) * spec.dt;
    exact.advance(state, spec.anchor, f[0], f[1], f[2], f[3]);
    f[0] = f[1];
    f[1] = f[2];
    f[2] = f[3];
    f[3] = forcing(t + 2 * spec.dt);
    out.push_back(t, state.row(0).transpose(), spec.gripper);
  }
  return out;
}

Json to_json(const RhythmicDmp& dmp) {
  return {{"type", "rhythmic_dmp"},
          {"gains", to_json(dmp.gains)},
          {"period", dmp.period},
          {"anchor", to_json(dmp.anchor)},
          {"start_offset", to_json(dmp.start_offset)},
          {"start_z", to_json(dmp.start_z)},
          {"forcing", to_json(dmp.forcing)}};
}

RhythmicDmp parse_rhythmic_dmp(const JsonField& field) {
  const JsonField type = field.at("type");
  if (type.string() != "rhythmic_dmp") type.fail("is not \"rhythmic_dmp\"");
  RhythmicDmp dmp;
  dmp.gains = parse_spring_damper(field.at("gains"));
  dmp.period = field.at("period").number();
  dmp.anchor = field.at("anchor").vec3();
  dmp.start_offset = field.at("start_offset").vec3();
  dmp.start_z = field.at("start_z").vec3();
  dmp.forcing = parse_lwr(field.at("forcing"));
  dmp.validate(field.file() + (field.path().empty() ? "" : ": " + field.path()));
  return dmp;
}

}  // namespace cogil
