#include "experiments/common.h"

#include <cstdio>

#include "core/error.h"
#include "core/files.h"
#include "core/parallel.h"
#include "executive/plan_report.h"
#include "experiments/experiments.h"
#include "experiments/learning_experiments.h"
#include "language/command.h"

namespace cogil {

std::vector<Behavior> experiment_behaviors() {
  return table4_library();
}

const DemoSet& bundled_set(const std::vector<DemoSet>& sets, const std::string& name) {
  for (const DemoSet& s : sets)
    if (s.name == name) return s;
  throw_input_error(data_path("demos/index.json"), "sets", "'" + name + "'", "is missing");
}

std::vector<DemonstrationFile> set_files(const DemoSet& set) {
  std::vector<DemonstrationFile> files;
  for (std::size_t i = 0; i < set.demonstrations.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/%02zu.json", i + 1);
    files.push_back({"data/demos/" + set.name + name, set.demonstrations[i]});
  }
  return files;
}

namespace experiment {

std::string num(double v, int digits) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string vec(const Vec3& v, int digits) {
  return "{" + num(v.x(), digits) + ", " + num(v.y(), digits) + ", " + num(v.z(), digits) + "}";
}

std::string joined(const std::vector<std::string>& items, const char* sep) {
  std::string s;
  for (const std::string& item : items) s += (s.empty() ? "" : sep) + item;
  return s;
}

Json attempts_json(const Plan& plan) {
  Json out = Json::array();
  for (const Attempt& a : plan.attempts) out.push_back(attempt_json(a));
  return out;
}

std::string verdicts(const Plan& plan) {
  std::vector<std::string> each;
  for (const Attempt& a : plan.attempts)
    each.push_back(std::string(to_string(a.arm)) + ": " + to_string(a.rehearsal.verdict));
  return joined(each, "; ");
}

std::string decision_of(const Plan& plan) {
  return to_string(plan.decision);
}

Scene scene_with(const Box& object) {
  Scene scene;
  scene.objects.push_back(object);
  return scene;
}

std::vector<Behavior> with_terminals(std::vector<Behavior> learned) {
  const std::vector<Behavior> table4 = experiment_behaviors();
  std::vector<Behavior> all(table4.begin(), table4.begin() + 2);  // "starting", "ending"
  for (Behavior& b : learned) all.push_back(std::move(b));
  return all;
}

Scene table_scene(const Json& data) {
  Scene scene;
  scene.table_z = data.value("table_z", -46.0);
  return scene;
}

std::vector<Scene> scenes_3a(const Json& data, const std::string& file) {
  std::vector<Scene> scenes;
  for (const Json& loc : data.at("locations")) {
    Scene scene = table_scene(data);
    scene.objects.push_back({"box", JsonField(loc, file, "locations").at("position").vec3(),
                             Vec3(18, 18, 12), "yellow"});
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

std::vector<Scene> scenes_3b(const Json& data, const std::string& file) {
  std::vector<Scene> scenes;
  for (const Json& c : data.at("cases")) {
    Scene scene = table_scene(data);
    const JsonField field(c, file, c.at("id").get<std::string>());
    scene.objects.push_back({"box", field.at("box_position").vec3(), Vec3(18, 18, 12), "yellow"});
    const JsonField obstacle = field.at("obstacle");
    scene.obstacles.push_back(
        {"obstacle", obstacle.at("position").vec3(), obstacle.at("size").vec3(), "blue"});
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

Plan plan_push(const RobotModel& robot, const Scene& scene, const Json& data, bool avoiding,
               bool rehearse_every_arm) {
  static const std::vector<Behavior> behaviors = experiment_behaviors();
  PlanOptions options;
  options.rehearse_every_arm = rehearse_every_arm;
  const std::string command = data.value("command", "push the box to the right") +
                              (avoiding ? " while avoiding obstacles" : "");
  return plan_task(behaviors, {}, {}, robot, scene, "experiment", parse_command(command), options);
}

PushTrial push_trial(const RobotModel& robot, const Scene& scene, const Json& data, bool avoiding) {
  PushTrial t;
  t.plan = plan_push(robot, scene, data, avoiding, true);
  t.trials = arm_trials(robot, scene, scene.objects.front(), t.plan);
  return t;
}

std::vector<PushTrial> push_trials(const RobotModel& robot, const std::vector<Scene>& scenes,
                                   const Json& data, bool avoiding, const std::string& label) {
  return sweep(
      scenes.size(), [&](std::size_t i) { return push_trial(robot, scenes[i], data, avoiding); },
      default_sweep(label));
}

std::string reported_decision(const Json& reported) {
  if (!reported.value("feasible", false)) return "refuse";
  return reported["arm"].is_string() ? reported["arm"].get<std::string>() : "refuse";
}

}  // namespace experiment
}  // namespace cogil
