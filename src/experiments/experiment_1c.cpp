#include "experiments/experiment_1c.h"

#include <cstdio>
#include <tuple>

#include "experiments/printed.h"

namespace cogil {

std::vector<CompensatorCase> experiment_1c_cases() {
  const Vec3 right[] = {{40, -40, -46}, {55, -40, -46}, {70, -40, -46}, {55, -25, -46}};
  std::vector<CompensatorCase> cases;
  for (const auto& [arm, tag, direction, sign] :
       {std::tuple{Arm::left, "L", "left", 1.0}, std::tuple{Arm::right, "R", "right", -1.0}}) {
    for (int i = 0; i < 4; ++i) {
      CompensatorCase c;
      c.id = std::string("1C-") + tag + std::to_string(i + 1);
      c.arm = arm;
      c.direction = direction;
      c.box = right[i];
      c.box.y() *= -sign;  // the left arm's locations mirror the right arm's
      cases.push_back(c);
    }
  }
  return cases;
}

CompensatorExperiment experiment_1c(const RobotModel& robot, const ExecutionOptions& options) {
  CompensatorExperiment out;
  for (CompensatorCase c : experiment_1c_cases()) {
    const Box box{"box", c.box, Vec3(18, 18, 12), "yellow"};
    auto reach = [&](const Vec3& compensation) {
      return execute_reach(robot, c.arm, box, *direction_from_string(c.direction), compensation,
                           options);
    };
    const ExecutionResult without = reach(Vec3::Zero());
    c.desired = without.reach_commanded;
    c.actual_without = without.reach_actual;
    c.error = compensation_error(without);        // eq 29, stored
    const ExecutionResult with = reach(c.error);  // eq 30: Goal_new = Goal_original + error
    c.actual_with = with.reach_actual;
    c.error_without = (c.desired - c.actual_without).norm();
    c.error_with = (c.desired - c.actual_with).norm();
    out.cases.push_back(c);
  }
  for (const CompensatorCase& c : out.cases) {
    out.mean_without += c.error_without / out.cases.size();
    out.mean_with += c.error_with / out.cases.size();
  }
  return out;
}

Json to_json(const CompensatorExperiment& e) {
  auto v = [](const Vec3& p) { return Json::array({p.x(), p.y(), p.z()}); };
  Json rows = Json::array();
  for (const CompensatorCase& c : e.cases)
    rows.push_back({{"id", c.id},
                    {"arm", to_string(c.arm)},
                    {"direction", c.direction},
                    {"box", v(c.box)},
                    {"desired", v(c.desired)},
                    {"actual_without", v(c.actual_without)},
                    {"error", v(c.error)},
                    {"actual_with", v(c.actual_with)},
                    {"error_without", c.error_without},
                    {"error_with", c.error_with},
                    {"ratio", c.ratio()}});
  return {{"rows", rows},
          {"mean_without", e.mean_without},
          {"mean_with", e.mean_with},
          {"ratio", e.ratio()}};
}

ExperimentReport experiment_1c_report(const RobotModel& robot) {
  const CompensatorExperiment e = experiment_1c(robot);
  ExperimentReport r{"1c", "Experiment 1C: the compensator (eqs 29-30, Table 16)"};
  r.rows = to_json(e)["rows"];
  r.summary = {{"mean_without_cm", e.mean_without},
               {"mean_with_cm", e.mean_with},
               {"error_left", e.ratio()}};
  Table t("1c", "", {"case", "arm", "error without (cm)", "error with (cm)", "left (%)"});
  for (const CompensatorCase& c : e.cases)
    t.add({c.id, to_string(c.arm), Cell(c.error_without, 2), Cell(c.error_with, 2),
           Cell(100 * c.ratio(), 1)});
  char total[160];
  std::snprintf(total, sizeof total,
                "Mean error %.2f cm without, %.2f cm with the compensator: %.1f %% left (the "
                "dissertation: %.1f %%).",
                e.mean_without, e.mean_with, 100 * e.ratio(), 100 * printed().table16_ratio);
  t.notes = {total};
  r.tables.push_back(std::move(t));
  return r;
}

}  // namespace cogil
