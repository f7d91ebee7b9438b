// apps: the inputs `plan` and `execute` share, and reading them (bad input -> InputError).
#pragma once

#include "apps/cli/common.h"
#include "core/files.h"
#include "executive/executive.h"

namespace cogil::cli {

// What was read and what was decided.
struct PlannedTask {
  Scene scene;
  RobotModel robot;
  Plan plan;
};

struct PlanInputs {
  std::string library, scene, command, robot;

  void add_options(CLI::App* cmd) {
    cmd->add_option("--library", library, "The library file (SQLite)")->required();
    cmd->add_option("--scene", scene, "The scene file (JSON)")->required();
    cmd->add_option("--command", command, "The command")->required();
    cmd->add_option("--robot", robot, "The robot description (URDF)");
  }
  // Parse, sequence, generate, rehearse and decide.
  PlannedTask plan(const PlanOptions& options = {}) const {
    const Command parsed = parse_command(command);
    PlannedTask t{
        read_scene(scene), read_robot_model(robot.empty() ? default_robot_urdf() : robot), {}};
    t.plan = plan_task(BehaviorLibrary(library), t.robot, t.scene, scene, parsed, options);
    return t;
  }
};

}  // namespace cogil::cli
