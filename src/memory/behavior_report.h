// memory: the behavior library as a person reads it (Table 4's layout) and as JSON.
#pragma once

#include <string>
#include <vector>

#include "core/json_field.h"
#include "memory/behavior.h"

namespace cogil {

// Table 4's layout: id, name, pre, post, internal, prerequisite.
std::string behavior_table(const std::vector<Behavior>& behaviors);
// [to_json(behavior), ...]: the "behaviors" of `cogil library --json` and the dashboard.
Json behaviors_json(const std::vector<Behavior>& behaviors);

}  // namespace cogil
