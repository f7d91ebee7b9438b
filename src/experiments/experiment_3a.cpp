// Experiment 3A: push the box to the right at Table 6's ten locations, no obstacle.
#include <cstdio>

#include "core/files.h"
#include "experiments/common.h"
#include "experiments/experiments.h"

namespace cogil {

using namespace experiment;

ExperimentReport experiment_3a(const RobotModel& robot, bool avoiding) {
  const std::string file = data_path("experiments/3a.json");
  const Json data = read_json_file(file);
  ExperimentReport r{"3a", "Experiment 3A: push the box to the right, no obstacle (Table 6)"};
  Table t("3a", "",
          {"location", "position", "decision", "attempts", "Table 6", "agrees", "physics"});
  int agree = 0, n = 0;
  TrialTally tally;
  const Json& locations = data.at("locations");
  const std::vector<Scene> scenes = scenes_3a(data, file);
  const std::vector<PushTrial> trials = push_trials(robot, scenes, data, avoiding, "3a locations");
  for (std::size_t i = 0; i < locations.size(); ++i) {
    const Json& loc = locations[i];
    const Box& box = scenes[i].objects.front();
    const int id = loc.at("location").get<int>();
    const PushTrial& trial = trials[i];
    tally.add("location " + std::to_string(id), trial.trials);
    const Plan& plan = trial.plan;
    const std::string reported = reported_decision(loc.at("reported"));
    const bool agrees = reported == decision_of(plan);
    agree += agrees;
    ++n;
    r.rows.push_back({{"location", id},
                      {"position", to_json(box.position)},
                      {"decision", decision_of(plan)},
                      {"attempts", attempts_json(plan)},
                      {"table6", reported},
                      {"agrees", agrees},
                      {"trials", to_json(trial.trials)},
                      {"message", plan.message}});
    const Vec3& p = box.position;
    char pos[64];
    std::snprintf(pos, sizeof pos, "{%g, %g, %g}", p.x(), p.y(), p.z());
    t.add({id, pos, decision_of(plan), verdicts(plan), reported, agrees, describe(trial.trials)});
  }
  r.summary = {{"locations", n}, {"agree_with_table6", agree}};
  tally.write_summary(r.summary);
  t.notes = {"Agreement with Table 6: " + std::to_string(agree) + " of " + std::to_string(n) + ".",
             tally.markdown()};
  r.tables.push_back(std::move(t));
  return r;
}

}  // namespace cogil
