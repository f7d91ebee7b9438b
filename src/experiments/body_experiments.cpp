#include "experiments/body_experiments.h"

#include <cstdio>
#include <map>

#include "core/files.h"
#include "learning/dtw.h"

namespace cogil {

std::vector<ArmTrial> arm_trials(const RobotModel& robot, const Scene& scene, const Box& target,
                                 const Plan& plan, const ExecutionOptions& options) {
  ExecutionOptions o = options;
  o.record_dt = 0;
  std::vector<ArmTrial> out;
  const std::string chosen = to_string(plan.decision);
  for (const Attempt& a : plan.attempts) {
    if (a.arm == "both") continue;
    const Rehearsal& r = a.rehearsal;
    ArmTrial t{a.arm,
               a.arm == chosen ? "chosen"
               : r.ok()        ? "approved"
                               : "forced",
               r.verdict,
               "",
               {}};
    if (!r.link.empty()) t.where = r.link + " against " + r.obstacle + " ";
    if (!r.ok()) t.where += "at via point " + std::to_string(r.via_point) + " of " + r.behavior;
    t.execution =
        execute(robot, scene, target, *arm_from_string(a.arm), a.motion, a.rehearsal.joint_path, o);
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
  if (r.early_target_contact) why += (why.empty() ? "" : ", ") + std::string("early box contact");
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
                "\nRehearsal and physics (every rehearsed arm executed in MuJoCo, rejected arms "
                "forced): %d of %d arm trials agree (%.1f %%); %d unsafe approvals.\n",
                agree, trials, 100 * agreement(), unsafe);
  std::string s = line;
  if (!disagreements.empty()) s += "\nDisagreements:\n\n";
  for (const Json& d : disagreements)
    s += "- " + d["case"].get<std::string>() + ", " + d["arm"].get<std::string>() +
         " arm: rehearsal " + d["verdict"].get<std::string>() +
         (d["where"].get<std::string>().empty() ? "" : " (" + d["where"].get<std::string>() + ")") +
         ", physics " + d["physics"].get<std::string>() + "\n";
  return s;
}

PushEvaluation evaluate_push(const std::string& id, const RobotModel& robot, const Scene& scene,
                             const Box& target, const Plan& plan,
                             const std::vector<Demonstration>& demonstrations,
                             const ExecutionOptions& options) {
  ExecutionOptions o = options;
  o.record_dt = 0.02;
  const ExecutionResult r = execute_plan(robot, scene, target, plan, o);
  PushEvaluation e;
  e.id = id;
  e.success = r.success;
  e.early_target_contact = r.early_target_contact;
  e.reaching = r.reach_error;
  e.displacement = r.target_displacement;
  const Attempt* used = nullptr;
  for (const Attempt& a : plan.attempts)
    if (a.arm == to_string(plan.decision)) used = &a;
  if (used) e.overall_box = (r.target_displacement - used->rehearsal.target_displacement).norm();
  double sum = 0;
  int n = 0;
  for (const BehaviorEnd& end : r.ends) {
    if (end.behavior != "reaching" && end.behavior.rfind("pushing", 0) != 0) continue;
    sum += (end.commanded - end.encoder).norm();
    ++n;
    if (end.behavior == "reaching") continue;
    std::vector<Vec3> path;
    for (const ExecutionSample& s : r.samples)
      if (s.t >= end.start && s.t <= end.end) path.push_back(s.hand);
    if (path.empty() || demonstrations.empty()) continue;
    const Eigen::Matrix3Xd executed =
        Eigen::Map<const Eigen::Matrix3Xd>(path.data()->data(), 3, path.size());
    double d = 0;
    for (const Demonstration& demo : demonstrations) d += dtw(executed, hand_path(demo));
    e.pushing_dtw = d / demonstrations.size();
  }
  e.overall_encoder = n ? sum / n : 0;
  return e;
}

namespace {

// Table 15 as printed: reaching, pushing, overall (encoder), overall (Kinect camera).
const std::map<std::string, std::array<double, 4>> kTable15 = {
    {"1-L1", {4.91, 4.00, 1.66, 3.04}},  {"1-L2", {4.21, 5.99, 1.06, 4.53}},
    {"1-L3", {1.57, 1.13, 0.91, 5.17}},  {"1-L4", {2.20, 0.99, 0.22, 6.02}},
    {"1-R1", {1.73, 11.05, 1.05, 3.62}}, {"1-R2", {10.76, 6.48, 4.62, 0.20}},
    {"1-R3", {0.82, 0.47, 2.73, 1.19}},  {"1-R4", {0.88, 4.79, 1.41, 0.97}}};
constexpr std::array<double, 4> kTable15Average = {3.38, 4.36, 1.71, 3.09};

std::array<double, 4> values(const PushEvaluation& e) {
  return {e.reaching, e.pushing_dtw, e.overall_encoder, e.overall_box};
}

std::array<double, 4> average(const std::vector<PushEvaluation>& pushes) {
  std::array<double, 4> a{};
  for (const PushEvaluation& e : pushes)
    for (int i = 0; i < 4; ++i) a[i] += values(e)[i] / pushes.size();
  return a;
}

std::string cells(const std::array<double, 4>& v) {
  char text[96];
  std::snprintf(text, sizeof text, "%.2f | %.2f | %.2f | %.2f", v[0], v[1], v[2], v[3]);
  return text;
}

}  // namespace

std::string table15_markdown(const std::vector<PushEvaluation>& pushes) {
  std::string s =
      "\n## Executed pushes (Table 15), on the simulated body with 1C's encoder errors, no "
      "compensator\n\n"
      "| push | success | reaching | pushing DTW | overall (encoder) | overall (box) | Table 15 |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const PushEvaluation& e : pushes) {
    const auto printed = kTable15.find(e.id);
    s += "| " + e.id + " | " + (e.success ? "yes" : "no") + " | " + cells(values(e)) + " | " +
         (printed == kTable15.end() ? "" : cells(printed->second)) + " |\n";
  }
  if (!pushes.empty())
    s += "| average | | " + cells(average(pushes)) + " | " + cells(kTable15Average) + " |\n";
  return s +
         "\nUnits: cm. Overall (box) stands in for the Kinect column: where the box ended against "
         "where the rehearsal put it.\n";
}

Json table15_json(const std::vector<PushEvaluation>& pushes) {
  Json rows = Json::array();
  for (const PushEvaluation& e : pushes)
    rows.push_back({{"id", e.id},
                    {"success", e.success},
                    {"early_target_contact", e.early_target_contact},
                    {"reaching", e.reaching},
                    {"pushing_dtw", e.pushing_dtw},
                    {"overall_encoder", e.overall_encoder},
                    {"overall_box", e.overall_box},
                    {"target_displacement", to_json(e.displacement)}});
  const std::array<double, 4> a = pushes.empty() ? std::array<double, 4>{} : average(pushes);
  return {{"pushes", rows},
          {"average",
           {{"reaching", a[0]},
            {"pushing_dtw", a[1]},
            {"overall_encoder", a[2]},
            {"overall_box", a[3]}}},
          {"dissertation_average",
           {{"reaching", kTable15Average[0]},
            {"pushing_dtw", kTable15Average[1]},
            {"overall_encoder", kTable15Average[2]},
            {"overall_box", kTable15Average[3]}}}};
}

std::string table15_csv(const std::vector<PushEvaluation>& pushes) {
  std::string csv =
      "id,success,early_target_contact,reaching_cm,pushing_dtw,overall_encoder_cm,overall_box_cm,"
      "dx_cm,dy_cm,dz_cm\n";
  char line[256];
  for (const PushEvaluation& e : pushes) {
    std::snprintf(line, sizeof line, "%s,%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", e.id.c_str(),
                  e.success, e.early_target_contact, e.reaching, e.pushing_dtw, e.overall_encoder,
                  e.overall_box, e.displacement.x(), e.displacement.y(), e.displacement.z());
    csv += line;
  }
  const std::array<double, 4> a = pushes.empty() ? std::array<double, 4>{} : average(pushes);
  for (const auto& [name, v] :
       {std::pair{"average", a}, std::pair{"dissertation", kTable15Average}}) {
    std::snprintf(line, sizeof line, "%s,,,%.3f,%.3f,%.3f,%.3f,,,\n", name, v[0], v[1], v[2], v[3]);
    csv += line;
  }
  return csv;
}

}  // namespace cogil
