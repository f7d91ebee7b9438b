// experiments: helpers the experiments share. Internal to the experiments module.
#pragma once

#include <string>
#include <vector>

#include "core/json_field.h"
#include "executive/executive.h"
#include "experiments/body_experiments.h"
#include "learning/features.h"

namespace cogil::experiment {

std::string num(double v, int digits = 4);
std::string vec(const Vec3& v, int digits = 2);
std::string joined(const std::vector<std::string>& items, const char* sep = ", ");

Json attempts_json(const Plan& plan);    // executive/plan_report.h's attempt_json of each
std::string verdicts(const Plan& plan);  // "right: ok; left: collision_obstacle"
std::string decision_of(const Plan& plan);

Scene scene_with(const Box& object);
// `learned` after Table 4's "starting" and "ending".
std::vector<Behavior> with_terminals(std::vector<Behavior> learned);

// Experiment 3: the scene of a case on the table of `data` (3a.json, 3b.json), the plan with
// every arm rehearsed (the decision stays the same) so that each can be executed, and the
// dissertation's decision ("right", "left", "refuse") from a case's `reported`.
// Each case's plan is executed on the body (experiments/body_experiments.h) and tallied.
Scene table_scene(const Json& data);
// The scenes of 3a.json's locations (a box each) and of 3b.json's cases (a box and an obstacle),
// `file` naming the data in errors.
std::vector<Scene> scenes_3a(const Json& data, const std::string& file);
std::vector<Scene> scenes_3b(const Json& data, const std::string& file);
// The plan of `data`'s command ("push the box to the right", "... while avoiding obstacles" when
// `avoiding`) in `scene` with Table 4's behaviors and no stored compensator.
Plan plan_push(const RobotModel& robot, const Scene& scene, const Json& data, bool avoiding,
               bool rehearse_every_arm);
struct PushTrial {
  Plan plan;
  std::vector<ArmTrial> trials;
};
// Plans and executes one case (safe to run for several cases at once: experiments sweep them).
PushTrial push_trial(const RobotModel& robot, const Scene& scene, const Json& data,
                     bool avoiding = false);
// push_trial for every scene, swept across the cores; the trials in the scenes' order.
std::vector<PushTrial> push_trials(const RobotModel& robot, const std::vector<Scene>& scenes,
                                   const Json& data, bool avoiding, const std::string& label);
std::string reported_decision(const Json& reported);

}  // namespace cogil::experiment
