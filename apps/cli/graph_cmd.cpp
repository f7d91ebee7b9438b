#include "apps/cli/common.h"
#include "memory/library.h"
#include "planning/graph_report.h"

namespace cogil::cli {

void add_graph_command(CLI::App& app) {
  struct Options {
    std::string library;
    bool json = false, dot = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("graph", "The behavior graph (Fig. 43)");
  cmd->add_option("--library", options->library, "The library file (SQLite)")->required();
  auto* json = cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->add_flag("--dot", options->dot, "Print Graphviz DOT")->excludes(json);
  cmd->callback([options] {
    const BehaviorGraph graph(BehaviorLibrary(options->library).behaviors());
    if (options->json) return print_json(graph_json(graph));
    if (options->dot) {
      std::cout << graph_dot(graph);
      return;
    }
    for (const GraphNode& from : graph.nodes()) {
      std::cout << from.name << " ->";
      for (std::size_t to : graph.successors(*graph.index_of(from.name)))
        std::cout << " [" << graph.nodes()[to].name << "]";
      std::cout << "\n";
    }
  });
}

}  // namespace cogil::cli
