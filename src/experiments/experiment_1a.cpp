// Experiment 1A: generalization (Figs 53-56, Tables 25-27), then the learned behaviors push the
// box at the four locations of the pushing sets, executed as Table 15.
#include "core/files.h"
#include "experiments/body_experiments.h"
#include "experiments/common.h"
#include "experiments/experiment_1c.h"
#include "experiments/figure_data.h"
#include "experiments/learning_experiments.h"
#include "experiments/printed.h"
#include "language/command.h"

namespace cogil {

using namespace experiment;

namespace {

const Vec3 kPushLocations[] = {{45, -20, -46}, {40, 0, -46}, {50, 12, -46}, {38, -35, -46}};
const Vec3 kBoxSize(18, 18, 12);

std::string list(const std::vector<double>& a) {
  std::vector<std::string> each;
  for (double v : a) each.push_back(num(v));
  return joined(each, " ");
}

// The observed sets Figs 53-56 draw; 0 for the coaching sets (Tables 25-26 only).
int figure_of(const PrintedScores& p) {
  if (p.set == "reaching") return p.arm == "left" ? 53 : p.arm == "right" ? 54 : 0;
  if (p.set == "pushing_left") return 55;
  if (p.set == "pushing_right") return 56;
  return 0;
}

template <std::size_t N>
void add_scores(std::vector<Cell>& row, const std::array<double, N>& scores) {
  for (double s : scores) row.emplace_back(s, 4);
}

}  // namespace

ExperimentReport experiment_1a(const RobotModel& robot) {
  const std::vector<DemoSet> sets = read_demo_sets(data_path("demos"));
  ExperimentReport r{"1a",
                     "Experiment 1A: generalization (Figs 53-56, Tables 25-27) and pushing at four "
                     "locations"};
  Table t("1a", "Generalization",
          {"set", "n", "pre1", "pre2", "pre3", "pre4", "int1", "int2", "int3", "post1", "post2",
           "post3", "post4", "features", "Table 27", "dissertation pre / internal / post"});
  GeneralizationFigures figures;
  int agree = 0;
  const std::vector<PrintedScores>& printed_scores = printed().tables25_26;
  for (const PrintedScores& p : printed_scores) {
    const DemoSet& set = bundled_set(sets, p.set);
    std::vector<DemonstrationFile> files;
    std::vector<Demonstration> demos;
    for (const DemonstrationFile& d : set_files(set))
      if (p.arm.empty() || to_string(d.demonstration.arm) == p.arm) {
        files.push_back(d);
        demos.push_back(d.demonstration);
      }
    const FeatureScores s = score(demos);
    const Features f = generalize(s);
    figures.add(figure_of(p), p, files, s, f);
    agree += f == set.expected;
    std::vector<double> internal = p.internal;  // Tables 25-26 print two internal features
    internal.resize(3, 0.0);
    r.rows.push_back({{"part", "generalization"},
                      {"set", p.label},
                      {"demonstrations", demos.size()},
                      {"scores", scores_json(s)},
                      {"features", features_json(f)},
                      {"table27", features_json(set.expected)},
                      {"agrees", f == set.expected},
                      {"dissertation",
                       {{"table", p.source.substr(p.source.find(' ') + 1)},
                        {"pre", p.pre},
                        {"internal", internal},
                        {"post", p.post}}}});
    std::vector<Cell> row = {p.label, demos.size()};
    add_scores(row, s.pre);
    add_scores(row, s.internal);
    add_scores(row, s.post);
    row.insert(row.end(), {to_string(f), to_string(set.expected),
                           list(p.pre) + " / " + list(p.internal) + " / " + list(p.post)});
    t.add(std::move(row));
  }
  // Generation: the behaviors just learned, the box at the four locations of the pushing sets.
  const std::vector<Behavior> behaviors = with_terminals(
      {learn_behavior("reaching", set_files(bundled_set(sets, "reaching")), {}).behavior,
       learn_behavior("pushing left", set_files(bundled_set(sets, "pushing_left")), {}).behavior,
       learn_behavior("pushing right", set_files(bundled_set(sets, "pushing_right")), {})
           .behavior});
  Table g("1a_generation", "Pushing at the four locations",
          {"location", "box", "command", "sequence", "decision", "attempts", "box moves"});
  int feasible = 0, n = 0;
  std::vector<PushEvaluation> executed;
  for (const char* dir : {"left", "right"}) {
    // As far as the teachers pushed the box (about 20 cm), not the 7 cm default; the approach stops
    // 10 cm from the face, not 6, because the executed pushes run on 1C's body, whose hand misses
    // by 3-4 cm (at 6 cm the right hand touched the box early in three of the four right pushes).
    double travel = 0;
    const DemoSet& pushes = bundled_set(sets, std::string("pushing_") + dir);
    for (const Demonstration& d : pushes.demonstrations)
      travel += (d.target.end - d.target.start).norm() / pushes.demonstrations.size();
    PlanOptions options;
    options.task_defaults.push_distance = travel - robot.arm(Arm::right).hand_radius;
    options.task_defaults.clearance = 10.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const Box box{"box", kPushLocations[i], kBoxSize, "yellow"};
      const std::string command = std::string("push the box to the ") + dir;
      const Plan plan = plan_task(behaviors, {}, {}, robot, scene_with(box), "experiment 1a",
                                  parse_command(command), options);
      const bool ok = plan.decision == Decision::right || plan.decision == Decision::left;
      Vec3 moved = Vec3::Zero();
      if (ok) moved = plan.attempts.back().rehearsal.target_displacement;
      feasible += ok;
      ++n;
      // Table 15: the push executed on 1C's miscalibrated body (1A used no compensator), its
      // path compared with the pushes demonstrated at this location.
      if (ok) {
        std::vector<Demonstration> here;
        for (const Demonstration& d : pushes.demonstrations)
          if ((d.target.start - box.position).norm() < 1e-6) here.push_back(d);
        executed.push_back(
            evaluate_push(std::string("1-") + (dir[0] == 'l' ? "L" : "R") + std::to_string(i + 1),
                          robot, scene_with(box), box, plan, here, with_isac_body_error()));
      }
      r.rows.push_back({{"part", "generation"},
                        {"location", i + 1},
                        {"position", to_json(box.position)},
                        {"command", command},
                        {"sequence", plan.sequence.sequence},
                        {"decision", decision_of(plan)},
                        {"attempts", attempts_json(plan)},
                        {"target_displacement", to_json(moved)},
                        {"executed", ok ? table15_json({executed.back()})["pushes"][0] : Json()},
                        {"message", plan.message}});
      g.add({i + 1, vec(box.position, 0), command, joined(plan.sequence.sequence),
             decision_of(plan), verdicts(plan), vec(moved, 1)});
    }
  }
  r.summary = {{"sets", printed_scores.size()},
               {"features_agree_with_table27", agree},
               {"pushes", n},
               {"pushes_planned", feasible},
               {"table15", table15_json(executed)}};
  g.notes = {"Stored features agree with Table 27 for " + std::to_string(agree) + " of " +
             std::to_string(printed_scores.size()) + " sets; " + std::to_string(feasible) + " of " +
             std::to_string(n) + " pushes planned with one arm."};
  r.tables = {std::move(t), std::move(g), table15("1a_table15", executed)};
  r.figure_data = figures.tables();
  return r;
}

}  // namespace cogil
