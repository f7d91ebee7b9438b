#include <fstream>

#include "apps/cli/plan_inputs.h"
#include "core/error.h"
#include "execution/calibration.h"
#include "executive/plan_report.h"

namespace cogil::cli {
namespace {

// Why a plan moves nothing, for the execution guard's refusal.
std::string not_approved(const Plan& plan) {
  if (plan.decision == Decision::learn) return plan.message;
  std::string verdicts;
  for (const Attempt& a : plan.attempts)
    verdicts += std::string(verdicts.empty() ? "" : ", ") + to_string(a.arm) + " " +
                (a.skipped.empty() ? to_string(a.rehearsal.verdict) : "not rehearsed");
  return "the rehearsal approved no motion (" + verdicts +
         "); --arm right|left forces an arm and records the run as forced";
}

}  // namespace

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
    const Command& command = plan.command;
    Json report = plan_json(plan);
    const Box* target = scene.find_object(command.object);
    if (!target) target = &scene.objects.front();
    ExecutionResult result;
    Json guard = {{"forced", false}, {"approved", true}, {"rehearsal_verdict", "ok"}};
    if (options->arm.empty()) {
      // The execution guard: nothing runs that the rehearsal has not approved.
      if (plan.decision == Decision::learn || plan.decision == Decision::refuse)
        throw_input_error(options->scene.empty() ? options->view : options->scene, "command",
                          "\"" + command.text + "\"", "is not executed: " + not_approved(plan));
      result = execute_plan(robot, scene, *target, plan, body);
    } else {
      if (plan.decision == Decision::learn)
        throw_input_error(options->scene, "--arm", options->arm,
                          "cannot be forced: " + plan.message);
      if (!command.also.empty())
        throw_input_error("command \"" + command.text + "\"", "--arm", options->arm,
                          "cannot be forced on a command with two goals (each has its own arm)");
      const Attempt* forced = nullptr;
      for (const Attempt& a : plan.attempts)
        if (to_string(a.arm) == options->arm) forced = &a;
      if (!forced) throw_input_error(options->library, "--arm", options->arm, "was not rehearsed");
      if (!forced->skipped.empty())
        throw_input_error(options->library, "--arm", options->arm,
                          "cannot be forced: it " + forced->skipped);
      result = execute(robot, scene, *target, *arm_from_string(options->arm), forced->motion,
                       forced->rehearsal.joint_path, body);
      guard = {{"forced", true},
               {"approved", forced->rehearsal.ok()},
               {"rehearsal_verdict", to_string(forced->rehearsal.verdict)}};
    }
    report["execution"] = to_json(result, false);
    report["execution"].update(guard);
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
