#include "apps/report.h"

#include <cstdio>

namespace cogil {

std::string behavior_table(const std::vector<Behavior>& behaviors) {
  std::string out = "  id  name              pre  post  internal  prerequisite\n";
  char line[160];
  for (const Behavior& b : behaviors) {
    std::snprintf(line, sizeof line, "%4d  %-16s %4d  %4d  %8d  %s\n", b.id, b.name.c_str(), b.pre,
                  b.post, b.internal, b.prerequisite ? b.prerequisite->c_str() : "null");
    out += line;
  }
  return out;
}

Json behaviors_json(const std::vector<Behavior>& behaviors) {
  Json out = Json::array();
  for (const Behavior& b : behaviors) out.push_back(to_json(b));
  return out;
}

Json graph_json(const BehaviorGraph& graph) {
  Json j = {{"nodes", Json::array()}, {"edges", Json::array()}};
  for (const Behavior& b : graph.nodes()) j["nodes"].push_back(b.name);
  for (auto [from, to] : graph.edges())
    j["edges"].push_back({graph.nodes()[from].name, graph.nodes()[to].name});
  return j;
}

std::string graph_dot(const BehaviorGraph& graph) {
  auto quoted = [](const std::string& s) { return "\"" + s + "\""; };
  std::string out = "digraph behaviors {\n  rankdir=LR;\n";
  for (const Behavior& b : graph.nodes())
    out += "  " + quoted(b.name) + " [label=\"" + b.name + "\\n" + std::to_string(b.pre) + " / " +
           std::to_string(b.internal) + " / " + std::to_string(b.post) + "\"];\n";
  for (auto [from, to] : graph.edges())
    out +=
        "  " + quoted(graph.nodes()[from].name) + " -> " + quoted(graph.nodes()[to].name) + ";\n";
  return out + "}\n";
}

Json sequence_json(const Command& command, const SequenceResult& result) {
  Json j = {{"command", command.text},
            {"parsed", to_json(command)},
            {"sequence", result.sequence},
            {"missing", result.missing}};
  if (!result.reason.empty()) j["reason"] = result.reason;
  if (!result.sequence.empty()) j["cost"] = result.cost;
  return j;
}

}  // namespace cogil
