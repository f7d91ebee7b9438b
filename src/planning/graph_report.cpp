#include "planning/graph_report.h"

namespace cogil {

Json graph_json(const BehaviorGraph& graph) {
  Json j = {{"nodes", Json::array()}, {"edges", Json::array()}};
  for (const GraphNode& b : graph.nodes()) j["nodes"].push_back(b.name);
  for (auto [from, to] : graph.edges())
    j["edges"].push_back({graph.nodes()[from].name, graph.nodes()[to].name});
  return j;
}

std::string graph_dot(const BehaviorGraph& graph) {
  auto quoted = [](const std::string& s) { return "\"" + s + "\""; };
  std::string out = "digraph behaviors {\n  rankdir=LR;\n";
  for (const GraphNode& b : graph.nodes())
    out += "  " + quoted(b.name) + " [label=\"" + b.name + "\\n" + std::to_string(to_int(b.pre)) +
           " / " + std::to_string(to_int(b.internal)) + " / " + std::to_string(to_int(b.post)) +
           "\"];\n";
  for (auto [from, to] : graph.edges())
    out +=
        "  " + quoted(graph.nodes()[from].name) + " -> " + quoted(graph.nodes()[to].name) + ";\n";
  return out + "}\n";
}

}  // namespace cogil
