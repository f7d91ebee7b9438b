#include "experiments/experiments.h"

#include "experiments/body_experiments.h"
#include "experiments/experiment_format.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/files.h"
#include "language/command.h"

namespace cogil {

std::vector<Behavior> experiment_behaviors() {
  std::vector<Behavior> all(2);
  all[0].name = kStarting;
  all[1].name = kEnding;
  all[1].pre = 999;
  for (const Behavior& b : table4_behaviors()) all.push_back(b);
  return all;
}

namespace {

std::string reported_decision(const Json& reported) {
  if (!reported.value("feasible", false)) return "refuse";
  return reported["arm"].is_string() ? reported["arm"].get<std::string>() : "refuse";
}

std::string verdicts(const Plan& plan) {
  std::string s;
  for (const Attempt& a : plan.attempts)
    s += (s.empty() ? "" : "; ") + a.arm + ": " + to_string(a.rehearsal.verdict);
  return s;
}

using experiment_format::attempts_json;

// Every arm is rehearsed (the decision stays the same) so that each can be executed.
Plan plan_scene(const RobotModel& robot, const Scene& scene, const std::string& command) {
  static const std::vector<Behavior> behaviors = experiment_behaviors();
  PlanOptions options;
  options.rehearse_every_arm = true;
  return plan_task(behaviors, {}, {}, robot, scene, "experiment", parse_command(command), options);
}

}  // namespace

ExperimentTable experiment_3a(const RobotModel& robot) {
  const std::string file = data_path("experiments/3a.json");
  const Json data = read_json_file(file);
  ExperimentTable t;
  t.id = "3a";
  t.markdown =
      "# Experiment 3A: push the box to the right, no obstacle (Table 6)\n\n"
      "| location | position | decision | attempts | Table 6 | agrees | physics |\n"
      "|---|---|---|---|---|---|---|\n";
  t.csv = "location,x,y,z,decision,attempts,table6,agrees,physics\n";
  int agree = 0, n = 0;
  TrialTally tally;
  for (const Json& loc : data.at("locations")) {
    Scene scene;
    scene.table_z = data.value("table_z", -46.0);
    Box box{"box", JsonField(loc, file, "locations").at("position").vec3(), Vec3(18, 18, 12),
            "yellow"};
    scene.objects.push_back(box);
    const Plan plan = plan_scene(robot, scene, data.value("command", "push the box to the right"));
    const std::string reported = reported_decision(loc.at("reported"));
    const bool agrees = reported == to_string(plan.decision);
    agree += agrees;
    ++n;
    const int id = loc.at("location").get<int>();
    const std::vector<ArmTrial> trials = arm_trials(robot, scene, box, plan);
    tally.add("location " + std::to_string(id), trials);
    t.rows.push_back({{"location", id},
                      {"position", to_json(box.position)},
                      {"decision", to_string(plan.decision)},
                      {"attempts", attempts_json(plan)},
                      {"table6", reported},
                      {"agrees", agrees},
                      {"trials", to_json(trials)},
                      {"message", plan.message}});
    const Vec3& p = box.position;
    char pos[64];
    std::snprintf(pos, sizeof pos, "{%g, %g, %g}", p.x(), p.y(), p.z());
    t.markdown += "| " + std::to_string(id) + " | " + pos + " | " + to_string(plan.decision) +
                  " | " + verdicts(plan) + " | " + reported + " | " + (agrees ? "yes" : "no") +
                  " | " + describe(trials) + " |\n";
    t.csv += std::to_string(id) + "," + std::to_string(p.x()) + "," + std::to_string(p.y()) + "," +
             std::to_string(p.z()) + "," + to_string(plan.decision) + ",\"" + verdicts(plan) +
             "\"," + reported + "," + (agrees ? "1" : "0") + ",\"" + describe(trials) + "\"\n";
  }
  t.summary = {{"locations", n}, {"agree_with_table6", agree}};
  tally.write_summary(t.summary);
  t.markdown +=
      "\nAgreement with Table 6: " + std::to_string(agree) + " of " + std::to_string(n) + ".\n";
  t.markdown += tally.markdown();
  return t;
}

ExperimentTable experiment_3b(const RobotModel& robot) {
  const std::string file = data_path("experiments/3b.json");
  const Json data = read_json_file(file);
  ExperimentTable t;
  t.id = "3b";
  t.markdown =
      "# Experiment 3B: push the box to the right past an obstacle (Tables 7-14, 28-43)\n\n"
      "| case | decision | attempts | Tables 7-14 | Appendix C | checked feasible | agrees | "
      "physics |\n|---|---|---|---|---|---|---|---|\n";
  t.csv = "id,decision,attempts,reported,appendix_c,expected_feasible,agrees,physics\n";
  int agree = 0, n = 0;
  TrialTally tally;
  for (const Json& c : data.at("cases")) {
    Scene scene;
    scene.table_z = data.value("table_z", -46.0);
    const std::string id = c.at("id").get<std::string>();
    scene.objects.push_back(
        {"box", JsonField(c, file, id).at("box_position").vec3(), Vec3(18, 18, 12), "yellow"});
    const JsonField obstacle = JsonField(c, file, id).at("obstacle");
    scene.obstacles.push_back(
        {"obstacle", obstacle.at("position").vec3(), obstacle.at("size").vec3(), "blue"});
    const Plan plan = plan_scene(robot, scene, data.value("command", "push the box to the right"));
    const std::string reported = reported_decision(c.at("reported"));
    const std::string evaluation = c.at("appendix_c").value("evaluation", "");
    const bool expected_feasible = c.at("expected").value("feasible", false);
    const bool feasible = plan.decision == Decision::right || plan.decision == Decision::left ||
                          plan.decision == Decision::both;
    const bool agrees = feasible == expected_feasible;
    agree += agrees;
    ++n;
    const std::vector<ArmTrial> trials = arm_trials(robot, scene, scene.objects.front(), plan);
    tally.add(id, trials);
    t.rows.push_back({{"id", id},
                      {"decision", to_string(plan.decision)},
                      {"attempts", attempts_json(plan)},
                      {"reported", reported},
                      {"appendix_c", evaluation},
                      {"expected_feasible", expected_feasible},
                      {"agrees", agrees},
                      {"trials", to_json(trials)}});
    t.markdown += "| " + id + " | " + to_string(plan.decision) + " | " + verdicts(plan) + " | " +
                  reported + " | " + evaluation + " | " + (expected_feasible ? "yes" : "no") +
                  " | " + (agrees ? "yes" : "no") + " | " + describe(trials) + " |\n";
    t.csv += id + "," + to_string(plan.decision) + ",\"" + verdicts(plan) + "\"," + reported + "," +
             evaluation + "," + (expected_feasible ? "1" : "0") + "," + (agrees ? "1" : "0") +
             ",\"" + describe(trials) + "\"\n";
  }
  t.summary = {{"cases", n}, {"feasibility_agrees_with_checked_outcome", agree}};
  tally.write_summary(t.summary);
  t.markdown += "\nFeasibility agrees with the dissertation's checked outcome (Appendix C) in " +
                std::to_string(agree) + " of " + std::to_string(n) + " cases.\n";
  t.markdown += tally.markdown();
  return t;
}

void write_tables(const ExperimentTable& t, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/" + t.id + ".md") << t.markdown;
  std::ofstream(dir + "/" + t.id + ".csv") << t.csv;
  for (const auto& [key, csv] : t.more_csv)
    std::ofstream(dir + "/" + t.id + "_" + key + ".csv") << csv;
}

}  // namespace cogil
