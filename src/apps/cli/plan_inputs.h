// apps: the inputs `plan` and `execute` share, and reading them (bad input -> InputError).
#pragma once

#include "apps/cli/common.h"
#include "core/files.h"
#include "language/command.h"
#include "robot/robot_model.h"

namespace cogil::cli {

struct PlanInputs {
  std::string library, scene, command, robot;

  void add_options(CLI::App* cmd) {
    cmd->add_option("--library", library, "The library file (SQLite)")->required();
    cmd->add_option("--scene", scene, "The scene file (JSON)")->required();
    cmd->add_option("--command", command, "The command")->required();
    cmd->add_option("--robot", robot, "The robot description (URDF)");
  }
  Command parsed_command() const { return parse_command(command); }
  Scene read_scene_file() const { return read_scene(scene); }
  RobotModel robot_model() const {
    return read_robot_model(robot.empty() ? default_robot_urdf() : robot);
  }
};

}  // namespace cogil::cli
