// Fig. 98 ("Successful Pushing Area in Experiment 3A": where ISAC can push the box to the right,
// the black area of about 20 % of the table where it cannot), re-drawn as data: the decision of
// the Decision Making Mechanism (Fig. 38) for the box at every cell of a grid on the table top,
// with no obstacle (the figure) and with each of Experiment 3B's obstacle sizes at each of its
// positions relative to the box (lines 2459-2473, data/experiments/3b.json). The image is drawn
// from `fig98.csv` by tools/figures/feasible_area.py (`make figures`).
#include <chrono>
#include <map>

#include "core/files.h"
#include "core/parallel.h"
#include "experiments/common.h"
#include "experiments/experiments.h"

namespace cogil {

using namespace experiment;

namespace {

// One panel of the figure: the obstacle (none, or 3B's size index and position label).
struct Panel {
  std::string size;      // "none", "1".."4"
  std::string position;  // "", "a".."d"
  Vec3 obstacle_size = Vec3::Zero();
  Vec3 offset = Vec3::Zero();  // from the box's position
};

std::vector<Panel> panels(const Json& data, const std::string& file) {
  std::vector<Panel> out{{"none", "", Vec3::Zero(), Vec3::Zero()}};
  const JsonField offsets = JsonField(data, file, "").at("obstacle_position_rule").at("offsets");
  const JsonField sizes = JsonField(data, file, "").at("obstacle_sizes").at("sizes");
  for (const std::string size : {"1", "2", "3", "4"})
    for (const std::string position : {"a", "b", "c", "d"})
      out.push_back({size, position, sizes.at(size).vec3(), offsets.at(position).vec3()});
  return out;
}

std::string size_text(const Vec3& s) {
  return num(s.x(), 0) + " x " + num(s.y(), 0) + " x " + num(s.z(), 0);
}

}  // namespace

ExperimentReport experiment_fig98(const RobotModel& robot, bool avoiding,
                                  const FeasibleAreaGrid& grid) {
  const auto start = std::chrono::steady_clock::now();
  const std::string file = data_path("experiments/3b.json");
  const Json data = read_json_file(file);
  const JsonField box_field = JsonField(data, file, "").at("box");
  const Vec3 box_size = box_field.at("size").vec3();
  ExperimentReport r{"fig98",
                     "Fig. 98: where the box can be pushed to the right, no obstacle and with "
                     "Experiment 3B's obstacles"};
  Table cells("fig98", "",
              {"obstacle", "position", "obstacle size", "x", "y", "decision", "attempts"});
  Table counts("fig98_counts", "Decisions per panel",
               {"obstacle", "position", "obstacle size", "cells", "right", "left", "both", "refuse",
                "refuse %"});
  const char* kDecisions[] = {"right", "left", "both", "refuse"};
  struct Cell98 {
    const Panel* panel;
    double x, y;
  };
  const std::vector<Panel> all = panels(data, file);
  std::vector<Cell98> grid_cells;
  for (const Panel& panel : all)
    for (double x = grid.x_min; x <= grid.x_max + 1e-9; x += grid.step)
      for (double y = grid.y_min; y <= grid.y_max + 1e-9; y += grid.step)
        grid_cells.push_back({&panel, x, y});
  const std::vector<Plan> plans = sweep(
      grid_cells.size(),
      [&](std::size_t i) {
        const Cell98& c = grid_cells[i];
        Scene scene = table_scene(data);
        const Vec3 at(c.x, c.y, scene.table_z);
        scene.objects.push_back({"box", at, box_size, "yellow"});
        if (c.panel->size != "none")
          scene.obstacles.push_back(
              {"obstacle", at + c.panel->offset, c.panel->obstacle_size, "blue"});
        return plan_push(robot, scene, data, avoiding, false);
      },
      default_sweep("fig98 cells"));
  std::size_t next = 0;
  for (const Panel& panel : all) {
    std::map<std::string, int> tally;
    int n = 0;
    for (; next < grid_cells.size() && grid_cells[next].panel == &panel; ++next) {
      const Plan& plan = plans[next];
      const std::string decision = decision_of(plan);
      ++tally[decision];
      ++n;
      cells.add({panel.size, panel.position, size_text(panel.obstacle_size), grid_cells[next].x,
                 grid_cells[next].y, decision, verdicts(plan)});
    }
    const double refuse = n ? 100.0 * tally["refuse"] / n : 0;
    counts.add({panel.size, panel.position, size_text(panel.obstacle_size), n, tally["right"],
                tally["left"], tally["both"], tally["refuse"], Cell(refuse, 1)});
    Json row = {{"obstacle", panel.size}, {"position", panel.position}, {"cells", n}};
    for (const char* d : kDecisions) row[d] = tally[d];
    r.rows.push_back(row);
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  r.summary = {
      {"grid",
       {{"x", {grid.x_min, grid.x_max}}, {"y", {grid.y_min, grid.y_max}}, {"step", grid.step}}},
      {"panels", r.rows.size()},
      {"cells_per_panel", cells.rows().size() / r.rows.size()},
      {"sweep_ms", ms}};
  cells.notes = {"The box (" + size_text(box_size) +
                 " cm) centred at (x, y) on the table, x "
                 "forward and y to the robot's left (cm, base frame); the obstacle, when there is "
                 "one, at Experiment 3B's offset from the box: (a) y + 25, (b) x + 20, (c) y - 25, "
                 "(d) x - 30. Every cell is planned as `cogil plan` does (right, then left, then "
                 "both, else refuse)."};
  counts.notes = {
      "Fig. 98 shades about 20 % of the table where the box cannot be pushed to the "
      "right (no obstacle); here the refused share of the grid's cells, " +
      num(grid.x_min, 0) + ".." + num(grid.x_max, 0) + " x " + num(grid.y_min, 0) + ".." +
      num(grid.y_max, 0) + " cm in " + num(grid.step, 0) + " cm steps. Swept in " +
      num(ms / 1000, 1) + " s."};
  r.tables.push_back(std::move(cells));
  r.tables.push_back(std::move(counts));
  return r;
}

}  // namespace cogil
