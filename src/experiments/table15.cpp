// Table 15: the pushes of Experiment 1A executed on the simulated body and scored.
#include <array>
#include <cstdio>

#include "core/files.h"
#include "experiments/body_experiments.h"
#include "experiments/printed.h"
#include "learning/dtw.h"

namespace cogil {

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
    if (to_string(a.arm) == std::string(to_string(plan.decision))) used = &a;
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

std::array<double, 4> values(const PushEvaluation& e) {
  return {e.reaching, e.pushing_dtw, e.overall_encoder, e.overall_box};
}

std::array<double, 4> average(const std::vector<PushEvaluation>& pushes) {
  std::array<double, 4> a{};
  for (const PushEvaluation& e : pushes)
    for (int i = 0; i < 4; ++i) a[i] += values(e)[i] / pushes.size();
  return a;
}

std::string printed_cells(const std::array<double, 4>& v) {
  char text[96];
  std::snprintf(text, sizeof text, "%.2f, %.2f, %.2f, %.2f", v[0], v[1], v[2], v[3]);
  return text;
}

}  // namespace

Table table15(const std::string& id, const std::vector<PushEvaluation>& pushes) {
  Table t(id,
          "Executed pushes (Table 15), on the simulated body with 1C's encoder errors, no "
          "compensator",
          {"push", "success", "early box contact", "reaching", "pushing DTW", "overall (encoder)",
           "overall (box)", "Table 15", "dx", "dy", "dz"});
  const PrintedNumbers& p = printed();
  for (const PushEvaluation& e : pushes) {
    const auto printed = p.table15.find(e.id);
    const Vec3& d = e.displacement;
    t.add({e.id, e.success, e.early_target_contact, Cell(e.reaching, 2), Cell(e.pushing_dtw, 2),
           Cell(e.overall_encoder, 2), Cell(e.overall_box, 2),
           printed == p.table15.end() ? "" : printed_cells(printed->second), Cell(d.x(), 2),
           Cell(d.y(), 2), Cell(d.z(), 2)});
  }
  const std::array<double, 4> a = pushes.empty() ? std::array<double, 4>{} : average(pushes);
  const std::array<double, 4>& printed_average = p.table15_average;
  t.add({"average",
         {},
         {},
         Cell(a[0], 2),
         Cell(a[1], 2),
         Cell(a[2], 2),
         Cell(a[3], 2),
         printed_cells(printed_average),
         {},
         {},
         {}});
  t.add({"dissertation",
         {},
         {},
         Cell(printed_average[0], 2),
         Cell(printed_average[1], 2),
         Cell(printed_average[2], 2),
         Cell(printed_average[3], 2),
         {},
         {},
         {},
         {}});
  t.notes = {
      "Units: cm. Overall (box) stands in for the Kinect column: where the box ended against "
      "where the rehearsal put it."};
  return t;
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
  const std::array<double, 4>& printed_average = printed().table15_average;
  auto named = [](const std::array<double, 4>& v) {
    return Json{{"reaching", v[0]},
                {"pushing_dtw", v[1]},
                {"overall_encoder", v[2]},
                {"overall_box", v[3]}};
  };
  return {
      {"pushes", rows}, {"average", named(a)}, {"dissertation_average", named(printed_average)}};
}

}  // namespace cogil
