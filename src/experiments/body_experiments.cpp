#include "experiments/body_experiments.h"

#include <cstdio>
#include <map>

#include "core/files.h"

namespace cogil {

std::vector<ArmTrial> arm_trials(const RobotModel& robot, const Scene& scene, const Box& target,
                                 const Plan& plan, const ExecutionOptions& options) {
  ExecutionOptions o = options;
  o.record_dt = 0;
  std::vector<ArmTrial> out;
  const std::string chosen = to_string(plan.decision);
  for (const Attempt& a : plan.attempts) {
    if (a.arm == Strategy::both) continue;
    const Rehearsal& r = a.rehearsal;
    ArmTrial t{to_string(a.arm),
               to_string(a.arm) == chosen ? "chosen"
               : r.ok()                   ? "approved"
                                          : "forced",
               r.verdict,
               "",
               {}};
    if (!r.link.empty()) t.where = r.link + " against " + r.obstacle + " ";
    if (!r.ok()) t.where += "at via point " + std::to_string(r.via_point) + " of " + r.behavior;
    t.execution =
        execute(robot, scene, target, *arm_from_string(t.arm), a.motion, a.rehearsal.joint_path, o);
    out.push_back(std::move(t));
  }
  if (plan.decision == Decision::both)
    out.push_back({"both", "chosen", Verdict::ok, "", execute_plan(robot, scene, target, plan, o)});
  return out;
}

namespace {

std::string outcome(const ExecutionResult& r) {  // ArmTrial::physics_ok's view
  char moved[64];
  std::snprintf(moved, sizeof moved, "box moved %.1f cm", r.displacement_along);
  if (r.success && !r.target_obstacle_contact) return std::string("success, ") + moved;
  std::string why;
  if (r.obstacle_contact) why = r.contact_link + " touched " + r.contact_with;
  if (r.early_target_contact) {
    char at[160];
    std::snprintf(at, sizeof at, "early box contact: %s in %s at %.2f s",
                  r.early_contact_link.c_str(), r.early_contact_behavior.c_str(),
                  r.early_contact_time);
    why += (why.empty() ? "" : ", ") + std::string(at);
  }
  if (r.target_obstacle_contact) why += (why.empty() ? "" : ", ") + std::string("box hit obstacle");
  if (why.empty()) why = moved;
  return "failed (" + why + ")";
}

}  // namespace

std::string describe(const std::vector<ArmTrial>& trials) {
  std::string s;
  for (const ArmTrial& t : trials)
    s += (s.empty() ? "" : "; ") + t.arm + " " + to_string(t.verdict) + " -> " +
         outcome(t.execution);
  return s;
}

Json to_json(const std::vector<ArmTrial>& trials) {
  Json out = Json::array();
  for (const ArmTrial& t : trials) {
    const ExecutionResult& r = t.execution;
    out.push_back({{"arm", t.arm},
                   {"role", t.role},
                   {"verdict", to_string(t.verdict)},
                   {"where", t.where},
                   {"success", r.success},
                   {"target_obstacle_contact", r.target_obstacle_contact},
                   {"physics_ok", t.physics_ok()},
                   {"displacement_along", r.displacement_along},
                   {"obstacle_contact", r.obstacle_contact},
                   {"early_target_contact", r.early_target_contact},
                   {"reach_error", r.reach_error},
                   {"agrees", t.agrees()},
                   {"unsafe_approval", t.unsafe()}});
  }
  return out;
}

void TrialTally::add(const std::string& case_id, const std::vector<ArmTrial>& ts) {
  for (const ArmTrial& t : ts) {
    ++trials;
    agree += t.agrees();
    unsafe += t.unsafe();
    if (!t.agrees())
      disagreements.push_back({{"case", case_id},
                               {"arm", t.arm},
                               {"verdict", to_string(t.verdict)},
                               {"where", t.where},
                               {"physics", outcome(t.execution)},
                               {"unsafe_approval", t.unsafe()}});
  }
}

void TrialTally::write_summary(Json& summary) const {
  summary["arm_trials"] = trials;
  summary["rehearsal_physics_agree"] = agree;
  summary["rehearsal_physics_agreement"] = agreement();
  summary["unsafe_approvals"] = unsafe;
  summary["disagreements"] = disagreements;
}

std::string TrialTally::markdown() const {
  char line[240];
  std::snprintf(line, sizeof line,
                "Rehearsal and physics (every rehearsed arm executed in MuJoCo, rejected arms "
                "forced): %d of %d arm trials agree (%.1f %%); %d unsafe approvals.",
                agree, trials, 100 * agreement(), unsafe);
  std::string s = line;
  if (!disagreements.empty()) s += "\n\nDisagreements:\n";
  for (const Json& d : disagreements)
    s += "\n- " + d["case"].get<std::string>() + ", " + d["arm"].get<std::string>() +
         " arm: rehearsal " + d["verdict"].get<std::string>() +
         (d["where"].get<std::string>().empty() ? "" : " (" + d["where"].get<std::string>() + ")") +
         ", physics " + d["physics"].get<std::string>();
  return s;
}

}  // namespace cogil
