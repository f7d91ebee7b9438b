#include <filesystem>
#include <fstream>

#include "apps/cli/common.h"
#include "apps/report.h"
#include "memory/library.h"

namespace cogil::cli {
namespace {

void say(const std::string& text) { std::cout << "\n== " << text << "\n"; }

void show_sequence(const BehaviorGraph& graph, const std::string& text) {
  const Command command = parse_command(text);
  std::cout << "command: \"" << text << "\"\n  parsed: " << to_json(command).dump() << "\n";
  const SequenceResult result = find_sequence(graph, command.goal);
  if (result.sequence.empty()) {
    std::cout << "  no sequence: " << result.reason << "\n";
    return;
  }
  std::cout << "  sequence (Dijkstra from starting, eq 65):";
  for (const auto& name : result.sequence) std::cout << " " << name;
  std::cout << "\n";
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>("out/demo");
  CLI::App* cmd = app.add_subcommand("demo", "The guided demonstration of the whole system");
  cmd->add_option("--dir", *dir, "Where the demo writes its library and files")
      ->capture_default_str();
  cmd->callback([dir] {
    namespace fs = std::filesystem;
    fs::create_directories(*dir);
    const std::string path = (fs::path(*dir) / "library.db").string();
    fs::remove(path);

    say("1. A fresh behavior library (SQLite, " + path + ") holds only the built-in behaviors");
    BehaviorLibrary library(path);
    std::cout << behavior_table(library.behaviors());

    say("2. The teacher enters the basic behaviors of Table 4 (pre / internal / post of Table 1)");
    library.store_all(table4_behaviors());
    std::cout << behavior_table(library.behaviors());
    std::cout << "(yo-yo motion's internal constraint is 1, keep similar dynamics, as the text and\n"
                 " Experiment 2 say; Table 4 prints 2.)\n";

    say("3. The behavior graph (Fig. 43): an edge wherever a post-result meets a pre-condition");
    const BehaviorGraph graph(library.behaviors());
    for (const Behavior& from : graph.nodes()) {
      std::cout << "  " << from.name << " ->";
      for (std::size_t to : graph.successors(*graph.index_of(from.name)))
        std::cout << " " << graph.nodes()[to].name << ";";
      std::cout << "\n";
    }
    const std::string dot = (fs::path(*dir) / "graph.dot").string();
    std::ofstream(dot) << graph_dot(graph);
    std::cout << "(" << graph.edges().size() << " edges; Graphviz file " << dot << ")\n";

    say("4. Commands are parsed (eqs 52-64) and sequenced");
    show_sequence(graph, "Push the box to the right");
    show_sequence(graph, "Could you push the box to the left while avoiding obstacles");
    show_sequence(graph, "Play the yo-yo");

    say("5. A behavior the library lacks must be taught");
    library.remove("grasping");
    show_sequence(BehaviorGraph(library.behaviors()), "Play the yo-yo");
    show_sequence(BehaviorGraph(library.behaviors()), "shake the toy");
    std::cout << "\nDone. Try: build/cogil sequence --library " << path
              << " --command \"push the box forward\" --json\n";
  });
}

}  // namespace cogil::cli
