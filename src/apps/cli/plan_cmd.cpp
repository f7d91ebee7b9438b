#include "apps/cli/common.h"
#include "apps/plan_report.h"
#include "core/files.h"

namespace cogil::cli {

void add_plan_command(CLI::App& app) {
  struct Options {
    std::string library, scene, command, robot;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Parse, sequence, generate, rehearse and decide (nothing moves)");
  cmd->add_option("--library", options->library, "The library file (SQLite)")->required();
  cmd->add_option("--scene", options->scene, "The scene file (JSON)")->required();
  cmd->add_option("--command", options->command, "The command")->required();
  cmd->add_option("--robot", options->robot, "The robot description (URDF)");
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    const Command command = parse_command(options->command);
    const Scene scene = read_scene(options->scene);
    const RobotModel robot =
        read_robot_model(options->robot.empty() ? default_robot_urdf() : options->robot);
    const BehaviorLibrary library(options->library);
    const Plan plan = plan_task(library, robot, scene, options->scene, command);
    if (options->json) return print_json(plan_json(plan));
    std::cout << "goal: " << command.goal << "\nsequence:";
    for (const auto& s : plan.sequence.sequence) std::cout << " " << s;
    std::cout << "\n";
    for (const Attempt& a : plan.attempts) std::cout << "  " << attempt_json(a).dump() << "\n";
    std::cout << "decision: " << to_string(plan.decision) << "\n" << plan.message << "\n";
  });
}

}  // namespace cogil::cli
