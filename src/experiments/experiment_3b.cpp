// Experiment 3B: push the box to the right past an obstacle, the 128 cases of Tables 7-14.
#include "core/files.h"
#include "experiments/common.h"
#include "experiments/experiments.h"
#include "experiments/tables_21_22.h"

namespace cogil {

using namespace experiment;

ExperimentReport experiment_3b(const RobotModel& robot, bool avoiding) {
  const std::string file = data_path("experiments/3b.json");
  const Json data = read_json_file(file);
  ExperimentReport r{"3b",
                     "Experiment 3B: push the box to the right past an obstacle (Tables 7-14, "
                     "28-43)"};
  Table t("3b", "",
          {"case", "decision", "attempts", "Tables 7-14", "Appendix C", "checked feasible",
           "agrees", "physics"});
  int agree = 0, n = 0;
  std::vector<CaseOutcome> outcomes;
  TrialTally tally;
  const Json& cases = data.at("cases");
  const std::vector<Scene> scenes = scenes_3b(data, file);
  const std::vector<PushTrial> trials = push_trials(robot, scenes, data, avoiding, "3b cases");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Json& c = cases[i];
    const std::string id = c.at("id").get<std::string>();
    const PushTrial& trial = trials[i];
    tally.add(id, trial.trials);
    const Plan& plan = trial.plan;
    const std::string reported = reported_decision(c.at("reported"));
    const std::string evaluation = c.at("appendix_c").value("evaluation", "");
    const bool expected_feasible = c.at("expected").value("feasible", false);
    const bool feasible = plan.decision == Decision::right || plan.decision == Decision::left ||
                          plan.decision == Decision::both;
    const bool agrees = feasible == expected_feasible;
    agree += agrees;
    CaseOutcome outcome;
    outcome.id = id;
    outcome.feasible = feasible;
    outcome.agrees = agrees;
    for (const Attempt& a : plan.attempts)
      if (a.arm != Strategy::both && a.skipped.empty())
        outcome.verdict[a.arm == Strategy::right ? 0 : 1] = to_string(a.rehearsal.verdict);
    const Json& reasons = c.at("reported").at("reasons");
    for (int arm = 0; arm < 2; ++arm)
      if (const Json& why = reasons.at(arm == 0 ? "right" : "left"); why.is_string())
        outcome.reported[arm] = why.get<std::string>();
    outcomes.push_back(outcome);
    ++n;
    r.rows.push_back({{"id", id},
                      {"decision", decision_of(plan)},
                      {"attempts", attempts_json(plan)},
                      {"reported", reported},
                      {"appendix_c", evaluation},
                      {"expected_feasible", expected_feasible},
                      {"agrees", agrees},
                      {"trials", to_json(trial.trials)}});
    t.add({id, decision_of(plan), verdicts(plan), reported, evaluation, expected_feasible, agrees,
           describe(trial.trials)});
  }
  r.summary = {{"cases", n}, {"feasibility_agrees_with_checked_outcome", agree}};
  tally.write_summary(r.summary);
  t.notes = {"Feasibility agrees with the dissertation's checked outcome (Appendix C) in " +
                 std::to_string(agree) + " of " + std::to_string(n) + " cases.",
             tally.markdown()};
  r.tables.push_back(std::move(t));
  for (Table& rates : tables_21_22(outcomes)) r.tables.push_back(std::move(rates));
  r.tables.push_back(failing_arm_reasons(outcomes));
  return r;
}

}  // namespace cogil
