// primitives: "generate the same trajectories" (Table 5, internal 2): position as an RFWR/LWR
// model of time (eqs 68-70).
#pragma once

#include <optional>
#include <span>

#include "primitives/lwr.h"
#include "primitives/trajectory.h"

namespace cogil {

struct Reproduction {
  Lwr position;           // eq 68 with t as the query point, t in [0, duration]
  double duration = 1.0;  // s

  void validate(const std::string& where) const;
};

struct ReproductionOptions {
  int basis_count = 30;
  double overlap = 0.5;
  LwrFit fit{LwrFit::Solver::batch, true};  // local slopes: exact up to the ends of the motion
};

// Several demonstrations are stacked in normalised time (each stretched to the mean duration).
Reproduction learn_reproduction(std::span<const Trajectory> demonstrations,
                                const ReproductionOptions& options = {});
Reproduction learn_reproduction(const Trajectory& demonstration,
                                const ReproductionOptions& options = {});

// Samples the model every dt; with `start`, translated so that it begins there.
Trajectory reproduce(const Reproduction& model, double dt = 0.01,
                     const std::optional<Vec3>& start = std::nullopt, double gripper = 0.0);

Json to_json(const Reproduction& model);
Reproduction parse_reproduction(const JsonField& field);

}  // namespace cogil
