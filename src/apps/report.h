// apps: how results are shown to a person (text tables, DOT) and as JSON documents.
#pragma once

#include <string>
#include <vector>

#include "core/json_field.h"
#include "language/command.h"
#include "memory/behavior.h"
#include "planning/behavior_graph.h"

namespace cogil {

// Table 4's layout: id, name, pre, post, internal, prerequisite.
std::string behavior_table(const std::vector<Behavior>& behaviors);
// [to_json(behavior), ...]: the "behaviors" of `cogil library --json` and the dashboard.
Json behaviors_json(const std::vector<Behavior>& behaviors);

Json graph_json(const BehaviorGraph& graph);  // {"nodes": [...], "edges": [[from, to], ...]}
std::string graph_dot(const BehaviorGraph& graph);

// CONTRACT.md's `sequence` document.
Json sequence_json(const Command& command, const SequenceResult& result);

}  // namespace cogil
