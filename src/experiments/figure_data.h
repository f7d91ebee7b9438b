// experiments: the data the figures of tools/figures/ are drawn from (Figs 53-56, 63-64, 73), as
// an ExperimentReport's figure_data. Internal to the experiments module.
#pragma once

#include <string>
#include <vector>

#include "experiments/printed.h"
#include "experiments/table.h"
#include "learning/features.h"
#include "primitives/trajectory.h"
#include "teaching/teach.h"

namespace cogil::experiment {

// `key`, then t, x, y, z.
std::vector<std::string> path_columns(std::vector<std::string> key);
// A row per point of `path`: `key`, then its time plus `t0`, and its position.
void add_path(Table& table, const std::vector<Cell>& key, const Trajectory& path, double t0 = 0);

// Figs 53-56 (a figure per set, 2x2 panels): the demonstrations (a row each: the hand's start,
// the target at its start and end, its size), their hand paths (a row per sample), and the
// generalization scores (a row per feature of Table 1, beside Tables 25-26's).
class GeneralizationFigures {
 public:
  GeneralizationFigures();
  // `figure` 0: a set the dissertation draws no figure of; only its scores are kept.
  void add(int figure, const PrintedScores& printed, const std::vector<DemonstrationFile>& files,
           const FeatureScores& scores, const Features& features);
  std::vector<Table> tables() const { return {demonstrations_, paths_, scores_}; }

 private:
  Table demonstrations_, paths_, scores_;
};

}  // namespace cogil::experiment
