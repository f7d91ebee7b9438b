#include "primitives/reproduction.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace cogil {

void Reproduction::validate(const std::string& where) const {
  if (!(duration > 0) || !std::isfinite(duration))
    throw_input_error(where, "duration", std::to_string(duration), "is not positive");
  if (position.kind != BasisKind::gaussian)
    throw_input_error(where, "position.kind", to_string(position.kind), "is not gaussian");
  position.validate(where, "position");
}

Reproduction learn_reproduction(std::span<const Trajectory> demonstrations,
                                const ReproductionOptions& options) {
  if (demonstrations.empty())
    throw_input_error("learn_reproduction", "demonstrations", "", "are empty");
  Reproduction model;
  model.duration = 0;
  for (std::size_t i = 0; i < demonstrations.size(); ++i) {
    const std::string where = "demonstration " + std::to_string(i);
    demonstrations[i].validate(where);
    if (demonstrations[i].size() < 2)
      throw_input_error(where, "points", std::to_string(demonstrations[i].size()), "< 2");
    model.duration += demonstrations[i].duration() / static_cast<double>(demonstrations.size());
  }
  model.position = gaussian_basis(options.basis_count, 0, model.duration, options.overlap);
  std::vector<double> times;
  std::vector<Vec3> points;
  for (const Trajectory& demo : demonstrations) {
    const double stretch = model.duration / demo.duration();
    for (std::size_t k = 0; k < demo.size(); ++k) {
      times.push_back((demo.times[k] - demo.times[0]) * stretch);
      points.push_back(demo.points[k]);
    }
  }
  fit_lwr(model.position, times, points, {}, options.fit);  // eq 70
  return model;
}

Reproduction learn_reproduction(const Trajectory& demonstration,
                                const ReproductionOptions& options) {
  return learn_reproduction(std::span<const Trajectory>(&demonstration, 1), options);
}

Trajectory reproduce(const Reproduction& model, double dt, const std::optional<Vec3>& start,
                     double gripper) {
  if (!(dt > 0)) throw_input_error("reproduce", "dt", std::to_string(dt), "is not positive");
  const auto steps = static_cast<std::size_t>(std::max(1.0, std::round(model.duration / dt)));
  const Vec3 offset = start ? Vec3(*start - model.position(0.0)) : Vec3::Zero();
  Trajectory out;
  out.reserve(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = model.duration * static_cast<double>(k) / static_cast<double>(steps);
    out.push_back(t, model.position(t) + offset, gripper);
  }
  return out;
}

Json to_json(const Reproduction& model) {
  return {{"type", "reproduction"},
          {"duration", model.duration},
          {"position", to_json(model.position)}};
}

Reproduction parse_reproduction(const JsonField& field) {
  const JsonField type = field.at("type");
  if (type.string() != "reproduction") type.fail("is not \"reproduction\"");
  Reproduction model;
  model.duration = field.at("duration").number();
  model.position = parse_lwr(field.at("position"));
  model.validate(field.file() + (field.path().empty() ? "" : ": " + field.path()));
  return model;
}

}  // namespace cogil
