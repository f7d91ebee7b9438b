#include "apps/cli/plan_inputs.h"
#include "executive/plan_report.h"

namespace cogil::cli {

void add_plan_command(CLI::App& app) {
  struct Options : PlanInputs {
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Parse, sequence, generate, rehearse and decide (nothing moves)");
  options->add_options(cmd);
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    const Plan plan = options->plan().plan;
    const Command& command = plan.command;
    if (options->json) return print_json(plan_json(plan));
    std::cout << "goal: " << command.goal << "\nsequence:";
    for (const auto& s : plan.sequence.sequence) std::cout << " " << s;
    std::cout << "\n";
    for (const Attempt& a : plan.attempts) std::cout << "  " << attempt_json(a).dump() << "\n";
    std::cout << "decision: " << to_string(plan.decision) << "\n" << plan.message << "\n";
  });
}

}  // namespace cogil::cli
