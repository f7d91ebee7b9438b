// planning: the behavior graph as JSON and as Graphviz DOT (Fig. 43).
#pragma once

#include <string>

#include "core/json_field.h"
#include "planning/behavior_graph.h"

namespace cogil {

Json graph_json(const BehaviorGraph& graph);  // {"nodes": [...], "edges": [[from, to], ...]}
std::string graph_dot(const BehaviorGraph& graph);

}  // namespace cogil
