#include "apps/cli/common.h"
#include "executive/plan_report.h"
#include "memory/library.h"

namespace cogil::cli {

void add_sequence_command(CLI::App& app) {
  struct Options {
    std::string library, command;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("sequence", "Parse a command and find its behavior sequence (eq 65)");
  cmd->add_option("--library", options->library, "The library file (SQLite)")->required();
  cmd->add_option("--command", options->command, "The command, e.g. \"push the box to the right\"")
      ->required();
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    const Command command = parse_command(options->command);
    const BehaviorGraph graph(BehaviorLibrary(options->library).behaviors());
    const SequenceResult result = find_sequence(graph, command.goal);
    if (options->json) return print_json(sequence_json(command, result));
    std::cout << "goal: " << command.goal << "\n";
    if (result.sequence.empty()) {
      std::cout << "no sequence: " << result.reason << "\n";
      return;
    }
    std::cout << "sequence:";
    for (const auto& name : result.sequence) std::cout << " " << name;
    std::cout << "\n";
  });
}

}  // namespace cogil::cli
