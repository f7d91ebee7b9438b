#include <fstream>

#include "apps/cli/plan_inputs.h"
#include "core/error.h"
#include "execution/calibration.h"
#include "execution/execution_report.h"

namespace cogil::cli {
void add_execute_command(CLI::App& app) {
  struct Options : PlanInputs {
    std::string arm, save, body_error = "none";
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "execute", "Plan, then run the chosen (or forced) arm in the MuJoCo physics simulation");
  options->add_options(cmd);
  cmd->add_option("--arm", options->arm, "Force this arm, even against the rehearsal")
      ->check(CLI::IsMember({"right", "left"}));
  cmd->add_option("--body-error", options->body_error,
                  "The simulated body's miscalibration: none, or isac (Experiment 1C's offsets)")
      ->check(CLI::IsMember({"none", "isac"}));
  cmd->add_option("--save", options->save, "Write the simulated trajectory (JSON) here");
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    PlanOptions plan_options;
    plan_options.rehearse_every_arm = !options->arm.empty();
    const PlannedTask task = options->plan(plan_options);
    const ExecutionOptions body = body_error_options(options->body_error);
    const auto& [scene, robot, plan] = task;
    const std::string& source = options->scene.empty() ? options->view : options->scene;
    const ExecutionReport run =
        execute_report(robot, scene, plan, options->arm, body, {options->library, source});
    const Json& report = run.document;
    const ExecutionResult& result = run.result;
    const Json& guard = report["execution"];
    if (!options->save.empty()) std::ofstream(options->save) << to_json(result, true).dump(1);
    if (options->json) return print_json(report);
    std::cout << plan.message << "\n";
    if (guard["forced"])
      std::cout << "forced: the " << options->arm << " arm ran, its rehearsal verdict "
                << guard["rehearsal_verdict"].get<std::string>()
                << (guard["approved"] ? " (approved)" : " (not approved)") << "\n";
    for (const ExecutionResult& g : result.goals)
      std::cout << g.target << " (" << to_string(g.arm)
                << " arm): " << (g.success ? "success" : "failure") << ", moved "
                << g.displacement_along << " cm along the push\n";
    std::cout << "execution: " << report["execution"].dump() << "\n";
  });
}

}  // namespace cogil::cli
