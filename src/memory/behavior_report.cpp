#include "memory/behavior_report.h"

#include <cstdio>

namespace cogil {

std::string behavior_table(const std::vector<Behavior>& behaviors) {
  std::string out = "  id  name              pre  post  internal  prerequisite\n";
  char line[160];
  for (const Behavior& b : behaviors) {
    std::snprintf(line, sizeof line, "%4d  %-16s %4d  %4d  %8d  %s\n", b.id, b.name.c_str(),
                  to_int(b.pre), to_int(b.post), to_int(b.internal),
                  b.prerequisite ? b.prerequisite->c_str() : "null");
    out += line;
  }
  return out;
}

Json behaviors_json(const std::vector<Behavior>& behaviors) {
  Json out = Json::array();
  for (const Behavior& b : behaviors) out.push_back(to_json(b));
  return out;
}

}  // namespace cogil
