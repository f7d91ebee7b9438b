#include "experiments/figure_data.h"

namespace cogil::experiment {

std::vector<std::string> path_columns(std::vector<std::string> key) {
  key.insert(key.end(), {"t", "x", "y", "z"});
  return key;
}

void add_path(Table& table, const std::vector<Cell>& key, const Trajectory& path, double t0) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    std::vector<Cell> row = key;
    const Vec3& p = path.points[i];
    row.insert(row.end(), {t0 + path.times[i], p.x(), p.y(), p.z()});
    table.add(std::move(row));
  }
}

namespace {

Cell figure_cell(int figure) {
  return figure ? Cell(figure) : Cell();
}

void add_xyz(std::vector<Cell>& row, const Vec3& v) {
  row.insert(row.end(), {v.x(), v.y(), v.z()});
}

template <std::size_t N, typename Feature>
void add_feature_scores(Table& t, const std::vector<Cell>& key, const char* group,
                        const std::array<double, N>& scores, Feature stored,
                        const std::vector<double>& printed) {
  for (std::size_t k = 0; k < N; ++k) {
    const auto feature = static_cast<Feature>(k + 1);
    std::vector<Cell> row = key;
    row.insert(row.end(), {group, k + 1, describe(feature), scores[k], feature == stored,
                           k < printed.size() ? Cell(printed[k]) : Cell()});
    t.add(std::move(row));
  }
}

}  // namespace

GeneralizationFigures::GeneralizationFigures()
    : demonstrations_(
          "1a_demonstrations", "",
          {"figure", "set", "file", "arm", "teacher", "hand start x", "hand start y",
           "hand start z", "target start x", "target start y", "target start z", "target end x",
           "target end y", "target end z", "target size x", "target size y", "target size z"}),
      paths_("1a_paths", "", path_columns({"figure", "file"})),
      scores_("1a_scores", "",
              {"figure", "set", "group", "feature", "common feature", "score", "stored",
               "dissertation"}) {}

void GeneralizationFigures::add(int figure, const PrintedScores& printed,
                                const std::vector<DemonstrationFile>& files,
                                const FeatureScores& scores, const Features& features) {
  const std::vector<Cell> key = {figure_cell(figure), printed.label};
  add_feature_scores(scores_, key, "pre-condition", scores.pre, features.pre, printed.pre);
  add_feature_scores(scores_, key, "internal constraint", scores.internal, features.internal,
                     printed.internal);
  add_feature_scores(scores_, key, "post-result", scores.post, features.post, printed.post);
  if (!figure) return;
  for (const DemonstrationFile& f : files) {
    const Demonstration& d = f.demonstration;
    std::vector<Cell> row = {figure, printed.label, f.path, to_string(d.arm), d.teacher};
    add_xyz(row, d.samples.front().hand);
    add_xyz(row, d.target.start);
    add_xyz(row, d.target.end);
    add_xyz(row, d.target.size);
    demonstrations_.add(std::move(row));
    add_path(paths_, {figure, f.path}, trajectory_of(d));
  }
}

}  // namespace cogil::experiment
